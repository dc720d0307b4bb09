"""Concurrence: threads, outcome_map, outcome_cb, child termination, preemption."""

from __future__ import annotations

import threading
from typing import Any

import pytest

import smach_compat as smach

from .conftest import UPSTREAM, Returns, WaitsForPreempt, builtin_only

#: standalone-smach's Concurrence.execute calls Thread.isAlive (gone since Python 3.9): every
#: run raises AttributeError there. (The project builds no Concurrence.)
CANNOT_RUN = builtin_only("standalone-smach's Concurrence cannot run on Python >= 3.9 "
                          "(it calls Thread.isAlive)")


def concurrence(children: dict[str, smach.State], **kwargs: Any) -> smach.Concurrence:
    kwargs.setdefault("outcomes", ["succeeded", "aborted", "preempted"])
    kwargs.setdefault("default_outcome", "aborted")
    cc = smach.Concurrence(**kwargs)
    with cc:
        for label, state in children.items():
            smach.Concurrence.add(label, state)
    return cc


def run_in_thread(state: smach.State) -> tuple[threading.Thread, list[Any]]:
    result: list[Any] = []
    thread = threading.Thread(target=lambda: result.append(state.execute()), daemon=True)
    thread.start()
    return thread, result


@CANNOT_RUN
def test_each_child_runs_in_its_own_thread() -> None:
    names: set[str] = set()
    barrier = threading.Barrier(2, timeout=5)

    class Meet(smach.State):
        def __init__(self) -> None:
            smach.State.__init__(self, outcomes=["done"])

        def execute(self, ud: Any) -> str:
            names.add(threading.current_thread().name)
            barrier.wait()  # both must run at once, or this times out
            return "done"

    cc = concurrence({"A": Meet(), "B": Meet()},
                     outcome_map={"succeeded": {"A": "done", "B": "done"}})
    assert cc.execute() == "succeeded"
    assert len(names) == 2


@CANNOT_RUN
def test_outcome_map_needs_every_condition() -> None:
    cc = concurrence({"A": Returns("done", ["done", "fail"]), "B": Returns("fail", ["done", "fail"])},
                     outcome_map={"succeeded": {"A": "done", "B": "done"}})
    assert cc.execute() == "aborted"  # default outcome


@CANNOT_RUN
def test_most_specific_outcome_map_entry_wins() -> None:
    cc = concurrence({"A": Returns("done"), "B": Returns("done")},
                     outcome_map={"aborted": {"A": "done"},
                                  "succeeded": {"A": "done", "B": "done"}})
    assert cc.execute() == "succeeded"


@CANNOT_RUN
def test_outcome_cb_overrides_outcome_map() -> None:
    seen: list[dict[str, Any]] = []

    def cb(outcomes: dict[str, Any]) -> str:
        seen.append(outcomes)
        return "preempted"

    cc = concurrence({"A": Returns("done")}, outcome_map={"succeeded": {"A": "done"}},
                     outcome_cb=cb)
    assert cc.execute() == "preempted" and seen == [{"A": "done"}]


@CANNOT_RUN
def test_child_termination_cb_truthy_preempts_the_rest() -> None:
    waiter = WaitsForPreempt()
    calls: list[dict[str, Any]] = []

    def on_child(outcomes: dict[str, Any]) -> bool:
        calls.append(dict(outcomes))
        return outcomes.get("FAST") == "done"

    cc = concurrence({"FAST": Returns("done"), "SLOW": waiter},
                     outcome_map={"succeeded": {"FAST": "done", "SLOW": "preempted"}},
                     child_termination_cb=on_child)
    assert cc.execute() == "succeeded"
    assert calls[0] == {"FAST": "done", "SLOW": None} and len(calls) == 2


@CANNOT_RUN
def test_preempting_the_concurrence_returns_preempted() -> None:
    a, b = WaitsForPreempt(), WaitsForPreempt()
    cc = concurrence({"A": a, "B": b}, outcome_map={"succeeded": {"A": "preempted"}})
    thread, result = run_in_thread(cc)
    assert a.started.wait(5) and b.started.wait(5)
    cc.request_preempt()
    thread.join(5)
    assert result == ["preempted"] and not cc.preempt_requested()


