"""The GPSR session on ROS 2, inside the executor node (``mode:=session``).

`RosSessionRobot` is the session's robot over the leaf states of `states/` (the same action
clients the plans use), run one at a time. `ExecutorCommandRunner` runs each confirmed command
on the node's own `Executor` core — no second node, no round trip through the node's own
action — and shares the node's one-command-at-a-time reservation, so `/gpsr/execute_command`
rejects goals while a spoken command runs and the session waits (bounded) while a goal runs.
`SessionMode` runs the session machine (`gpsr_smach.session`) in a thread of the node, with
bounded waits for the skill servers and the first ``/clock``, and stops it on shutdown.

Session events are published as JSON on `SESSION_TOPIC` so tools (the demo, the dialogue
scenario tests) can show and check the dialogue, the plans and the outcomes.
"""

from __future__ import annotations

import json
import logging
import threading
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Protocol

from gpsr_smach.open_challenge import BeliefCheck, Sighting
from gpsr_smach.session import Heard, Session, SessionConfig, SessionEvent, SessionReport
from interpretation.interpreter import Interpreter
from interpretation.requests import RequestInterpreter
from interpretation.results import InterpretationResult
from states.find_objects import FindObjectsState
from states.find_people import FindPeopleState
from states.listen import ListenState
from states.navigate import NavigateState, NavTarget
from states.say import SayState
from states.skill_context import SkillContext
from states.wait_for_door import WaitForDoorState

log = logging.getLogger(__name__)

#: Where the executor publishes session events (std_msgs/String, one JSON object each).
SESSION_TOPIC = "/gpsr/executor/session"
#: Session events kept for late subscribers (the topic is latched: transient local, reliable).
SESSION_HISTORY = 500


def session_qos() -> Any:
    """The QoS of `SESSION_TOPIC`, for publisher and subscribers: a subscriber that joins late
    (the demo, a test) still gets the session's first events."""
    from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy

    return QoSProfile(depth=SESSION_HISTORY, durability=DurabilityPolicy.TRANSIENT_LOCAL,
                      reliability=ReliabilityPolicy.RELIABLE)


#: The skills the dialogue cannot do without.
SESSION_SKILLS = ("say", "listen", "navigate")


class RosSessionRobot:
    """`SessionRobot` over the skill action servers; `stop` preempts the skill in progress."""

    def __init__(self, ctx: SkillContext) -> None:
        self.ctx = ctx
        self._lock = threading.Lock()
        self._current: Any = None
        self._stopped = False

    def _run(self, state: Any) -> str:
        with self._lock:
            if self._stopped:
                return "preempted"
            self._current = state
        try:
            return str(state.execute(None))
        finally:
            with self._lock:
                self._current = None

    def stop(self) -> None:
        with self._lock:
            self._stopped = True
            if self._current is not None:
                self._current.request_preempt()

    def say(self, text: str) -> None:
        self._run(SayState(ctx=self.ctx, text=text, label="SESSION_SAY"))

    def listen(self, timeout: float, expected: Sequence[str]) -> Heard:
        state = ListenState(self.ctx, timeout=timeout, expected=tuple(expected), attempts=1,
                            label="SESSION_LISTEN")
        outcome = self._run(state)
        record = state.record
        if outcome != "succeeded" or not state.heard.strip():
            return Heard("", False, getattr(record, "reason", "") or "NO_SPEECH")
        speaker = str(getattr(record.result, "speaker", "") or "operator")
        return Heard(state.heard, True, "OK", speaker)

    def wait_for_door(self) -> bool:
        return self._run(WaitForDoorState(self.ctx, label="SESSION_WAIT_FOR_DOOR")) == "succeeded"

    def go_to_waiting_pose(self) -> bool:
        state = NavigateState(self.ctx, NavTarget(place="waiting_pose"), label="SESSION_GO_TO_WAITING_POSE")
        ok = self._run(state) == "succeeded"
        if ok:
            try:
                self.ctx.world.remember_command_position(self.ctx.belief_time())
            except Exception:  # noqa: BLE001 - the belief is a convenience here
                pass
        return ok

    def look_for(self, check: BeliefCheck) -> list[Sighting] | None:
        target = NavTarget(place=check.place or "", pose=check.pose,
                           description=check.person or check.place or check.obj)
        if self._run(NavigateState(self.ctx, target, label="CHECK_NAVIGATE")) != "succeeded":
            return None
        seen: list[Sighting] = []
        if check.person:
            people = FindPeopleState(self.ctx, name=check.person, room=check.room or "", attempts=4,
                                     label="CHECK_FIND_PEOPLE")
            self._run(people)
            seen += _sightings(people.record.result)
        objects = FindObjectsState(self.ctx, names=[], location=check.place or "", attempts=1,
                                   label="CHECK_FIND_OBJECTS")
        self._run(objects)
        seen += _sightings(objects.record.result)
        return seen

    def sim_time(self) -> float:
        return self.ctx.sim_now()


def _sightings(result: Any) -> list[Sighting]:
    out = []
    for d in getattr(result, "detections", None) or []:
        out.append(Sighting(str(d.name), str(d.kind), float(d.x), float(d.y), str(d.location), str(d.room)))
    return out


def event_json(event: SessionEvent) -> str:
    """A session event as one JSON object (for `SESSION_TOPIC`)."""
    return json.dumps({"kind": event.kind, "sim_time": event.sim_time, "text": event.text,
                       "data": event.data}, default=str)


