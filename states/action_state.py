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
- runs ONE attempt per ``execute``: the budget of attempts, and what the robot does
  between them (another viewpoint, asking again), are states of an `AttemptBudget`
  container (`states.attempts`), so every attempt is a transition the machine shows. Inside
  one, the state reads the attempt number from the userdata key ``attempt`` and keeps
  one `ActionRecord` over all attempts of the call;
- keeps the outcome of its call as an `ActionRecord` (reason code, message, result),
  handed to an optional callback so a task can announce why it failed;
- reads goal fields from userdata when they are `FromUserdata` (declared as its input
  keys), and tags its events with the task's step (userdata key ``step``) when it runs in a plan.

Subclasses (one per skill) build the goal in `make_goal` and write what they learnt into
the world model in `on_success` / `on_failure`.
"""

from __future__ import annotations

import threading
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any, Generic, TypeAlias, TypeVar, Union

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

#: The userdata key of the attempt number, set by the `AttemptBudget` around a state.
ATTEMPT_KEY = "attempt"
#: The userdata key of the task's step, set by the compiler on each task container.
STEP_KEY = "step"

# The waits below are woken early by the futures' done callbacks; the periods only bound how
# late the state notices what no callback reports.
#: Wall seconds between checks that the action server is still there while a goal runs: asking
#: the graph is not free, and a dead server only has to be noticed within a few seconds.
SERVER_CHECK_PERIOD_S = 0.5
#: Wall seconds a server may be missing before it counts as gone: discovery drops a live
#: server for a moment under load, which must not end the goal.
SERVER_GONE_GRACE_S = 2.0
#: The longest nap of a goal wait (wall s): how late it sees a preempt or the sim-time bound,
#: which no callback announces.
WAIT_NAP_S = 0.1
#: The nap while waiting for a server to appear or a cancelled goal to end (wall s): a server
#: appearing calls nothing back, and both waits are short, so they poll finely.
POLL_S = 0.02

T = TypeVar("T")


@dataclass(frozen=True)
class FromUserdata(Generic[T]):
    """A goal field read from the plan's userdata when the state runs: ``read(ud)`` over
    ``keys``, which the state declares as its input keys (so introspection and remapping
    see what it needs)."""

    keys: tuple[str, ...]
    read: Callable[[Any], T]


def from_key(key: str, default: Any = "") -> FromUserdata[Any]:
    """The value of one userdata key (``default`` when it holds None)."""
    def read(ud: Any) -> Any:
        value = ud[key]
        return default if value is None else value
    return FromUserdata((key,), read)


Lazy: TypeAlias = Union[T, Callable[[], T], FromUserdata[T]]  # noqa: UP007 - a generic alias
"""A goal field given now, computed from the beliefs when the state runs, or read from userdata."""


def resolve(value: Any, ud: Any = None) -> Any:
    """The value of a `Lazy` field: read it from ``ud``, call it, or take it as it is."""
    if isinstance(value, FromUserdata):
        if ud is None:
            raise GoalUnavailable(Reason.INTERNAL, f"no userdata to read {', '.join(value.keys)} from")
        return value.read(ud)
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
    resends: int = 0  # goals sent again, results asked for again, after a lost answer

    @property
    def succeeded(self) -> bool:
        return self.outcome == SUCCEEDED


RecordCallback = Callable[[ActionRecord], None]


class ActionState(smach.State):
    """One skill call as a SMACH leaf: see the module docstring.

    ``goal`` is a goal message, a callable returning one, or None to use `make_goal`.
    ``limits`` overrides the context's bounds; ``on_record`` gets the record when the call
    ends (its last attempt).
    """

    def __init__(self, ctx: SkillContextProtocol, skill: str, goal: Any = None, *, label: str = "",
                 limits: SkillLimits | None = None, on_record: RecordCallback | None = None,
                 input_keys: tuple[str, ...] = (), output_keys: tuple[str, ...] = ()) -> None:
        smach.State.__init__(self, outcomes=list(OUTCOMES), input_keys=[STEP_KEY, *input_keys],
                             output_keys=list(output_keys))
        self.ctx = ctx
        self.skill = skill
        self.action = ctx.action_type(skill)
        self.label = label or skill.upper()
        self.limits = limits or ctx.config.limits_for(skill)
        self.on_record = on_record
        self._goal = self.reads(goal)
        self._wake = threading.Event()
        self._ud: Any = None
        self._step = 0
        self._started = 0.0
        self.finished = True  # the last call ended and its record was handed on
        self.record = ActionRecord(skill, self.label)

    def reads(self, value: T) -> T:
        """Declare the userdata keys a `FromUserdata` field reads; returns the field."""
        if isinstance(value, FromUserdata):
            self.register_input_keys(value.keys)
        return value

    def resolve(self, value: Any) -> Any:
        """The value of a `Lazy` field now, read from this state's userdata when it is one."""
        return resolve(value, self._ud)

    def write(self, key: str, value: Any) -> None:
        """Set an output key of the running state (only one it declares; else nothing)."""
        if self._ud is not None and key in self.get_registered_output_keys():
            self._ud[key] = value

    # ------------------------------------------------------------------ for subclasses

    def make_goal(self) -> Any:
        """The goal message of this call; raise `GoalUnavailable` when it cannot be built."""
        if self._goal is None:
            return self.action.Goal()
        return self.resolve(self._goal)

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

    def execute(self, ud: Any) -> str:
        attempt = _read(ud, ATTEMPT_KEY) if ATTEMPT_KEY in self.get_registered_input_keys() else None
        self._ud = ud
        step = _read(ud, STEP_KEY)
        self._step = int(step) if isinstance(step, int) else 0
        record = self.record
        try:
            if not isinstance(attempt, int) or attempt <= 1:  # a new call
                self._started = time.monotonic()
                self.finished = False
                record = ActionRecord(self.skill, self.label)
                self.record = record
                message = self.skip()
                if message is not None:
                    record.outcome, record.reason, record.message, record.skipped = SUCCEEDED, Reason.OK, message, True
                    self.finish()
                    return SUCCEEDED
            if self.preempt_requested():
                return self.stop()
            record.attempts = attempt if isinstance(attempt, int) else 1
            self._attempt(record)
            record.history.append((record.outcome, record.reason))
            if record.outcome == PREEMPTED:
                self.service_preempt()
            # alone (no budget around it) every call is the last; in a budget the call ends
            # here when a retry cannot follow, else the budget's RETRY state ends it
            if attempt is None or record.outcome in (SUCCEEDED, PREEMPTED, UNAVAILABLE):
                self.finish()
            return record.outcome
        finally:
            self._ud = None

    def stop(self) -> str:
        """End the call as preempted (between attempts, or before the first)."""
        self.service_preempt()
        record = self.record
        record.outcome, record.reason, record.message = PREEMPTED, Reason.CANCELLED, "stopped"
        self.finish()
        return PREEMPTED

    def finish(self) -> None:
        """The call is over: write what it learnt into the beliefs and hand on its record."""
        self.finished = True
        record = self.record
        record.wall_seconds = time.monotonic() - self._started
        if record.outcome == SUCCEEDED and not record.skipped:
            self.on_success(record.result)
        elif record.outcome not in (SUCCEEDED, PREEMPTED):
            self.on_failure(record)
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
        self.ctx.emit("goal", self.skill, self.label, {"goal": _fields(goal), "attempt": record.attempts,
                                                       "step": self._step})
        wake = self._wake
        wake.clear()
        wall_deadline = time.monotonic() + limits.wall_timeout
        sim_start = self.ctx.sim_now()
        sim_deadline = sim_start + limits.sim_timeout if sim_start > 0 else None

        from action_msgs.msg import GoalStatus  # type: ignore[attr-defined]  # ROS: only when a goal ran

        while True:
            handle, waited = self._send_goal(client, goal, record, wall_deadline, sim_deadline)
            if waited != "done":
                self._end_without_result(record, waited)
                return
            if handle is None or not handle.accepted:
                record.outcome, record.reason = REJECTED, Reason.BUSY
                record.message = f"the {self.skill.replace('_', ' ')} skill refused the goal"
                self._emit_result(record)
                return
            result_future, waited = self._get_result(handle, client, record, wall_deadline, sim_deadline)
            if waited != "done":
                self._cancel(handle, result_future, wait=waited == "preempt")
                self._end_without_result(record, waited)
                return
            response = result_future.result()
            status = getattr(response, "status", GoalStatus.STATUS_UNKNOWN)
            # a goal followed by its id that the server turns out not to know (its probe's
            # "unknown" came too late) never arrived: it is sent again, within the resends
            if not (isinstance(handle, _AdoptedGoal) and status == GoalStatus.STATUS_UNKNOWN
                    and record.resends < max(0, limits.resends) and time.monotonic() < wall_deadline):
                break
            record.resends += 1
            self.ctx.emit("goal_resent", self.skill, self.label, {
                "attempt": record.attempts, "step": self._step, "resend": record.resends,
                "message": "the goal followed by its id is unknown to the server: sent again"})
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

    def _send_goal(self, client: Any, goal: Any, record: ActionRecord, wall_deadline: float,
                   sim_deadline: float | None) -> tuple[Any, str]:
        """Send the goal and wait for its answer: (the goal handle or None, how the wait ended).

        An answer that does not come within ``accept_wait`` may be lost (see `SkillLimits`)
        while the goal runs: the server is asked for that goal's result by its id. A goal the
        server does not know (its result says STATUS_UNKNOWN) never arrived and is sent again,
        up to ``resends`` times; a goal it knows is followed as if accepted, so nothing runs
        twice. A handle that arrives after its wait is cancelled at once (no orphan goal)."""
        limits = self.limits
        for resend in range(max(0, limits.resends) + 1):
            goal_id = _new_goal_id()
            self._wake.clear()
            future = client.send_goal_async(goal, feedback_callback=self._on_feedback, goal_uuid=goal_id)
            future.add_done_callback(lambda _f: self._wake.set())
            last = resend >= max(0, limits.resends)
            accept_deadline = wall_deadline if last else min(wall_deadline, time.monotonic() + limits.accept_wait)
            waited = self._wait(future, accept_deadline, sim_deadline, client)
            if waited == "done":
                return future.result(), waited
            if waited != "timeout" or time.monotonic() >= wall_deadline or last:
                future.add_done_callback(_cancel_late_goal)
                return None, waited
            known = self._goal_known(client, goal_id, wall_deadline, sim_deadline)
            record.resends += 1
            self.ctx.emit("goal_resent", self.skill, self.label, {
                "attempt": record.attempts, "step": self._step, "resend": resend + 1,
                "message": f"no answer to the goal within {limits.accept_wait:.0f} s: "
                           + ("it runs, followed by its id" if known else "sent again")})
            if known:
                return _AdoptedGoal(client, goal_id), "done"
            future.add_done_callback(_cancel_late_goal)  # should it still arrive
        raise AssertionError("unreachable: the last send returns")

    def _goal_known(self, client: Any, goal_id: Any, wall_deadline: float, sim_deadline: float | None) -> bool:
        """Whether the server has the goal ``goal_id`` (it answers a result request for it
        with a status other than STATUS_UNKNOWN, at once when it does not know it). Asked
        within ``accept_wait``; no answer counts as not known."""
        probe = _AdoptedGoal(client, goal_id)
        try:
            future = probe.get_result_async()
        except Exception:  # the client or node is shutting down
            return False
        self._wake.clear()
        future.add_done_callback(lambda _f: self._wake.set())
        deadline = min(wall_deadline, time.monotonic() + self.limits.accept_wait)
        # a known goal that is still running answers only when it ends: "timeout" then means
        # the server kept the request, i.e. it has the goal
        waited = self._wait(future, deadline, sim_deadline, client)
        if waited != "done":
            return waited == "timeout"
        return getattr(future.result(), "status", 0) != 0  # 0: STATUS_UNKNOWN

    def _get_result(self, handle: Any, client: Any, record: ActionRecord, wall_deadline: float,
                    sim_deadline: float | None) -> tuple[Any, str]:
        """Ask for the result and wait for it: (the result future, how the wait ended).

        When the goal's status says it ended but no result came within ``accept_wait`` (the
        result's answer lost, as a goal's can be), the result is asked for again, up to
        ``resends`` times."""
        limits = self.limits
        future = None
        for asked in range(max(0, limits.resends) + 1):
            self._wake.clear()
            future = handle.get_result_async()
            future.add_done_callback(lambda _f: self._wake.set())
            if asked >= max(0, limits.resends):
                break
            waited = self._wait(future, wall_deadline, sim_deadline, client,
                                give_up=_ended_without_result(handle, limits.accept_wait))
            if waited != "ended":
                return future, waited
            record.resends += 1
            self.ctx.emit("result_asked_again", self.skill, self.label, {
                "attempt": record.attempts, "step": self._step, "resend": asked + 1,
                "message": f"the goal ended but no result came within {limits.accept_wait:.0f} s: asked again"})
        return future, self._wait(future, wall_deadline, sim_deadline, client)

    def _wait_for_server(self, client: Any, timeout: float) -> bool:
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            if client.server_is_ready():
                return True
            if self.preempt_requested():
                return False
            self._wake.wait(POLL_S)
        return client.server_is_ready()

    def _wait(self, future: Any, wall_deadline: float, sim_deadline: float | None,
              client: Any, give_up: Callable[[], bool] | None = None) -> str:
        """Wait for a future: "done", "preempt", "timeout", "gone" (the server vanished) or
        "ended" (``give_up`` said so; it is asked every few checks)."""
        wake = self._wake
        gone_since: float | None = None
        next_check = time.monotonic() + SERVER_CHECK_PERIOD_S
        while not future.done():
            if self.preempt_requested():
                return "preempt"
            now = time.monotonic()
            if now >= wall_deadline:
                return "timeout"
            if sim_deadline is not None and self.ctx.sim_now() >= sim_deadline:
                return "timeout"
            if now >= next_check:
                if give_up is not None and give_up():
                    return "ended"
                next_check = now + SERVER_CHECK_PERIOD_S
                if client.server_is_ready():
                    gone_since = None
                elif gone_since is None:
                    gone_since = now
                elif now - gone_since > SERVER_GONE_GRACE_S:
                    return "gone"
            wake.wait(min(WAIT_NAP_S, max(0.0, wall_deadline - now)))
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
            self._wake.wait(POLL_S)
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
                "attempt": record.attempts, "step": self._step,
                "result": _fields(record.result) if record.result is not None else None})

    def _on_feedback(self, feedback_msg: Any) -> None:
        if self.ctx.observers:
            self.ctx.emit("feedback", self.skill, self.label,
                          {"feedback": _fields(getattr(feedback_msg, "feedback", feedback_msg)), "step": self._step})


