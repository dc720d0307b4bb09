"""StateMachine: construction, transitions, checks, callbacks, preemption."""

from __future__ import annotations

import copy
import pickle
import threading
from typing import Any

import pytest

import smach_compat as smach

from .conftest import UPSTREAM, Logs, Returns, WaitsForPreempt, builtin_only

#: Upstream checks consistency too, but only logs a failure at close and returns None from
#: execute; the core raises, naming the bad edge (a fix of the core).
CHECK_RAISES = ("fix: the core raises at close() and execute(); upstream logs the failed "
                "consistency check, and execute() returns None")


def chain(*labels: str, outcome: str = "done") -> smach.StateMachine:
    sm = smach.StateMachine(outcomes=[outcome])
    with sm:
        for i, label in enumerate(labels):
            nxt = labels[i + 1] if i + 1 < len(labels) else outcome
            smach.StateMachine.add(label, Returns("next"), {"next": nxt})
    return sm


def test_add_with_no_open_container_raises() -> None:
    with pytest.raises(smach.InvalidStateError):
        smach.StateMachine.add("A", Returns())


def test_add_is_a_staticmethod_usable_from_the_instance() -> None:
    sm = smach.StateMachine(outcomes=["done"])
    with sm:
        sm.add("A", Returns())
    assert list(sm.get_children()) == ["A"]


def test_add_goes_to_the_innermost_open_container() -> None:
    outer = smach.StateMachine(outcomes=["done"])
    inner = smach.StateMachine(outcomes=["done"])
    with outer:
        with inner:
            outer.add("X", Returns())  # innermost wins, as in smach
        smach.StateMachine.add("INNER", inner)
    assert "X" in inner.get_children() and "X" not in outer.get_children()


def test_first_state_added_is_initial() -> None:
    assert chain("A", "B").get_initial_states() == ["A"]


def test_missing_transitions_map_to_none() -> None:
    sm = smach.StateMachine(outcomes=["done", "failed"])
    with sm:
        smach.StateMachine.add("A", Returns(outcomes=["done", "failed"]))
    assert set(sm.get_internal_edges()) == {("done", "A", None), ("failed", "A", None)}


def test_transition_from_unregistered_outcome_raises() -> None:
    sm = smach.StateMachine(outcomes=["done"])
    with pytest.raises(smach.InvalidTransitionError), sm:
        smach.StateMachine.add("A", Returns(), {"nope": "done"})


def test_duplicate_label_raises() -> None:
    sm = smach.StateMachine(outcomes=["done"])
    with pytest.raises(smach.InvalidStateError), sm:
        smach.StateMachine.add("A", Returns())
        smach.StateMachine.add("A", Returns())


def test_add_auto_connects_to_the_next_state() -> None:
    runs: list[str] = []
    sm = smach.StateMachine(outcomes=["done"])
    with sm:
        smach.StateMachine.add_auto("A", Returns("go", runs=runs, name="A"), ["go"])
        smach.StateMachine.add("B", Returns(runs=runs, name="B"))
    assert sm.execute() == "done" and runs == ["A", "B"]


def test_add_auto_with_unknown_connector_raises() -> None:
    sm = smach.StateMachine(outcomes=["done"])
    with pytest.raises(smach.InvalidStateError), sm:
        smach.StateMachine.add_auto("A", Returns(), ["nope"])


def test_label_transition_runs_that_state_next() -> None:
    runs: list[str] = []
    sm = smach.StateMachine(outcomes=["done"])
    with sm:
        smach.StateMachine.add("A", Returns("x", runs=runs, name="A"), {"x": "C"})
        smach.StateMachine.add("B", Returns(runs=runs, name="B"))
        smach.StateMachine.add("C", Returns(runs=runs, name="C"))
    assert sm.execute() == "done" and runs == ["A", "C"]


def test_container_outcome_transition_terminates() -> None:
    sm = smach.StateMachine(outcomes=["finished"])
    with sm:
        smach.StateMachine.add("A", Returns("x"), {"x": "finished"})
    assert sm.execute() == "finished"


