"""A skill call's budget of attempts as a SMACH container, so that every attempt and every
change of viewpoint between two attempts is a state of the machine (and so a transition in
introspection, the viewer and the trace), not a loop hidden inside a leaf.

::

    <LABEL>_ATTEMPTS                    (userdata: attempt = 1, 2, ...)
      <LABEL>         the skill leaf: one goal per run
          succeeded / preempted / unavailable  -> the container's outcome
          aborted / cancelled / rejected / timeout -> RETRY
      RETRY           is there budget left, and can another attempt help?
          retry -> CHOOSE_RECOVERY (when the call has a recovery) or <LABEL>
          else  -> the container ends with the leaf's last outcome
      CHOOSE_RECOVERY which recovery step comes before the next attempt ("same": none)
      <STEPS>         the recovery's states (turn the head, step aside, ask again, ...),
                      each going on to the next step or to <LABEL>
      GIVE_UP         ends the call when a step that must succeed did not (ask again unheard)

A `Recovery` supplies the steps, built once with the machine, and chooses the first step
of each retry when the machine runs; the leaf keeps one `ActionRecord` over all attempts.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any, Protocol

import smach_compat as smach
from states.action_state import (
    ABORTED,
    ATTEMPT_KEY,
    CANCELLED,
    OUTCOMES,
    PREEMPTED,
    REJECTED,
    SUCCEEDED,
    TIMEOUT,
    UNAVAILABLE,
    ActionRecord,
    ActionState,
    FromUserdata,
    resolve,
)

#: A budget of attempts: a number, or one computed when the call runs (from the beliefs or
#: from userdata: a room search has one more attempt per placement of the room).
Budget = int | Callable[[], int] | FromUserdata[int]

#: Outcomes of a leaf after which RETRY decides (the others end the call at once).
RETRYABLE = (ABORTED, CANCELLED, REJECTED, TIMEOUT)
RETRY = "retry"
SAME_VIEW = "same"
RETRY_LABEL, CHOOSE_LABEL, GIVE_UP_LABEL = "RETRY", "CHOOSE_RECOVERY", "GIVE_UP"


@dataclass
class RecoveryStep:
    """One state a recovery runs between two attempts.

    ``then`` is the label of the step after it ("" = the next attempt); when a ``needed``
    step does not succeed the call gives up (asking again that nobody heard helps nobody).
    """

    label: str
    state: smach.State
    then: str = ""
    needed: bool = False


class Recovery(Protocol):
    """What the robot does before a retry: its steps, and which one comes first now."""

    def steps(self) -> list[RecoveryStep]:
        """The states, built once with the machine."""
        ...

    def reset(self) -> None:
        """A new call starts (its first attempt is about to run)."""
        ...

    def choose(self, attempt: int, record: ActionRecord, ud: Any) -> str | None:
        """The label of the first step before ``attempt`` (2, 3, ...), or None to try again
        from where the robot is. ``ud`` is the container's userdata (`keys` of it)."""
        ...

    @property
    def keys(self) -> tuple[str, ...]:
        """The userdata keys `choose` reads (and may update)."""
        ...


class RetryDecision(smach.State):
    """RETRY (and GIVE_UP, with ``give_up``): another attempt, or end the call with the
    leaf's last outcome (its record is then handed on)."""

    def __init__(self, leaf: ActionState, budget: Budget, give_up: bool = False) -> None:
        outcomes = [*RETRYABLE, PREEMPTED] if give_up else [RETRY, *RETRYABLE, PREEMPTED]
        reads = list(budget.keys) if isinstance(budget, FromUserdata) else []
        smach.State.__init__(self, outcomes=outcomes, input_keys=[ATTEMPT_KEY, *reads], output_keys=[ATTEMPT_KEY])
        self.leaf, self.budget, self.give_up = leaf, budget, give_up

    def execute(self, ud: Any) -> str:
        leaf = self.leaf
        if self.preempt_requested():
            self.service_preempt()
            return leaf.stop()
        record, attempt = leaf.record, int(ud[ATTEMPT_KEY])
        if not self.give_up and attempt < max(1, int(resolve(self.budget, ud))) and leaf.should_retry(record):
            ud[ATTEMPT_KEY] = attempt + 1
            return RETRY
        leaf.finish()
        return record.outcome if record.outcome in RETRYABLE else ABORTED


