"""Sequence and Iterator."""

from __future__ import annotations

from typing import Any

import pytest

import smach_compat as smach

from .conftest import Returns, builtin_only

CHECK_RAISES = ("fix: the core raises at close(); upstream logs the failed consistency check "
                "(a Sequence) or checks nothing (an Iterator)")


def test_sequence_chains_states_by_connector_outcome() -> None:
    runs: list[str] = []
    seq = smach.Sequence(outcomes=["succeeded", "aborted"], connector_outcome="succeeded")
    with seq:
        for name in "ABC":
            smach.Sequence.add(name, Returns("succeeded", ["succeeded", "aborted"], runs, name))
    assert seq.execute() == "succeeded" and runs == ["A", "B", "C"]


def test_sequence_other_outcomes_leave_early() -> None:
    runs: list[str] = []
    seq = smach.Sequence(outcomes=["succeeded", "aborted"], connector_outcome="succeeded")
    with seq:
        smach.Sequence.add("A", Returns("aborted", ["succeeded", "aborted"], runs, "A"))
        smach.Sequence.add("B", Returns("succeeded", ["succeeded", "aborted"], runs, "B"))
    assert seq.execute() == "aborted" and runs == ["A"]


def test_sequence_last_connector_ends_with_that_outcome() -> None:
    # fix: upstream returns None
    seq = smach.Sequence(outcomes=["next", "aborted"], connector_outcome="next")
    with seq:
        smach.Sequence.add("A", Returns("next", ["next", "aborted"]))
    assert seq.execute() == "next"


@builtin_only(CHECK_RAISES)
def test_sequence_last_connector_without_container_outcome_fails_at_close() -> None:
    seq = smach.Sequence(outcomes=["succeeded", "aborted"], connector_outcome="next")
    with pytest.raises(smach.InvalidTransitionError, match="next"), seq:
        smach.Sequence.add("A", Returns("next", ["next", "aborted"]))


def test_sequence_explicit_transitions_are_kept_for_other_outcomes() -> None:
    runs: list[str] = []
    seq = smach.Sequence(outcomes=["succeeded", "aborted"], connector_outcome="succeeded")
    with seq:
        smach.Sequence.add("A", Returns("aborted", ["succeeded", "aborted"], runs, "A"),
                           transitions={"aborted": "C"})
        smach.Sequence.add("B", Returns("succeeded", ["succeeded", "aborted"], runs, "B"))
        smach.Sequence.add("C", Returns("succeeded", ["succeeded", "aborted"], runs, "C"))
    assert seq.execute() == "succeeded" and runs == ["A", "C"]


class Collect(smach.State):
    """Appends the current item to ``seen``; breaks with 'stop' on item == stop_at."""

    def __init__(self, stop_at: Any = None) -> None:
        smach.State.__init__(self, outcomes=["continue", "stop"], input_keys=["item"],
                             io_keys=["seen"])
        self.stop_at = stop_at

    def execute(self, ud: Any) -> str:
        ud.seen = ud.seen + [ud.item]
        return "stop" if ud.item == self.stop_at else "continue"


def iterator(it: Any, state: smach.State, outcomes: list[str] | None = None,
             **contained: Any) -> smach.Iterator:
    itr = smach.Iterator(outcomes=outcomes or ["found", "exhausted"], input_keys=["seen"],
                         output_keys=["seen"], it=it, it_label="item",
                         exhausted_outcome="exhausted")
    with itr:
        smach.Iterator.set_contained_state("COLLECT", state, **contained)
    return itr


def run(itr: smach.Iterator) -> tuple[Any, list[Any]]:
    ud = smach.UserData()
    ud.seen = []
    return itr.execute(ud), ud.seen


def test_iterator_runs_once_per_item_then_exhausts() -> None:
    itr = iterator([1, 2, 3], Collect(), loop_outcomes=["continue"],
                   final_outcome_map={"stop": "found"})
    assert run(itr) == ("exhausted", [1, 2, 3])