def test_none_transition_falls_through_to_same_named_outcome() -> None:
    sm = smach.StateMachine(outcomes=["done"])
    with sm:
        smach.StateMachine.add("A", Returns("done"), {"done": None})
    assert sm.execute() == "done"


@builtin_only(CHECK_RAISES)
def test_none_transition_without_same_named_outcome_fails_at_close() -> None:
    # fix: checked at close (upstream logs and returns None at execute)
    sm = smach.StateMachine(outcomes=["other"])
    with pytest.raises(smach.InvalidTransitionError, match="'done'"), sm:
        smach.StateMachine.add("A", Returns("done"))


@builtin_only(CHECK_RAISES)
def test_transition_to_unknown_target_fails_at_close_naming_the_edge() -> None:
    sm = smach.StateMachine(outcomes=["done"])
    with pytest.raises(smach.InvalidTransitionError, match="'A':'done' -> 'GHOST'"), sm:
        smach.StateMachine.add("A", Returns(), {"done": "GHOST"})


def test_error_inside_with_block_is_the_one_seen() -> None:
    sm = smach.StateMachine(outcomes=["done"])
    with pytest.raises(ZeroDivisionError), sm:
        smach.StateMachine.add("A", Returns(), {"done": "GHOST"})
        _ = 1 / 0


def test_after_an_error_inside_with_upstreams_container_stays_open() -> None:
    # Pins a difference: the core closes the container when its block raises; upstream
    # leaves it open (add() outside any block still reaches it) and keeps the construction
    # lock it shares between threads held, so another thread that builds a machine waits
    # forever. Raise before 'with', as the plan compiler does.
    sm = smach.StateMachine(outcomes=["done"])
    with pytest.raises(ZeroDivisionError), sm:
        smach.StateMachine.add("A", Returns())
        _ = 1 / 0
    if UPSTREAM:
        smach.StateMachine.add("LATE", Returns())
        assert "LATE" in sm.get_children()
    else:
        with pytest.raises(smach.InvalidStateError):
            smach.StateMachine.add("LATE", Returns())


@builtin_only(CHECK_RAISES)
def test_consistency_is_checked_again_at_execute() -> None:
    sm = smach.StateMachine(outcomes=["done"])
    sm.open()
    smach.StateMachine.add("A", Returns(), {"done": "GHOST"})
    from smach_compat.container import _open_stack

    _open_stack().pop()  # leave without close(): the check is deferred
    with pytest.raises(smach.InvalidTransitionError):
        sm.execute()


@builtin_only("fix: upstream logs that an empty machine has no initial state, and "
              "execute() returns None")
def test_empty_machine_is_rejected() -> None:
    with pytest.raises(smach.InvalidStateError), smach.StateMachine(outcomes=["done"]):
        pass


def test_unregistered_outcome_at_run_raises() -> None:
    class Liar(smach.State):
        def __init__(self) -> None:
            smach.State.__init__(self, outcomes=["done"])

        def execute(self, ud: Any) -> str:
            return "surprise"

    sm = smach.StateMachine(outcomes=["done"])
    with sm:
        smach.StateMachine.add("LIAR", Liar())
    with pytest.raises(smach.InvalidTransitionError, match="surprise"):
        sm.execute()


def test_exception_in_child_becomes_invalid_user_code_with_traceback() -> None:
    class Boom(smach.State):
        def __init__(self) -> None:
            smach.State.__init__(self, outcomes=["done"])

        def execute(self, ud: Any) -> str:
            raise ValueError("kaboom")

    sm = smach.StateMachine(outcomes=["done"])
    with sm:
        smach.StateMachine.add("BOOM", Boom())
    with pytest.raises(smach.InvalidUserCodeError) as info:
        sm.execute()
    assert "kaboom" in str(info.value) and "Traceback" in str(info.value)
    # upstream raises it inside the except clause (implicit chaining), the core from it
    assert isinstance(info.value.__cause__ or info.value.__context__, ValueError)
    if not UPSTREAM:  # the core's extras: the traceback alone, and explicit chaining
        assert "Traceback" in (info.value.traceback or "")
        assert isinstance(info.value.__cause__, ValueError)
        assert not sm.is_running() and sm.get_active_states() == ["None"]