class ChooseRecovery(smach.State):
    """CHOOSE_RECOVERY: asks the recovery which of its steps comes first."""

    def __init__(self, leaf: ActionState, recovery: Recovery, firsts: list[str]) -> None:
        keys = [ATTEMPT_KEY, *recovery.keys]
        smach.State.__init__(self, outcomes=[*[f.lower() for f in firsts], SAME_VIEW, PREEMPTED],
                             input_keys=keys, output_keys=list(recovery.keys))
        self.leaf, self.recovery, self.firsts = leaf, recovery, firsts

    def execute(self, ud: Any) -> str:
        if self.preempt_requested():
            self.service_preempt()
            return self.leaf.stop()
        first = self.recovery.choose(int(ud[ATTEMPT_KEY]), self.leaf.record, ud)
        return first.lower() if first in self.firsts else SAME_VIEW


def _first_attempt(ud: Any, _initial: Any, recovery: Recovery | None) -> None:
    ud[ATTEMPT_KEY] = 1
    if recovery is not None:
        recovery.reset()


def _end_of_call(_ud: Any, _terminal: Any, outcome: Any, leaf: ActionState) -> None:
    """A call preempted during a recovery step ends there: the leaf's record says so."""
    if not leaf.finished:
        leaf.stop()


class AttemptBudget(smach.StateMachine):
    """``leaf`` tried up to ``budget`` times (a callable is asked when it runs), with the
    ``recovery``'s steps between attempts; outcomes are the leaf's (see the module docstring)."""

    def __init__(self, leaf: ActionState, budget: Budget, recovery: Recovery | None = None) -> None:
        smach.StateMachine.__init__(self, outcomes=list(OUTCOMES))
        self.leaf, self.budget, self.recovery = leaf, budget, recovery
        self.label = f"{leaf.label}_ATTEMPTS"
        leaf.register_input_keys([ATTEMPT_KEY])
        self.userdata[ATTEMPT_KEY] = 1
        steps = recovery.steps() if recovery is not None else []
        firsts = [s.label for s in steps]
        retry = RetryDecision(leaf, budget)
        ends: dict[str, str | None] = {str(o): str(o) for o in (*RETRYABLE, PREEMPTED)}
        with self:
            smach.StateMachine.add(leaf.label, leaf, transitions={
                SUCCEEDED: SUCCEEDED, PREEMPTED: PREEMPTED, UNAVAILABLE: UNAVAILABLE,
                **{o: RETRY_LABEL for o in RETRYABLE}})
            after_retry = CHOOSE_LABEL if steps else leaf.label
            smach.StateMachine.add(RETRY_LABEL, retry, transitions={RETRY: after_retry, **ends})
            if recovery is not None and steps:
                smach.StateMachine.add(CHOOSE_LABEL, ChooseRecovery(leaf, recovery, firsts), transitions={
                    **{f.lower(): f for f in firsts}, SAME_VIEW: leaf.label, PREEMPTED: PREEMPTED})
                for step in steps:
                    nxt = step.then or leaf.label
                    failed = GIVE_UP_LABEL if step.needed else nxt
                    smach.StateMachine.add(step.label, step.state, transitions={
                        o: (nxt if o == SUCCEEDED else PREEMPTED if o == PREEMPTED else failed)
                        for o in step.state.get_registered_outcomes()})
                if any(s.needed for s in steps):
                    smach.StateMachine.add(GIVE_UP_LABEL, RetryDecision(leaf, budget, give_up=True), transitions=ends)
        self.register_start_cb(_first_attempt, [recovery])
        self.register_termination_cb(_end_of_call, [leaf])
        expose_keys(self, own=(ATTEMPT_KEY,))


def expose_keys(container: Any, own: tuple[str, ...] = ()) -> None:
    """Declare on ``container`` the userdata keys its children read and write (all but its
    ``own``), so they pass through it from and to the machine above."""
    inputs: dict[str, None] = {}
    outputs: dict[str, None] = {}
    for child in container.get_children().values():
        inputs.update(dict.fromkeys(child.get_registered_input_keys()))
        outputs.update(dict.fromkeys(child.get_registered_output_keys()))
    container.register_input_keys([k for k in inputs if k not in own])
    container.register_output_keys([k for k in outputs if k not in own])


def with_attempts(leaf: ActionState, budget: Budget, recovery: Recovery | None = None) -> smach.State:
    """``leaf`` in an `AttemptBudget`, or the leaf itself when one attempt is all it gets."""
    if recovery is None and isinstance(budget, int) and budget <= 1:
        return leaf
    return AttemptBudget(leaf, budget, recovery)
