"""A generic ROS 2 action client state with bounded waits and distinct outcomes.

Upstream's ``smach_ros.SimpleActionState`` maps aborted to preempted, hangs on a rejected
goal, busy-waits on preempt and never notices a server that died mid-goal. This state:

- sends one goal per attempt and waits on the goal-response and result futures, woken by
  their done callbacks (no polling of the result), with a bound in simulated time AND a
  wall-clock cap on every wait, so a dead server or a stopped ``/clock`` cannot hang it;
- ends with one of ``succeeded``, ``aborted`` (the server aborted, or succeeded with
  ``success=false``), ``cancelled`` (the server cancelled it), ``rejected``, ``timeout``,
  ``unavailable`` (no server within ``server_wait``, or the server vanished mid-goal) and
  ``preempted`` (the state was preempted: the goal is cancelled, with a bounded wait);
- has a budget of attempts, with an optional hook that runs before each retry (another
  viewpoint for perception) and may stop the retries;
- keeps the outcome of its last call as an `ActionRecord` (reason code, message, result),
  handed to an optional callback so a task can announce why it failed.

Subclasses (one per skill) build the goal in `make_goal` and write what they learnt into
the world model in `on_success` / `on_failure`.
"""

from __future__ import annotations

import threading
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any, TypeAlias, TypeVar, Union

import smach_compat as smach
from states.errors import GoalUnavailable
from states.outcomes import ActionOutcome
from states.skill_context import SkillContextProtocol, SkillLimits
from world_model.reasons import Reason

# The outcomes by their short names (the states and the compiler's transitions use these).
SUCCEEDED = ActionOutcome.SUCCEEDED
ABORTED = ActionOutcome.ABORTED
CANCELLED = ActionOutcome.CANCELLED
REJECTED = ActionOutcome.REJECTED
TIMEOUT = ActionOutcome.TIMEOUT
UNAVAILABLE = ActionOutcome.UNAVAILABLE
PREEMPTED = ActionOutcome.PREEMPTED

#: Every outcome of an action state, in a stable order.
OUTCOMES = tuple(ActionOutcome)
#: The outcomes that mean the skill did not do its job (everything but succeeded/preempted).
FAILURES = (ABORTED, CANCELLED, REJECTED, TIMEOUT, UNAVAILABLE)

#: Reason codes (gpsr_interfaces/Reason) a retry cannot fix.
NO_RETRY_REASONS = frozenset({Reason.INVALID_GOAL, Reason.NOT_HOLDING})

T = TypeVar("T")
Lazy: TypeAlias = Union[T, Callable[[], T]]  # noqa: UP007 - a generic alias
"""A goal field given now, or computed from the beliefs when the state runs."""


def resolve(value: Any) -> Any:
    """The value of a `Lazy` field: call it if it is callable."""
    return value() if callable(value) else value


@dataclass
class ActionRecord:
    """How one skill call (all its attempts) ended."""

    skill: str
    label: str
    outcome: str = ""
    reason: str = ""
    message: str = ""
    attempts: int = 0
    result: Any = None
    skipped: bool = False
    wall_seconds: float = 0.0
    history: list[tuple[str, str]] = field(default_factory=list)  # (outcome, reason) per attempt

    @property
    def succeeded(self) -> bool:
        return self.outcome == SUCCEEDED


RetryHook = Callable[[int, ActionRecord], bool]
"""Called before attempt ``n`` (2..) with the record so far; returns False to stop retrying."""
RecordCallback = Callable[[ActionRecord], None]