def test_callbacks_get_userdata_states_outcome_and_args() -> None:
    calls: list[Any] = []
    sm = chain("A", "B")
    sm.register_start_cb(lambda ud, initial, tag: calls.append(("start", initial, tag)), ["s"])
    sm.register_transition_cb(lambda ud, active, tag: calls.append(("trans", active, tag)), ["t"])
    sm.register_termination_cb(
        lambda ud, terminal, outcome, tag: calls.append(("end", terminal, outcome, tag)), ["e"])
    sm.execute()
    assert calls == [("start", ["A"], "s"), ("trans", ["B"], "t"), ("end", ["B"], "done", "e")]


def test_callback_exceptions_are_logged_and_swallowed(logs: Logs) -> None:
    sm = chain("A", "B")

    def bad(*args: Any) -> None:
        raise RuntimeError("callback bug")

    sm.register_start_cb(bad)
    sm.register_transition_cb(bad)
    sm.register_termination_cb(bad)
    assert sm.execute() == "done"
    assert len(logs.error) == 3 and all("callback bug" in e for e in logs.error)


def test_active_states_idle_and_while_running() -> None:
    seen: list[list[str]] = []
    sm = smach.StateMachine(outcomes=["done"])

    class Look(smach.State):
        def __init__(self) -> None:
            smach.State.__init__(self, outcomes=["done"])

        def execute(self, ud: Any) -> str:
            seen.append(sm.get_active_states())
            return "done"

    with sm:
        smach.StateMachine.add("LOOK", Look())
    assert sm.get_active_states() == ["None"] and not sm.is_running()
    sm.execute()
    assert seen == [["LOOK"]] and sm.get_active_states() == ["None"]


def test_set_initial_state_and_userdata() -> None:
    runs: list[str] = []
    sm = smach.StateMachine(outcomes=["done"])
    with sm:
        smach.StateMachine.add("A", Returns("next", runs=runs, name="A"), {"next": "B"})
        smach.StateMachine.add("B", Returns(runs=runs, name="B"))
    ud = smach.UserData()
    ud.x = 1
    sm.set_initial_state(["B"], ud)
    assert sm.get_initial_states() == ["B"] and sm.userdata.x == 1
    sm.execute()
    assert runs == ["B"]


@builtin_only("upstream logs a warning and takes the first of several initial states, and "
              "takes an unknown one (execute() then fails its consistency check)")
def test_set_initial_state_rejects_several_or_unknown_states() -> None:
    sm = chain("A", "B")
    with pytest.raises(smach.InvalidStateError):
        sm.set_initial_state(["A", "B"])
    with pytest.raises(smach.InvalidStateError):
        sm.set_initial_state(["GHOST"])
    assert sm.get_initial_states() == ["A"]


def test_internal_edges_list_every_transition() -> None:
    sm = smach.StateMachine(outcomes=["done", "failed"])
    with sm:
        smach.StateMachine.add("A", Returns(outcomes=["ok", "failed"]), {"ok": "B"})
        smach.StateMachine.add("B", Returns(), {"done": "done"})
    assert sorted(sm.get_internal_edges(), key=str) == sorted(
        [("ok", "A", "B"), ("failed", "A", None), ("done", "B", "done")], key=str)