def _read(ud: Any, key: str) -> Any:
    """``ud[key]``, or None when the userdata lacks it (a state run alone, outside a plan)."""
    if ud is None:
        return None
    try:
        return ud[key]
    except (KeyError, AttributeError, smach.InvalidUserCodeError):
        return None


#: Goal statuses (action_msgs/GoalStatus) after which a goal has a result to give.
_TERMINAL_STATUSES = (4, 5, 6)  # SUCCEEDED, CANCELED, ABORTED


def _new_goal_id() -> Any:
    """A fresh goal id (unique_identifier_msgs/UUID), chosen here so a lost goal can be cancelled."""
    import uuid

    from unique_identifier_msgs.msg import UUID  # ROS: only when a goal is sent

    return UUID(uuid=list(uuid.uuid4().bytes))


def _ended_without_result(handle: Any, grace: float) -> Callable[[], bool]:
    """True once the goal's status has said, for `grace` wall seconds, that it ended."""
    since: list[float] = []

    def check() -> bool:
        if getattr(handle, "status", None) not in _TERMINAL_STATUSES:
            since.clear()
            return False
        if not since:
            since.append(time.monotonic())
        return time.monotonic() - since[0] >= grace
    return check


class _AdoptedGoal:
    """A goal handle made from a goal id alone, for a goal whose acceptance was not heard."""

    accepted = True

    def __init__(self, client: Any, goal_id: Any) -> None:
        from rclpy.action.client import ClientGoalHandle

        self._handle = ClientGoalHandle(client, goal_id, None)
        self.goal_id = goal_id

    @property
    def status(self) -> int:
        return int(self._handle.status)

    def get_result_async(self) -> Any:
        return self._handle.get_result_async()

    def cancel_goal_async(self) -> Any:
        return self._handle.cancel_goal_async()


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