class CommandSlot(Protocol):
    """The node's one-command-at-a-time reservation (shared with `/gpsr/execute_command`)."""

    def try_reserve(self, owner: str) -> bool: ...

    def unreserve(self) -> None: ...


class ExecutorCommandRunner:
    """`CommandRunner` on the node's own `Executor`: waits (bounded, wall seconds) while a goal
    of `/gpsr/execute_command` runs, then holds the node's reservation for the command."""

    def __init__(self, core: Any, slot: CommandSlot, busy_wait: float = 120.0,
                 on_feedback: Callable[[str, int, str], None] | None = None,
                 on_state: Callable[[str], None] | None = None) -> None:
        self.core, self.slot, self.busy_wait = core, slot, busy_wait
        self.on_feedback, self.on_state = on_feedback, on_state
        self.stopped = threading.Event()

    def run(self, text: str, result: InterpretationResult) -> dict[str, Any]:
        tasks = result.tasks.to_list()
        deadline = time.monotonic() + self.busy_wait
        while not self.slot.try_reserve(text):
            if self.stopped.is_set() or time.monotonic() >= deadline:
                busy = getattr(self.core, "text", "") or "another command"
                return {"text": text, "tasks": tasks, "outcomes": [], "outcome": "failed",
                        "message": f"I was busy with '{busy}'"}
            time.sleep(0.1)
        try:
            if self.on_state is not None:
                self.on_state("executing")
            summary = self.core.execute_tasks(list(result.tasks), text, on_feedback=self.on_feedback)
            out: dict[str, Any] = summary.to_dict()
            return out
        finally:
            self.slot.unreserve()
            if self.on_state is not None:
                self.on_state("session")


def run_session(ctx: SkillContext, runner: Any, arena: Any, config: SessionConfig,
                publish: Callable[[str], None] | None = None,
                interpreter: Interpreter | None = None) -> SessionReport:
    """Run one dialogue session on the robot's skills until the operator is done."""
    return make_session(ctx, runner, arena, config, publish, interpreter).run()


def make_session(ctx: SkillContext, runner: Any, arena: Any, config: SessionConfig,
                 publish: Callable[[str], None] | None = None,
                 interpreter: Interpreter | None = None) -> Session:
    observers = []
    if publish is not None:
        def observe(event: SessionEvent) -> None:
            publish(event_json(event))
        observers.append(observe)
    return Session(RosSessionRobot(ctx), runner, interpreter or Interpreter(arena),
                   RequestInterpreter(arena), ctx.world, config, observers=observers)


@dataclass
class SessionModeConfig:
    """The executor node's session-mode parameters."""

    session: SessionConfig
    start_wait: float = 60.0      # wall seconds for the skill servers and the first /clock
    busy_wait: float = 120.0      # wall seconds a spoken command waits for a running goal
    summary_path: str = ""        # write the demo summary here when the session ends
    stop_wait: float = 8.0        # wall seconds the session gets to stop on shutdown


class SessionMode:
    """The session main loop in a thread of the executor node."""

    def __init__(self, ctx: SkillContext, runner: ExecutorCommandRunner, arena: Any, config: SessionModeConfig,
                 publish: Callable[[str], None], interpreter: Interpreter | None = None,
                 on_end: Callable[[SessionReport | None], None] | None = None) -> None:
        self.ctx, self.runner, self.arena, self.config = ctx, runner, arena, config
        self.publish, self.on_end = publish, on_end
        self.session = make_session(ctx, runner, arena, config.session, publish, interpreter)
        self.report: SessionReport | None = None
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._main, name="gpsr_session", daemon=True)

    @property
    def running(self) -> bool:
        return self._thread.is_alive()

    def start(self) -> None:
        self._thread.start()

    def stop(self) -> bool:
        """Stop the session (bounded); True when its thread ended in time."""
        self._stop.set()
        self.runner.stopped.set()
        self.session.stop()
        if self._thread.is_alive():
            self._thread.join(self.config.stop_wait)
        return not self._thread.is_alive()

    def _main(self) -> None:
        try:
            if not self._wait_ready():
                return
            self.report = self.session.run()
            log.info("session ended (%s) after %d command(s)", self.report.ended_by, len(self.report.commands))
            if self.config.summary_path:
                Path(self.config.summary_path).write_text(json.dumps(self.report.summary(), indent=2))
        except Exception:  # noqa: BLE001 - the node goes on serving commands
            log.exception("the session failed")
        finally:
            if self.on_end is not None:
                try:
                    self.on_end(self.report)
                except Exception:  # noqa: BLE001
                    log.exception("session end callback failed")

    def _wait_ready(self) -> bool:
        deadline = time.monotonic() + self.config.start_wait
        missing = list(SESSION_SKILLS)
        while missing and not self._stop.is_set() and time.monotonic() < deadline:
            missing = self.ctx.wait_for_servers(0.5, SESSION_SKILLS)
        if missing:
            if not self._stop.is_set():
                log.error("session: no skill server for %s within %.0f s", ", ".join(missing),
                          self.config.start_wait)
                self.publish(json.dumps({"kind": "finished", "sim_time": 0.0, "text": "no_skills",
                                         "data": {"missing": missing}}))
            return False
        while self.ctx.sim_now() <= 0.0 and not self._stop.is_set() and time.monotonic() < deadline:
            time.sleep(0.05)  # the first /clock
        return not self._stop.is_set()