def test_preempt_serviced_by_child_follows_its_transition() -> None:
    waiter = WaitsForPreempt(service=True)
    runs: list[str] = []
    sm = smach.StateMachine(outcomes=["done", "preempted"])
    with sm:
        smach.StateMachine.add("WAIT", waiter, {"preempted": "preempted", "done": "AFTER"})
        smach.StateMachine.add("AFTER", Returns(runs=runs, name="AFTER"))
    result: list[Any] = []
    thread = threading.Thread(target=lambda: result.append(sm.execute()))
    thread.start()
    assert waiter.started.wait(5)
    sm.request_preempt()
    thread.join(5)
    assert result == ["preempted"] and runs == []
    assert not sm.preempt_requested() and not waiter.preempt_requested()


@builtin_only("upstream (noetic and standalone-smach) runs the next state, with the preempt "
              "passed on to it: see test_preempt_not_serviced_is_passed_on_to_the_next_state")
def test_preempt_not_serviced_stops_before_the_next_state() -> None:
    waiter = WaitsForPreempt(service=False, outcome_if_not="done")
    runs: list[str] = []
    sm = smach.StateMachine(outcomes=["done", "preempted"])
    with sm:
        smach.StateMachine.add("WAIT", waiter, {"done": "AFTER", "preempted": "preempted"})
        smach.StateMachine.add("AFTER", Returns(runs=runs, name="AFTER"))
    result: list[Any] = []
    thread = threading.Thread(target=lambda: result.append(sm.execute()))
    thread.start()
    assert waiter.started.wait(5)
    sm.request_preempt()
    thread.join(5)
    assert result == ["preempted"] and runs == []
    assert not waiter.preempt_requested()  # withdrawn, so the next run starts clean


class DoesWorkUnlessPreempted(smach.State):
    """What every project state does first: a preempt requested before it runs ends it."""

    def __init__(self, work: list[str]) -> None:
        smach.State.__init__(self, outcomes=["done", "preempted"])
        self.work = work

    def execute(self, ud: Any) -> str:
        if self.preempt_requested():
            self.service_preempt()
            return "preempted"
        self.work.append("worked")
        return "done"


def test_preempt_not_serviced_is_passed_on_to_the_next_state() -> None:
    # Both backends: a state that checks the flag before acting ends the machine preempted
    # without acting (the core does not run it at all; upstream runs it preempted).
    waiter = WaitsForPreempt(service=False, outcome_if_not="done")
    work: list[str] = []
    after = DoesWorkUnlessPreempted(work)
    sm = smach.StateMachine(outcomes=["done", "preempted"])
    with sm:
        smach.StateMachine.add("WAIT", waiter, {"done": "AFTER", "preempted": "preempted"})
        smach.StateMachine.add("AFTER", after)
    result: list[Any] = []
    thread = threading.Thread(target=lambda: result.append(sm.execute()))
    thread.start()
    assert waiter.started.wait(5)
    sm.request_preempt()
    thread.join(5)
    assert result == ["preempted"] and work == []
    assert not waiter.preempt_requested() and not after.preempt_requested()
    assert not sm.preempt_requested()


def test_a_preempt_no_state_services() -> None:
    # Pins the difference: the core ends preempted and clears the flag; upstream runs on to
    # the end, and the flag stays set on the machine (its next run starts preempted).
    waiter = WaitsForPreempt(service=False, outcome_if_not="done")
    sm = smach.StateMachine(outcomes=["done", "preempted"])
    with sm:
        smach.StateMachine.add("WAIT", waiter, {"done": "AFTER", "preempted": "preempted"})
        smach.StateMachine.add("AFTER", Returns())
    result: list[Any] = []
    thread = threading.Thread(target=lambda: result.append(sm.execute()))
    thread.start()
    assert waiter.started.wait(5)
    sm.request_preempt()
    thread.join(5)
    if UPSTREAM:
        assert result == ["done"] and sm.preempt_requested()
    else:
        assert result == ["preempted"] and not sm.preempt_requested()


