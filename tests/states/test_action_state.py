"""The generic action state against fake in-process servers: every outcome, bounded waits,
cancel on preempt, a budget of attempts with a recovery step between them (each a state),
and a server that vanishes mid-goal."""

from __future__ import annotations

import threading
import time
from collections.abc import Iterator
from contextlib import contextmanager

import pytest

pytest.importorskip("rclpy")

import smach_compat as smach  # noqa: E402
from states import action_state as A  # noqa: E402
from states.action_state import ActionState  # noqa: E402
from states.attempts import AttemptBudget, RecoveryStep  # noqa: E402
from states.errors import GoalUnavailable  # noqa: E402
from states.interfaces import Navigate, Say  # noqa: E402
from states.look import LookState  # noqa: E402
from states.skill_context import SkillContext, SkillLimits  # noqa: E402

from .conftest import Rig, abort, fail_softly, slow, succeed  # noqa: E402

pytestmark = pytest.mark.timeout(60)


def run(state: smach.State) -> str:
    return state.execute(smach.UserData())


def test_succeeded(rig: Rig) -> None:
    state = ActionState(rig.ctx, "say", Say.Goal(text="hello"))
    assert run(state) == A.SUCCEEDED
    assert state.record.reason == "OK" and state.record.attempts == 1
    assert rig.fake.goals["say"][0].text == "hello"


def test_aborted_is_not_preempted(rig: Rig) -> None:
    rig.fake.script["navigate"] = [abort("UNREACHABLE", "no path")]
    state = ActionState(rig.ctx, "navigate", Navigate.Goal(place="kitchen"))
    assert run(state) == A.ABORTED
    assert (state.record.reason, state.record.message) == ("UNREACHABLE", "no path")


def test_success_false_counts_as_aborted(rig: Rig) -> None:
    rig.fake.script["navigate"] = [fail_softly("BLOCKED")]
    state = ActionState(rig.ctx, "navigate", Navigate.Goal(place="kitchen"))
    assert run(state) == A.ABORTED and state.record.reason == "BLOCKED"


def test_rejected_does_not_hang(rig: Rig) -> None:
    rig.fake.reject["say"] = True
    state = ActionState(rig.ctx, "say", Say.Goal(text="x"))
    assert run(state) == A.REJECTED


def test_an_abort_that_says_cancelled_is_aborted(rig: Rig) -> None:
    def cancel(handle, action):  # type: ignore[no-untyped-def]
        handle.abort()  # a server cannot cancel unasked; use canceled() after a request only
        return action.Result(success=False, reason="CANCELLED", message="")
    rig.fake.script["say"] = [cancel]
    assert run(ActionState(rig.ctx, "say", Say.Goal(text="x"))) == A.ABORTED


def test_timeout_is_bounded_by_the_wall_cap(rig: Rig) -> None:
    rig.fake.script["navigate"] = [slow(5.0)]
    limits = SkillLimits(sim_timeout=100.0, wall_timeout=0.5, server_wait=1.0, cancel_wait=1.0)
    state = ActionState(rig.ctx, "navigate", Navigate.Goal(place="kitchen"), limits=limits)
    assert run(state) == A.TIMEOUT
    assert state.record.reason == "TIMEOUT"


def test_unavailable_when_no_server(rig: Rig) -> None:
    ctx = SkillContext(rig.ctx.node, rig.world, rig.ctx.config, namespace="/gpsr/test_nowhere",
                       skills={"say": Say})
    limits = SkillLimits(sim_timeout=5.0, wall_timeout=5.0, server_wait=0.5)
    state = ActionState(ctx, "say", Say.Goal(text="x"), limits=limits)
    assert run(state) == A.UNAVAILABLE
    ctx.destroy()


def test_server_destroyed_mid_goal_does_not_hang(rig: Rig) -> None:
    # In-process, the destroyed server stays in the graph while its callback runs, so the wall
    # cap ends the wait; a server whose process dies is noticed (tests/scenarios/test_killed_server.py).
    rig.fake.script["navigate"] = [slow(30.0)]
    limits = SkillLimits(sim_timeout=100.0, wall_timeout=3.0, server_wait=1.0)
    state = ActionState(rig.ctx, "navigate", Navigate.Goal(place="kitchen"), limits=limits)
    threading.Timer(0.4, rig.fake.kill, ("navigate",)).start()
    assert run(state) in (A.TIMEOUT, A.UNAVAILABLE)


def test_preempt_cancels_the_goal(rig: Rig) -> None:
    rig.fake.script["navigate"] = [slow(10.0)]
    state = ActionState(rig.ctx, "navigate", Navigate.Goal(place="kitchen"))
    threading.Timer(0.3, state.request_preempt).start()
    assert run(state) == A.PREEMPTED
    assert not state.preempt_requested()  # serviced


def test_preempt_inside_a_machine(rig: Rig) -> None:
    rig.fake.script["navigate"] = [slow(10.0)]
    sm = smach.StateMachine(outcomes=["done", "preempted", "failed"])
    with sm:
        smach.StateMachine.add("GO", ActionState(rig.ctx, "navigate", Navigate.Goal(place="kitchen")),
                               transitions={"succeeded": "done", "preempted": "preempted",
                                            "aborted": "failed", "cancelled": "failed",
                                            "rejected": "failed", "timeout": "failed",
                                            "unavailable": "failed"})
    threading.Timer(0.3, sm.request_preempt).start()
    assert sm.execute() == "preempted"