def test_iterator_break_outcome_maps_through_final_outcome_map() -> None:
    itr = iterator([1, 2, 3], Collect(stop_at=2), loop_outcomes=["continue"],
                   break_outcomes=["stop"], final_outcome_map={"stop": "found"})
    assert run(itr) == ("found", [1, 2])


def test_iterator_takes_a_callable_returning_the_items() -> None:
    itr = iterator(lambda: range(2), Collect(), loop_outcomes=["continue"],
                   final_outcome_map={"stop": "found"})
    assert run(itr) == ("exhausted", [0, 1])
    assert run(itr) == ("exhausted", [0, 1])  # called again on each run


def test_iterator_without_loop_outcomes_loops_on_all_but_break() -> None:
    itr = iterator([1, 2, 3], Collect(stop_at=3), break_outcomes=["stop"],
                   final_outcome_map={"stop": "found"})
    assert run(itr) == ("found", [1, 2, 3])


@builtin_only("fix: upstream appends exhausted_outcome to the caller's list")
def test_iterator_does_not_mutate_the_callers_outcomes() -> None:
    # fix: upstream appends exhausted_outcome to the caller's list
    outcomes = ["found"]
    itr = smach.Iterator(outcomes=outcomes, input_keys=[], output_keys=[], it=[],
                         exhausted_outcome="exhausted")
    assert outcomes == ["found"]
    assert set(itr.get_registered_outcomes()) == {"found", "exhausted"}


@builtin_only("fix: upstream passes the Iterator's whole userdata to the child")
def test_iterator_child_sees_only_its_declared_keys() -> None:
    # fix: upstream passes the Iterator's whole userdata
    class Snoop(smach.State):
        def __init__(self) -> None:
            smach.State.__init__(self, outcomes=["continue"], input_keys=["item"])

        def execute(self, ud: Any) -> str:
            _ = ud.seen
            return "continue"

    itr = iterator([1], Snoop(), loop_outcomes=["continue"])
    with pytest.raises(smach.InvalidUserCodeError, match="seen"):
        run(itr)


def test_iterator_structure_queries() -> None:
    itr = iterator([1], Collect(), loop_outcomes=["continue"],
                   final_outcome_map={"stop": "found"})
    assert itr.get_initial_states() == ["COLLECT"]
    assert set(map(tuple, itr.get_internal_edges())) == {("continue", "COLLECT", "COLLECT"),
                                             ("stop", "COLLECT", "found")}


@builtin_only("an idle upstream Iterator (and Concurrence) answers [] where its StateMachine, "
              "and every container of the core, answers ['None']")
def test_idle_iterator_has_the_none_active_state() -> None:
    itr = iterator([1], Collect(), loop_outcomes=["continue"],
                   final_outcome_map={"stop": "found"})
    assert itr.get_active_states() == ["None"]


@builtin_only(CHECK_RAISES)
def test_iterator_with_unmapped_break_outcome_fails_at_close() -> None:
    itr = smach.Iterator(outcomes=["done"], input_keys=[], output_keys=[], it=[])
    with pytest.raises(smach.InvalidTransitionError, match="stop"), itr:
        smach.Iterator.set_contained_state("C", Collect(), loop_outcomes=["continue"])


@builtin_only("upstream's Iterator, preempted between items, stops but returns the child's "
              "last outcome through final_outcome_map (here 'continue'), not 'preempted'")
def test_iterator_preempted_between_items_runs_nothing_further() -> None:
    seen: list[Any] = []
    itr: smach.Iterator

    class PreemptAfterFirst(smach.State):
        def __init__(self) -> None:
            smach.State.__init__(self, outcomes=["continue"], input_keys=["item"])

        def execute(self, ud: Any) -> str:
            seen.append(ud.item)
            itr.request_preempt()
            return "continue"

    itr = smach.Iterator(outcomes=["preempted"], input_keys=[], output_keys=[],
                         it=[1, 2, 3], it_label="item")
    with itr:
        smach.Iterator.set_contained_state("P", PreemptAfterFirst(), loop_outcomes=["continue"])
    # upstream's Iterator.execute needs the userdata argument (its StateMachine's does not)
    assert itr.execute(smach.UserData()) == "preempted" and seen == [1]
    assert not itr.preempt_requested()