@CANNOT_RUN
def test_exception_in_a_child_raises_invalid_state() -> None:
    class Boom(smach.State):
        def __init__(self) -> None:
            smach.State.__init__(self, outcomes=["done"])

        def execute(self, ud: Any) -> str:
            raise RuntimeError("child bug")

    cc = concurrence({"OK": Returns("done"), "BOOM": Boom()})
    with pytest.raises(smach.InvalidStateError, match="child bug"):
        cc.execute()
    assert not cc.is_running()


@builtin_only("fix: an empty upstream Concurrence is accepted (and would hang)")
def test_empty_concurrence_raises_at_close() -> None:
    # fix: upstream hangs on execute
    cc = smach.Concurrence(outcomes=["done"], default_outcome="done")
    with pytest.raises(smach.InvalidConstructionError), cc:
        pass


def test_default_outcome_must_be_an_outcome() -> None:
    with pytest.raises(smach.InvalidStateError):
        smach.Concurrence(outcomes=["done"], default_outcome="nope")


@builtin_only("upstream's check raises a bare KeyError for the unknown child")
def test_outcome_map_naming_an_unknown_child_fails_at_close() -> None:
    cc = smach.Concurrence(outcomes=["done"], default_outcome="done",
                           outcome_map={"done": {"GHOST": "done"}})
    with pytest.raises(smach.InvalidStateError, match="GHOST"), cc:
        smach.Concurrence.add("A", Returns())


@CANNOT_RUN
def test_children_share_userdata_through_remappers() -> None:
    class Put(smach.State):
        def __init__(self, key: str) -> None:
            smach.State.__init__(self, outcomes=["done"], input_keys=["x"], output_keys=[key])
            self.key = key

        def execute(self, ud: Any) -> str:
            setattr(ud, self.key, ud.x + 1)
            return "done"

    cc = smach.Concurrence(outcomes=["done"], default_outcome="done", input_keys=["x"],
                           output_keys=["a", "b"])
    with cc:
        smach.Concurrence.add("A", Put("a"))
        smach.Concurrence.add("B", Put("out"), remapping={"out": "b"})
    parent = smach.UserData()
    parent.x = 1
    assert cc.execute(parent) == "done"
    assert parent.a == 2 and parent.b == 2


def test_concurrence_structure_queries() -> None:
    cc = concurrence({"A": Returns(), "B": Returns()},
                     outcome_map={"succeeded": {"A": "done", "B": "done"}})
    assert sorted(cc.get_initial_states()) == ["A", "B"]
    if not UPSTREAM:  # an idle upstream Concurrence answers []
        assert cc.get_active_states() == ["None"]
    assert set(cc.get_internal_edges()) == {("done", "A", "succeeded"), ("done", "B", "succeeded")}
    assert set(cc.get_children()) == {"A", "B"}


@CANNOT_RUN
def test_transition_cb_fires_as_each_child_starts_and_ends_and_termination_once() -> None:
    events: list[Any] = []
    cc = concurrence({"A": Returns(), "B": Returns()})
    cc.register_start_cb(lambda ud, initial: events.append(("start", sorted(initial))))
    cc.register_transition_cb(lambda ud, active: events.append(("trans", len(active))))
    cc.register_termination_cb(lambda ud, terminal, outcome: events.append(("end", outcome)))
    cc.execute()
    assert events[0] == ("start", ["A", "B"]) and events[-1] == ("end", "aborted")
    transitions = [e[1] for e in events[1:-1]]  # active children each time (as upstream SMACH)
    assert len(transitions) == 4 and transitions[-1] == 0 and max(transitions) <= 2


@CANNOT_RUN
def test_concurrence_deepcopies_and_runs() -> None:
    import copy

    cc = concurrence({"A": Returns(), "B": Returns()},
                     outcome_map={"succeeded": {"A": "done", "B": "done"}})
    assert copy.deepcopy(cc).execute() == "succeeded"