class TurnHeadFirst:
    """A recovery of one step: turn the head before every retry."""

    keys: tuple[str, ...] = ()

    def __init__(self, rig: Rig) -> None:
        self.step = LookState(rig.ctx, pan=0.5, label="TURN_HEAD")
        self.chosen: list[int] = []

    def steps(self) -> list[RecoveryStep]:
        return [RecoveryStep("TURN_HEAD", self.step)]

    def reset(self) -> None:
        self.chosen.clear()

    def choose(self, attempt: int, record: A.ActionRecord, ud: object) -> str | None:
        self.chosen.append(attempt)
        return "TURN_HEAD"


def visited(budget: AttemptBudget) -> list[str]:
    """Runs the budget and lists the states it went through, as its transitions show them."""
    seen: list[str] = [budget.get_initial_states()[0]]
    budget.register_transition_cb(lambda _ud, active: seen.extend(active))
    budget.execute(smach.UserData())
    return seen


def test_every_attempt_and_recovery_step_is_a_state(rig: Rig) -> None:
    rig.fake.script["find_objects"] = [abort(), abort(), abort(), succeed()]
    recovery = TurnHeadFirst(rig)
    leaf = ActionState(rig.ctx, "find_objects", label="FIND")
    budget = AttemptBudget(leaf, 4, recovery)
    assert budget.label == "FIND_ATTEMPTS"
    assert visited(budget) == ["FIND", "RETRY", "CHOOSE_RECOVERY", "TURN_HEAD"] * 3 + ["FIND"]
    assert recovery.chosen == [2, 3, 4] and leaf.record.attempts == 4
    assert [o for o, _ in leaf.record.history] == ["aborted"] * 3 + ["succeeded"]
    assert len(rig.fake.goals["look"]) == 3
    # a second call starts again from attempt 1, with a record of its own
    rig.fake.script["find_objects"] = [succeed()]
    assert budget.execute(smach.UserData()) == A.SUCCEEDED and leaf.record.attempts == 1


def test_budget_exhausted(rig: Rig) -> None:
    rig.fake.script["find_objects"] = [abort()]
    records: list[A.ActionRecord] = []
    leaf = ActionState(rig.ctx, "find_objects", on_record=records.append)
    assert AttemptBudget(leaf, 3).execute(smach.UserData()) == A.ABORTED
    assert leaf.record.attempts == 3
    assert records == [leaf.record]  # one record per call, handed on when it ended


def test_no_retry_for_reasons_a_retry_cannot_fix(rig: Rig) -> None:
    rig.fake.script["release"] = [abort("NOT_HOLDING", "empty gripper")]
    leaf = ActionState(rig.ctx, "release")
    assert AttemptBudget(leaf, 4).execute(smach.UserData()) == A.ABORTED and leaf.record.attempts == 1


class WaitForPreempt(smach.State):
    """A recovery step that runs until it is preempted (bounded)."""

    def __init__(self) -> None:
        smach.State.__init__(self, outcomes=["succeeded", "preempted"])
        self.entered = threading.Event()

    def execute(self, ud: object) -> str:
        self.entered.set()
        deadline = time.monotonic() + 30.0
        while not self.preempt_requested() and time.monotonic() < deadline:
            time.sleep(0.01)
        self.service_preempt()
        return "preempted"


class OneStep:
    keys: tuple[str, ...] = ()

    def __init__(self, state: smach.State) -> None:
        self.state = state

    def steps(self) -> list[RecoveryStep]:
        return [RecoveryStep("WAIT", self.state)]

    def reset(self) -> None:
        pass

    def choose(self, attempt: int, record: A.ActionRecord, ud: object) -> str | None:
        return "WAIT"


def test_a_preempt_during_a_recovery_step_ends_the_call(rig: Rig) -> None:
    rig.fake.script["find_objects"] = [abort()]
    records: list[A.ActionRecord] = []
    leaf = ActionState(rig.ctx, "find_objects", label="FIND", on_record=records.append)
    step = WaitForPreempt()
    budget = AttemptBudget(leaf, 4, OneStep(step))

    def preempt() -> None:
        if step.entered.wait(30.0):
            budget.request_preempt()
    stopper = threading.Thread(target=preempt)
    stopper.start()
    assert budget.execute(smach.UserData()) == A.PREEMPTED
    stopper.join(30.0)
    assert leaf.record.outcome == A.PREEMPTED and leaf.record.attempts == 1
    assert records == [leaf.record]


def test_goal_unavailable_fails_without_a_call(rig: Rig) -> None:
    def goal() -> None:
        raise GoalUnavailable("NOT_FOUND", "I do not know where the soup is")
    state = ActionState(rig.ctx, "navigate", goal)
    assert run(state) == A.ABORTED
    assert state.record.message == "I do not know where the soup is"
    assert "navigate" not in rig.fake.goals