def test_preempt_reaches_nested_active_child() -> None:
    waiter = WaitsForPreempt()
    inner = smach.StateMachine(outcomes=["done", "preempted"])
    with inner:
        smach.StateMachine.add("WAIT", waiter)
    outer = smach.StateMachine(outcomes=["done", "preempted"])
    with outer:
        smach.StateMachine.add("INNER", inner)
    result: list[Any] = []
    thread = threading.Thread(target=lambda: result.append(outer.execute()))
    thread.start()
    assert waiter.started.wait(5)
    outer.request_preempt()
    thread.join(5)
    assert result == ["preempted"]


@builtin_only("upstream's containers hold threading locks: they neither pickle nor deepcopy")
def test_machine_of_module_level_states_pickles_and_deepcopies() -> None:
    sm = chain("A", "B")
    sm.execute()
    for clone in (pickle.loads(pickle.dumps(sm)), copy.deepcopy(sm)):
        assert clone.execute() == "done"
        assert list(clone.get_children()) == ["A", "B"]


def test_shutdown_check_stops_the_run_loop() -> None:
    runs: list[str] = []

    class ShutsDown(Returns):
        def execute(self, ud: Any) -> str:
            smach.set_shutdown_check(lambda: True)  # the process starts shutting down
            return super().execute(ud)

    sm = smach.StateMachine(outcomes=["done"])
    with sm:
        smach.StateMachine.add("A", ShutsDown("next", runs=runs, name="A"), {"next": "B"})
        smach.StateMachine.add("B", Returns(runs=runs, name="B"))
    assert sm.execute() is None and runs == ["A"]
    assert smach.is_shutdown()


@builtin_only("the core runs the first state before it polls the shutdown check; upstream "
              "polls before every state, so it runs none")
def test_shutdown_check_is_polled_after_each_state() -> None:
    runs: list[str] = []
    sm = smach.StateMachine(outcomes=["done"])
    with sm:
        smach.StateMachine.add("A", Returns("next", runs=runs, name="A"), {"next": "B"})
        smach.StateMachine.add("B", Returns(runs=runs, name="B"))
    smach.set_shutdown_check(lambda: True)
    assert sm.execute() is None and runs == ["A"]


def test_set_loggers_routes_messages(logs: Logs) -> None:
    smach.loginfo("i")
    smach.logwarn("w")
    smach.logerr("e")
    smach.logdebug("d")
    assert (logs.info, logs.warn, logs.error, logs.debug) == (["i"], ["w"], ["e"], ["d"])


def test_structure_changes_after_a_run_are_seen() -> None:
    runs: list[str] = []
    sm = smach.StateMachine(outcomes=["done"])
    with sm:
        smach.StateMachine.add("A", Returns("next", runs=runs, name="A"), {"next": "B"})
        smach.StateMachine.add("B", Returns(runs=runs, name="B"))
    sm.execute()
    b = sm.get_children()["B"]
    b.register_output_keys(["late"])

    class Late(smach.State):
        def __init__(self) -> None:
            smach.State.__init__(self, outcomes=["done"], output_keys=["late"])

        def execute(self, ud: Any) -> str:
            ud.late = 1
            return "done"

    with sm:
        smach.StateMachine.add("C", Late())
    sm.set_initial_state(["C"])
    sm.execute()
    assert sm.userdata.late == 1


def test_duck_typed_child_states_run() -> None:
    class Duck:
        """Not a smach.State: only the methods a container calls."""

        def get_registered_outcomes(self) -> tuple[str, ...]:
            return ("done",)

        def get_registered_input_keys(self) -> tuple[str, ...]:
            return ()

        def get_registered_output_keys(self) -> tuple[str, ...]:
            return ()

        def execute(self, ud: Any) -> str:
            return "done"

        def preempt_requested(self) -> bool:
            return False

        def request_preempt(self) -> None:
            pass

        def recall_preempt(self) -> None:
            pass

    sm = smach.StateMachine(outcomes=["done"])
    with sm:
        smach.StateMachine.add("DUCK", Duck())  # type: ignore[arg-type]
    assert sm.execute() == "done" and sm.execute() == "done"
