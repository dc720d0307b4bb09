"""Transition events carry the outcome; start/termination events frame each container."""

from __future__ import annotations

import pickle
import threading
from typing import Any

import pytest

import smach_compat as smach
from gpsr_smach.introspection import (
    EventBus,
    EventRecorder,
    StartEvent,
    TerminationEvent,
    TransitionEvent,
    instrument,
    instrumented,
)


class Returns(smach.State):
    def __init__(self, outcome: str, outcomes: list[str] | None = None) -> None:
        smach.State.__init__(self, outcomes=outcomes or [outcome])
        self.outcome = outcome

    def execute(self, ud: Any) -> str:
        return self.outcome


class Clock:
    """A deterministic clock: 1.0, 2.0, ... (no wall-clock in tests)."""

    def __init__(self) -> None:
        self.now = 0.0

    def __call__(self) -> float:
        self.now += 1.0
        return self.now


def nested() -> smach.StateMachine:
    sm = smach.StateMachine(outcomes=["succeeded", "aborted"])
    with sm:
        smach.StateMachine.add("A", Returns("ok", ["ok", "fail"]), {"ok": "SUB", "fail": "aborted"})
        sub = smach.StateMachine(outcomes=["done"])
        with sub:
            smach.StateMachine.add("X", Returns("next"), {"next": "Y"})
            smach.StateMachine.add("Y", Returns("done"))
        smach.StateMachine.add("SUB", sub, {"done": "succeeded"})
    return sm


UPSTREAM = smach.BACKEND == "upstream"


def builtin_only(reason: str) -> pytest.MarkDecorator:
    """Skipped on upstream smach (GPSR_SMACH_BACKEND=upstream), saying why."""
    return pytest.mark.skipif(UPSTREAM, reason=f"built-in core only: {reason}")


def test_transitions_carry_outcome_and_target_in_order() -> None:
    sm, rec = nested(), EventRecorder()
    instrument(sm, rec, root_path="ROOT", clock=Clock())
    assert sm.execute() == "succeeded"
    assert [(e.container_path, e.from_state, e.outcome, e.to_state) for e in rec.transitions()] == [
        ("ROOT", "A", "ok", "SUB"),
        ("ROOT/SUB", "X", "next", "Y"),
        ("ROOT/SUB", "Y", "done", None),
        ("ROOT", "SUB", "done", None),
    ]
    times = [e.time for e in rec.events]
    assert times == sorted(times)


def test_start_and_termination_events_frame_each_container() -> None:
    sm, rec = nested(), EventRecorder()
    instrument(sm, rec, clock=Clock())
    sm.execute()
    kinds = [(type(e).__name__, e.container_path) for e in rec.events
             if not isinstance(e, TransitionEvent)]
    assert kinds == [("StartEvent", "SM_ROOT"), ("StartEvent", "SM_ROOT/SUB"),
                     ("TerminationEvent", "SM_ROOT/SUB"), ("TerminationEvent", "SM_ROOT")]
    start = rec.events[0]
    end = rec.events[-1]
    assert isinstance(start, StartEvent) and start.initial_states == ("A",)
    assert isinstance(end, TerminationEvent) and end.outcome == "succeeded"
    assert end.terminal_states == ("SUB",)


@builtin_only("standalone-smach's Concurrence cannot run on Python >= 3.9 (Thread.isAlive)")
def test_concurrence_children_report_from_their_threads() -> None:
    cc = smach.Concurrence(["done"], "done")
    with cc:
        smach.Concurrence.add("L", Returns("left"))
        smach.Concurrence.add("R", Returns("right"))
    rec = EventRecorder()
    instrument(cc, rec, root_path="CC")
    cc.execute()
    assert sorted((e.from_state, e.outcome, e.to_state) for e in rec.transitions()) == [
        ("L", "left", None), ("R", "right", None)]


def test_iterator_loops_are_transitions_to_itself() -> None:
    it = smach.Iterator(["done"], [], [], it=[1, 2], exhausted_outcome="done")
    with it:
        smach.Iterator.set_contained_state("TRY", Returns("again"), loop_outcomes=["again"])
    rec = EventRecorder()
    instrument(it, rec, root_path="IT")
    assert it.execute(smach.UserData()) == "done"  # upstream's Iterator needs the userdata
    assert [(e.from_state, e.outcome, e.to_state) for e in rec.transitions()] == [
        ("TRY", "again", "TRY"), ("TRY", "again", None)]


def test_bus_delivers_to_subscribers_and_survives_a_failing_one() -> None:
    bus = EventBus()
    got: list[Any] = []

    def broken(event: Any) -> None:
        raise RuntimeError("subscriber bug")

    bus.subscribe(broken)
    with bus.subscribe(got.append):
        sm = nested()
        instrument(sm, bus)
        assert sm.execute() == "succeeded"
        count = len(got)
        assert count == 8
    sm.execute()
    assert len(got) == count  # unsubscribed


@builtin_only("upstream's containers hold threading locks: they never pickle")
def test_remove_restores_states_so_the_machine_pickles_again() -> None:
    sm, rec = nested(), EventRecorder()
    with instrumented(sm, rec):
        sm.execute()
    n = len(rec.events)
    sm.execute()
    assert len(rec.events) == n
    assert pickle.loads(pickle.dumps(sm)).execute() == "succeeded"


def test_preempted_run_reports_what_the_backend_did_after_an_unserviced_preempt() -> None:
    """The events say what ran. The core stops after a state that leaves a preempt
    unserviced; upstream passes the preempt on to the next state and runs it, and a next
    state that ignores the flag (as NEXT here) ends the machine as if nothing happened."""
    started = threading.Event()

    class Wait(smach.State):
        def __init__(self) -> None:
            smach.State.__init__(self, outcomes=["done"])

        def execute(self, ud: Any) -> str:
            started.set()
            for _ in range(500):
                if self.preempt_requested():
                    break
                threading.Event().wait(0.01)
            return "done"  # does not service the preempt

    sm = smach.StateMachine(outcomes=["done", "preempted"])
    with sm:
        smach.StateMachine.add("WAIT", Wait(), {"done": "NEXT"})
        smach.StateMachine.add("NEXT", Returns("done"))
    rec = EventRecorder()
    instrument(sm, rec)
    thread = threading.Thread(target=sm.execute)
    thread.start()
    assert started.wait(5)
    sm.request_preempt()
    thread.join(5)
    transitions = [(e.from_state, e.outcome, e.to_state) for e in rec.transitions()]
    end = rec.events[-1]
    assert isinstance(end, TerminationEvent)
    if UPSTREAM:
        assert transitions == [("WAIT", "done", "NEXT"), ("NEXT", "done", None)]
        assert end.outcome == "done"
    else:
        assert transitions == [("WAIT", "done", None)]
        assert end.outcome == "preempted"
