"""The GPSR session on ROS 2, inside the executor node (``mode:=session``).

`RosSessionRobot` is the session's robot over the leaf states of `states/` (the same action
clients the plans use), run one at a time. `ExecutorCommandRunner` runs each confirmed command
on the node's own `Executor` core — no second node, no round trip through the node's own
action — and shares the node's one-command-at-a-time reservation, so `/gpsr/execute_command`
rejects goals while a spoken command runs and the session waits (bounded) while a goal runs.
`SessionMode` runs the session machine (`gpsr_smach.dialogue.session`) in a thread of the node, with
bounded waits for the skill servers and the first ``/clock``, and stops it on shutdown.

Session events are published as JSON on `SESSION_TOPIC` so tools (the demo, the dialogue
scenario tests) can show and check the dialogue, the plans and the outcomes.
"""

from __future__ import annotations

import json
import logging
import math
import threading
import time
from collections.abc import Callable, Iterator, Sequence
from contextlib import contextmanager
from pathlib import Path
from typing import Any, Protocol

import smach_compat as smach
from gpsr_smach.behaviours import Behaviours
from gpsr_smach.decomposition import Subtask
from gpsr_smach.dialogue.open_challenge import WITH_PERSON_RADIUS, BeliefCheck, Sighting
from gpsr_smach.dialogue.session import (
    CommandInterpreter,
    Heard,
    Session,
    SessionEvent,
    SessionReport,
)
from gpsr_smach.dialogue.session_config import SessionConfig, SessionModeConfig
from gpsr_smach.outcomes import CommandOutcome
from gpsr_smach.plan_context import PlanContext, TaskRun
from gpsr_smach.subtasks import BuildEnv, PlanKey, build, initial_userdata
from interpretation.actions import Role, action_for
from interpretation.interpreter import Interpreter
from interpretation.requests import RequestInterpreter
from interpretation.results import InterpretationResult
from interpretation.tasks import Task
from states.action_state import STEP_KEY, ActionRecord
from states.attempts import with_attempts
from states.attend import AttendState
from states.find_objects import FindObjectsState
from states.find_people import FindPeopleState
from states.listen import ListenState
from states.look import LookState
from states.navigate import NavigateState, NavTarget
from states.outcomes import ActionOutcome
from states.say import SayState
from states.skill_context import SkillContext
from states.wait_for_door import WaitForDoorState
from world_model.reasons import Reason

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


#: Where a person holds what they were given (metres above the floor): the check looks there.
HAND_HEIGHT = 0.9
#: Placements farther than this (metres) from the robot are not looked at from where it stands.
LOOK_RANGE = 3.5
MAX_PLACEMENT_LOOKS = 4


class _LookOnlyFindObjects(FindObjectsState):
    """find_objects for a belief check: the check itself (`open_challenge.conclude_check`)
    turns what was seen into beliefs, so an object in a person's hand is not mistaken for one
    lying in the room."""

    def on_success(self, result: Any) -> None:
        pass

    def on_failure(self, record: ActionRecord) -> None:
        pass


#: The skills the dialogue cannot do without.
SESSION_SKILLS = ("say", "listen", "navigate")