class ActionState(smach.State):
    """One skill call as a SMACH leaf: see the module docstring.

    ``goal`` is a goal message, a callable returning one, or None to use `make_goal`.
    ``attempts`` is the budget (1 = no retry; a callable is asked when the state runs). ``limits`` overrides the context's bounds.
    """

    def __init__(self, ctx: SkillContextProtocol, skill: str, goal: Any = None, *, label: str = "",
                 attempts: int | Callable[[], int] = 1, limits: SkillLimits | None = None,
                 retry_hook: RetryHook | None = None, on_record: RecordCallback | None = None,
                 input_keys: tuple[str, ...] = (), output_keys: tuple[str, ...] = ()) -> None:
        smach.State.__init__(self, outcomes=list(OUTCOMES), input_keys=list(input_keys),
                             output_keys=list(output_keys))
        self.ctx = ctx
        self.skill = skill
        self.action = ctx.action_type(skill)
        self.label = label or skill.upper()
        self.attempts = attempts
        self.limits = limits or ctx.config.limits_for(skill)
        self.retry_hook = retry_hook
        self.on_record = on_record
        self._goal = goal
        self._wake = threading.Event()
        self._ud: Any = None
        self._helper: smach.State | None = None
        self.record = ActionRecord(skill, self.label)

    # ------------------------------------------------------------------ for subclasses

    def make_goal(self) -> Any:
        """The goal message of this call; raise `GoalUnavailable` when it cannot be built."""
        if self._goal is None:
            return self.action.Goal()
        return resolve(self._goal)

    def skip(self) -> str | None:
        """Return a message to succeed without calling the skill (e.g. already there), or None."""
        return None

    def check_result(self, result: Any) -> tuple[str, str] | None:
        """A skill that succeeded may still not have done what this state needs (a person seen,
        but not in the room searched): return (reason, message) to count it as aborted."""
        return None

    def on_success(self, result: Any) -> None:
        """Write what the skill found out into the world model (result.success is true)."""

    def on_failure(self, record: ActionRecord) -> None:
        """Write what a failed call tells about the world (e.g. the object is not there)."""

    def should_retry(self, record: ActionRecord) -> bool:
        """Whether another attempt could help after this failure."""
        return record.outcome in (ABORTED, CANCELLED, REJECTED, TIMEOUT) and \
            record.reason not in NO_RETRY_REASONS

    # ------------------------------------------------------------------ smach

    def request_preempt(self) -> None:
        smach.State.request_preempt(self)
        self._wake.set()
        helper = self._helper
        if helper is not None:
            helper.request_preempt()

    def run_helper(self, state: smach.State) -> str:
        """Run another state inside this one (a viewpoint change before a retry); a preempt of
        this state is forwarded to it."""
        if self.preempt_requested():
            return PREEMPTED
        self._helper = state
        try:
            return str(state.execute(smach.UserData()))
        finally:
            self._helper = None

    def execute(self, ud: Any) -> str:
        self._ud = ud
        started = time.monotonic()
        record = ActionRecord(self.skill, self.label)
        self.record = record
        try:
            message = self.skip()
            if message is not None:
                record.outcome, record.reason, record.message, record.skipped = SUCCEEDED, Reason.OK, message, True
                return SUCCEEDED
            budget = max(1, int(resolve(self.attempts)))
            for attempt in range(1, budget + 1):
                if attempt > 1:
                    if not self.should_retry(record):
                        break
                    if self.retry_hook is not None and not self.retry_hook(attempt, record):
                        break
                if self.preempt_requested():
                    self.service_preempt()
                    record.outcome, record.reason, record.message = PREEMPTED, Reason.CANCELLED, "stopped"
                    return PREEMPTED
                record.attempts = attempt
                self._attempt(record)
                record.history.append((record.outcome, record.reason))
                if record.outcome in (SUCCEEDED, PREEMPTED, UNAVAILABLE):
                    break
            if record.outcome == PREEMPTED:
                self.service_preempt()
            elif record.outcome == SUCCEEDED:
                self.on_success(record.result)
            else:
                self.on_failure(record)
            return record.outcome
        finally:
            record.wall_seconds = time.monotonic() - started
            self._ud = None
            if self.on_record is not None:
                self.on_record(record)

    # ------------------------------------------------------------------ one attempt

    def _attempt(self, record: ActionRecord) -> None:
        """Send one goal and wait for its end; fills outcome, reason, message, result."""
        record.result = None
        try:
            goal = self.make_goal()
        except GoalUnavailable as exc:
            record.outcome, record.reason, record.message = ABORTED, exc.reason, exc.message
            return
        limits = self.limits
        client = self.ctx.client(self.skill)
        if not client.server_is_ready() and not self._wait_for_server(client, limits.server_wait):
            if self.preempt_requested():
                record.outcome, record.reason, record.message = PREEMPTED, Reason.CANCELLED, "stopped"
                return
            record.outcome, record.reason = UNAVAILABLE, Reason.INTERNAL
            record.message = f"the {self.skill.replace('_', ' ')} skill is not available"
            return
        self.ctx.emit("goal", self.skill, self.label, {"goal": _fields(goal), "attempt": record.attempts})
        wake = self._wake
        wake.clear()
        wall_deadline = time.monotonic() + limits.wall_timeout
        sim_start = self.ctx.sim_now()
        sim_deadline = sim_start + limits.sim_timeout if sim_start > 0 else None

        goal_future = client.send_goal_async(goal, feedback_callback=self._on_feedback)
        goal_future.add_done_callback(lambda _f: wake.set())
        waited = self._wait(goal_future, wall_deadline, sim_deadline, client)
        if waited != "done":
            # A handle that arrives late is cancelled at once: no orphan goal keeps running.
            goal_future.add_done_callback(_cancel_late_goal)
            self._end_without_result(record, waited)
            return
        handle = goal_future.result()
        if handle is None or not handle.accepted:
            record.outcome, record.reason = REJECTED, Reason.BUSY
            record.message = f"the {self.skill.replace('_', ' ')} skill refused the goal"
            self._emit_result(record)
            return
        result_future = handle.get_result_async()
        wake.clear()
        result_future.add_done_callback(lambda _f: wake.set())
        waited = self._wait(result_future, wall_deadline, sim_deadline, client)
        if waited != "done":
            self._cancel(handle, result_future, wait=waited == "preempt")
            self._end_without_result(record, waited)
            return
        from action_msgs.msg import GoalStatus  # type: ignore[attr-defined]  # ROS: only when a goal ran

        response = result_future.result()
        status = getattr(response, "status", GoalStatus.STATUS_UNKNOWN)
        result = getattr(response, "result", None)
        record.result = result
        record.reason = str(getattr(result, "reason", "") or "")
        record.message = str(getattr(result, "message", "") or "")
        success = bool(getattr(result, "success", status == GoalStatus.STATUS_SUCCEEDED))
        if status == GoalStatus.STATUS_SUCCEEDED and success:
            record.outcome = SUCCEEDED
            record.reason = record.reason or Reason.OK
            rejected = self.check_result(result)
            if rejected is not None:
                record.outcome = ABORTED
                record.reason, record.message = rejected
        elif status == GoalStatus.STATUS_CANCELED:
            record.outcome = CANCELLED
            record.reason = record.reason or Reason.CANCELLED
        else:
            record.outcome = ABORTED
            if not record.reason or record.reason == Reason.OK:
                record.reason = Reason.INTERNAL
        self._emit_result(record)

    def _wait_for_server(self, client: Any, timeout: float) -> bool:
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            if client.server_is_ready():
                return True
            if self.preempt_requested():
                return False
            self._wake.wait(0.02)
        return client.server_is_ready()

    def _wait(self, future: Any, wall_deadline: float, sim_deadline: float | None,
              client: Any) -> str:
        """Wait for a future: "done", "preempt", "timeout" or "gone" (the server vanished)."""
        wake = self._wake
        gone_since: float | None = None
        next_check = time.monotonic() + 0.5
        while not future.done():
            if self.preempt_requested():
                return "preempt"
            now = time.monotonic()
            if now >= wall_deadline:
                return "timeout"
            if sim_deadline is not None and self.ctx.sim_now() >= sim_deadline:
                return "timeout"
            if now >= next_check:
                next_check = now + 0.5
                if client.server_is_ready():
                    gone_since = None
                elif gone_since is None:
                    gone_since = now
                elif now - gone_since > 2.0:
                    return "gone"
            wake.wait(min(0.1, max(0.0, wall_deadline - now)))
            wake.clear()
        return "done"

    def _cancel(self, handle: Any, result_future: Any, wait: bool) -> None:
        try:
            cancel_future = handle.cancel_goal_async()
        except Exception:  # the client or node is shutting down
            return
        if not wait:
            return
        deadline = time.monotonic() + self.limits.cancel_wait
        while time.monotonic() < deadline and not result_future.done():
            self._wake.wait(0.02)
        del cancel_future

    def _end_without_result(self, record: ActionRecord, waited: str) -> None:
        name = self.skill.replace("_", " ")
        if waited == "preempt":
            record.outcome, record.reason, record.message = PREEMPTED, Reason.CANCELLED, "stopped"
        elif waited == "gone":
            record.outcome, record.reason = UNAVAILABLE, Reason.INTERNAL
            record.message = f"the {name} skill stopped answering"
        else:
            record.outcome, record.reason = TIMEOUT, Reason.TIMEOUT
            record.message = f"the {name} skill took too long"
        self._emit_result(record)

    def _emit_result(self, record: ActionRecord) -> None:
        if self.ctx.observers:
            self.ctx.emit("result", self.skill, self.label, {
                "outcome": record.outcome, "reason": record.reason, "message": record.message,
                "attempt": record.attempts,
                "result": _fields(record.result) if record.result is not None else None})

    def _on_feedback(self, feedback_msg: Any) -> None:
        if self.ctx.observers:
            self.ctx.emit("feedback", self.skill, self.label,
                          {"feedback": _fields(getattr(feedback_msg, "feedback", feedback_msg))})


def _cancel_late_goal(future: Any) -> None:
    try:
        handle = future.result()
        if handle is not None and handle.accepted:
            handle.cancel_goal_async()
    except Exception:
        pass


def _fields(msg: Any) -> dict[str, Any]:
    """A ROS message as plain JSON-ready data (nested messages and arrays included)."""
    out: dict[str, Any] = {}
    for name in getattr(msg, "get_fields_and_field_types", dict)():
        out[name] = _plain(getattr(msg, name))
    return out


def _plain(value: Any) -> Any:
    if hasattr(value, "get_fields_and_field_types"):
        return _fields(value)
    if isinstance(value, (list, tuple)) or type(value).__name__ == "array":
        return [_plain(v) for v in value]
    if isinstance(value, (str, int, float, bool)) or value is None:
        return value
    return str(value)