def test_observers_see_goal_feedback_result(rig: Rig) -> None:
    events: list[str] = []
    rig.ctx.observers.append(lambda e: events.append(e.kind))
    assert run(ActionState(rig.ctx, "say", Say.Goal(text="hi"))) == A.SUCCEEDED
    assert events[0] == "goal" and events[-1] == "result"


class _LoseFirst:
    """Stands in for an action client's transport: the first request of one kind is lost.
    With ``reaches_server`` it still reaches the server and only its answer is dropped (its
    sequence number is not the one the client waits on), as when the server has not yet
    matched the client's reply reader after discovery; without, it is never sent."""

    def __init__(self, real: object, method: str, reaches_server: bool = True) -> None:
        self._real, self._method, self._reaches = real, method, reaches_server
        self.lost = 0

    def __enter__(self) -> object:
        return self._real.__enter__()  # type: ignore[attr-defined]

    def __exit__(self, *exc: object) -> object:
        return self._real.__exit__(*exc)  # type: ignore[attr-defined]

    def __getattr__(self, name: str) -> object:
        send = getattr(self._real, name)
        if name != self._method:
            return send

        def lose_first(request: object) -> int:
            if self.lost:
                return int(send(request))
            self.lost += 1
            sequence = int(send(request)) if self._reaches else 0
            return sequence + 1_000_000  # its answer, if any, finds no one waiting for it
        return lose_first


@contextmanager
def _losing(rig: Rig, skill: str, method: str, reaches_server: bool = True) -> Iterator[_LoseFirst]:
    """The skill's client loses its first request of ``method`` (see `_LoseFirst`) inside."""
    client = rig.ctx.client(skill)
    transport = _LoseFirst(client._client_handle, method, reaches_server)  # type: ignore[attr-defined]
    client._client_handle = transport  # type: ignore[attr-defined]
    try:
        yield transport
    finally:
        client._client_handle = transport._real  # type: ignore[attr-defined]


LOSSY = SkillLimits(sim_timeout=30.0, wall_timeout=30.0, server_wait=15.0, cancel_wait=1.0, accept_wait=0.5)


def test_a_goal_whose_answer_is_lost_is_followed_by_its_id_and_runs_once(rig: Rig) -> None:
    rig.fake.script["navigate"] = [slow(2.0)]
    events: list[str] = []
    rig.ctx.observers.append(lambda ev: events.append(ev.kind))
    with _losing(rig, "navigate", "send_goal_request") as transport:
        state = ActionState(rig.ctx, "navigate", Navigate.Goal(place="kitchen"), limits=LOSSY)
        assert run(state) == A.SUCCEEDED
    assert transport.lost == 1 and state.record.resends >= 1 and "goal_resent" in events
    assert len(rig.fake.goals["navigate"]) == 1  # the goal ran once: nothing sent again
    assert not rig.fake.cancels.get("navigate")


def test_a_goal_that_never_reached_the_server_is_sent_again(rig: Rig) -> None:
    with _losing(rig, "navigate", "send_goal_request", reaches_server=False) as transport:
        state = ActionState(rig.ctx, "navigate", Navigate.Goal(place="kitchen"), limits=LOSSY)
        assert run(state) == A.SUCCEEDED
    assert transport.lost == 1 and state.record.resends >= 1
    assert len(rig.fake.goals["navigate"]) == 1  # the server only ever saw the second


def test_a_followed_goal_the_server_turns_out_not_to_know_is_sent_again(rig: Rig) -> None:
    # the goal never arrives and the probe's "unknown" is lost too (as one answered too late
    # under load): the goal is followed by its id until its result says the server never had it
    with _losing(rig, "navigate", "send_goal_request", reaches_server=False) as goal_transport, \
            _losing(rig, "navigate", "send_result_request") as result_transport:
        state = ActionState(rig.ctx, "navigate", Navigate.Goal(place="kitchen"), limits=LOSSY)
        assert run(state) == A.SUCCEEDED
    assert goal_transport.lost == 1 and result_transport.lost == 1
    assert state.record.resends >= 2  # followed by its id, then sent again
    assert len(rig.fake.goals["navigate"]) == 1  # the server only ever saw the second


def test_a_lost_result_answer_is_asked_for_again(rig: Rig) -> None:
    with _losing(rig, "say", "send_result_request") as transport:
        state = ActionState(rig.ctx, "say", Say.Goal(text="hello"), limits=LOSSY)
        assert run(state) == A.SUCCEEDED
    assert transport.lost == 1 and state.record.resends >= 1
    assert len(rig.fake.goals["say"]) == 1  # the goal itself was not sent again


def test_without_resends_a_lost_goal_answer_times_out(rig: Rig) -> None:
    limits = SkillLimits(sim_timeout=30.0, wall_timeout=1.0, server_wait=15.0, cancel_wait=1.0,
                         accept_wait=0.2, resends=0)
    with _losing(rig, "say", "send_goal_request"):
        state = ActionState(rig.ctx, "say", Say.Goal(text="hello"), limits=limits)
        assert run(state) == A.TIMEOUT
    assert state.record.resends == 0