class RosSessionRobot:
    """`SessionRobot` over the skill action servers; `stop` preempts the skill in progress."""

    def __init__(self, ctx: SkillContext, plans: Any = None) -> None:
        self.ctx = ctx
        self.plans = plans  # runs a belief check's small plans on the executor core (`run_plan`)
        self._lock = threading.Lock()
        self._current: Any = None
        self._stopped = False

    def _run(self, state: Any, ud: Any = None) -> str:
        with self._lock:
            if self._stopped:
                return "preempted"
            self._current = state
        if ud is None:
            ud = smach.UserData()
            ud[STEP_KEY] = 0  # no task: the check's own calls
        try:
            return str(state.execute(ud))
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
        state = ListenState(self.ctx, timeout=timeout, expected=tuple(expected), label="SESSION_LISTEN")
        outcome = self._run(state)
        record = state.record
        if outcome != ActionOutcome.SUCCEEDED or not state.heard.strip():
            return Heard("", False, getattr(record, "reason", "") or Reason.NO_SPEECH)
        speaker = str(getattr(record.result, "speaker", "") or "operator")
        return Heard(state.heard, True, Reason.OK, speaker)

    def wait_for_door(self) -> bool:
        return self._run(WaitForDoorState(self.ctx, label="SESSION_WAIT_FOR_DOOR")) == ActionOutcome.SUCCEEDED

    def go_to_waiting_pose(self) -> bool:
        state = NavigateState(self.ctx, NavTarget(place="waiting_pose"), label="SESSION_GO_TO_WAITING_POSE")
        ok = self._run(state) == ActionOutcome.SUCCEEDED
        if ok:
            try:
                self.ctx.world.remember_command_position(self.ctx.belief_time())
            except Exception:  # noqa: BLE001 - the belief is a convenience here
                pass
        return ok

    def look_for(self, check: BeliefCheck) -> list[Sighting] | None:
        """Go and look, through the machinery commands use: the "go and look for the person"
        part is a compiled plan run on the executor core (``find_person_in_room [person,
        room]``: the room, the person search with its viewpoints and attempts); then the
        robot approaches the person found (the compiler's ``go_to_person`` builder), looks at
        their hands and, when the object is not there, at the room's placements. For an
        object believed on a placement: go there (``go_to_location``), align with it and look.
        Returns every detection perception reported (None when the robot could not get there)."""
        if check.person:
            return self._look_for_person(check)
        return self._look_at_place(check)

    def _run_plan(self, check: BeliefCheck, tasks: list[Task]) -> tuple[bool, Any]:
        """Run a small plan on the executor core (or, without one, drive straight to the
        check's place); (whether it succeeded, the compiled plan or None)."""
        run_plan = getattr(self.plans, "run_plan", None)
        if run_plan is None:
            target = NavTarget(place=check.place or check.room or "", pose=check.pose, use_yaw=True,
                               description=check.person or check.place or check.obj)
            return self._run(NavigateState(self.ctx, target, label="CHECK_NAVIGATE")) == ActionOutcome.SUCCEEDED, None
        summary, plan = run_plan(f"check: {check.believed}", tasks)
        return summary.get("outcome") == CommandOutcome.SUCCEEDED, plan

    def _behaviours(self) -> Behaviours:
        return getattr(self.plans, "behaviours", None) or Behaviours()

    def _look_for_person(self, check: BeliefCheck) -> list[Sighting] | None:
        assert check.person is not None
        world, arena = self.ctx.world, self.ctx.world.arena
        person = check.person
        room = check.room if check.room in arena.rooms else ""
        seen: list[Sighting] = []
        if room:
            found, plan = self._run_plan(check, [Task(action_for(Role.FIND_PERSON), (person, room), 1)])
            if self._stopped:
                return seen
            if plan is not None:
                for run in plan.context.runs.values():
                    for record in run.records:
                        if record.skill == "find_people":
                            seen += _sightings(record.result)
                found = bool(plan.userdata[PlanKey.PERSON_FOUND]) and plan.userdata[PlanKey.PERSON] == person
        else:  # nowhere to go: look for the person from here
            people = FindPeopleState(self.ctx, name=person, label="CHECK_FIND_PERSON")
            found = self._run(with_attempts(people, self._behaviours().budget)) == ActionOutcome.SUCCEEDED
            seen += _sightings(people.record.result)
        if not found:
            return seen
        # approach the person (the compiler's builder, as before a handover) and look at their hands
        env = BuildEnv(self.ctx, self._behaviours(), PlanContext([]), TaskRun(Task("verify_holder"), "CHECK"))
        _label, approach = build(env, Subtask("go_to_person", (person,)))
        found_ud = smach.UserData()
        for key, value in {**initial_userdata(), STEP_KEY: 0, PlanKey.PERSON: person,
                           PlanKey.PERSON_FOUND: True}.items():
            found_ud[key] = value
        self._run(approach, found_ud)
        pose = world.pose_of(person)
        if pose is not None:
            self._run(LookState(self.ctx, target=(pose.x, pose.y, HAND_HEIGHT), label="CHECK_LOOK_AT_HANDS"))
        hands = _LookOnlyFindObjects(self.ctx, names=[], location="", label="CHECK_FIND_OBJECTS")
        self._run(hands)
        seen += _sightings(hands.record.result)
        who = next((s for s in seen if s.kind == "person" and s.name == person), None)
        if who is not None and any(s.kind == "object" and s.name == check.obj
                                   and math.hypot(s.x - who.x, s.y - who.y) <= WITH_PERSON_RADIUS for s in seen):
            return seen
        # not with them: look at the placements around, where it was taken from first
        for place in self._placements_to_look_at(check.obj, room or str(world.robot.room or "")):
            if self._stopped:
                break
            look = _LookOnlyFindObjects(self.ctx, names=[check.obj], location=place, label="CHECK_FIND_OBJECTS")
            outcome = self._run(look)
            seen += _sightings(look.record.result)
            if outcome == ActionOutcome.SUCCEEDED:
                break
        return seen

    def _placements_to_look_at(self, obj: str, room: str) -> list[str]:
        """The placements of ``room`` within sight (nearest first), the object's last known one first."""
        world, arena = self.ctx.world, self.ctx.world.arena
        robot = world.robot.pose
        item = world.item(obj)
        last = item.last_known.zone if item is not None and item.last_known is not None else None
        near = [loc for loc in arena.locations.values() if loc.is_placement and loc.room == room and
                (robot is None or math.hypot(loc.center[0] - robot.x, loc.center[1] - robot.y) <= LOOK_RANGE)]
        if robot is not None:
            near.sort(key=lambda loc: math.hypot(loc.center[0] - robot.x, loc.center[1] - robot.y))
        names = [loc.name for loc in near]
        if last in names:
            names.remove(last)
            names.insert(0, last)
        return names[:MAX_PLACEMENT_LOOKS]

    def _look_at_place(self, check: BeliefCheck) -> list[Sighting] | None:
        place = check.place or ""
        arena = self.ctx.world.arena
        ok, _plan = self._run_plan(check, [Task(action_for(Role.GO_TO_PLACE), (place,), 1)])
        if not ok or self._stopped:
            return None
        seen: list[Sighting] = []
        if place in arena.locations:
            self._run(with_attempts(AttendState(self.ctx, place, label="CHECK_ATTEND"), self._behaviours().budget))
        look = _LookOnlyFindObjects(self.ctx, names=[], location=place if place in arena.locations else "",
                                    label="CHECK_FIND_OBJECTS")
        self._run(with_attempts(look, 2))
        seen += _sightings(look.record.result)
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

    @property
    def behaviours(self) -> Behaviours | None:
        return getattr(self.core, "behaviours", None)

    @contextmanager
    def _reserved(self, text: str) -> Iterator[bool]:
        deadline = time.monotonic() + self.busy_wait
        while not self.slot.try_reserve(text):
            if self.stopped.is_set() or time.monotonic() >= deadline:
                yield False
                return
            time.sleep(0.1)
        try:
            if self.on_state is not None:
                self.on_state("executing")
            yield True
        finally:
            self.slot.unreserve()
            if self.on_state is not None:
                self.on_state("session")

    def run(self, text: str, result: InterpretationResult) -> dict[str, Any]:
        tasks = result.tasks.to_list()
        with self._reserved(text) as reserved:
            if not reserved:
                return self._busy(text, tasks)
            summary = self.core.execute_tasks(list(result.tasks), text, on_feedback=self.on_feedback)
            out: dict[str, Any] = summary.to_dict()
            return out

    def run_plan(self, text: str, tasks: Sequence[Task]) -> tuple[dict[str, Any], Any]:
        """Compile and run a small plan of the robot's own (a belief check's "go and look") on
        the core, like a command; (its command summary, the compiled plan with its records)."""
        plans: list[Any] = []

        def keep(plan: Any) -> None:
            plans.append(plan)

        with self._reserved(text) as reserved:
            if not reserved:
                return self._busy(text, [t.to_dict() for t in tasks]), None
            self.core.plan_hooks.append(keep)
            try:
                summary = self.core.execute_tasks(list(tasks), text, on_feedback=self.on_feedback)
            finally:
                self.core.plan_hooks.remove(keep)
            return summary.to_dict(), (plans[0] if plans else None)

    def _busy(self, text: str, tasks: list[dict[str, Any]]) -> dict[str, Any]:
        busy = getattr(self.core, "text", "") or "another command"
        return {"text": text, "tasks": tasks, "outcomes": [], "outcome": CommandOutcome.FAILED,
                "message": f"I was busy with '{busy}'"}


def run_session(ctx: SkillContext, runner: Any, arena: Any, config: SessionConfig,
                publish: Callable[[str], None] | None = None,
                interpreter: CommandInterpreter | None = None) -> SessionReport:
    """Run one dialogue session on the robot's skills until the operator is done."""
    return make_session(ctx, runner, arena, config, publish, interpreter).run()


def make_session(ctx: SkillContext, runner: Any, arena: Any, config: SessionConfig,
                 publish: Callable[[str], None] | None = None,
                 interpreter: CommandInterpreter | None = None) -> Session:
    observers = []
    if publish is not None:
        def observe(event: SessionEvent) -> None:
            publish(event_json(event))
        observers.append(observe)
    return Session(RosSessionRobot(ctx, runner), runner, interpreter or Interpreter(arena),
                   RequestInterpreter(arena), ctx.world, config, observers=observers)


class SessionMode:
    """The session main loop in a thread of the executor node."""

    def __init__(self, ctx: SkillContext, runner: ExecutorCommandRunner, arena: Any, config: SessionModeConfig,
                 publish: Callable[[str], None], interpreter: CommandInterpreter | None = None,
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
