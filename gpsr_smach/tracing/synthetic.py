"""A synthetic command run: the event mix of a real GPSR command, without ROS or a simulator.

"Get the coke from the kitchen table and deliver it to anna in the kitchen",
as the executor would run it: interpretation and confirmation, a compiled
two-task SMACH machine (`smach_compat`) instrumented with
`gpsr_smach.introspection.instrument`, every leaf a skill with goal, feedback
once a sim second and result, the robot's pose at 10 Hz, three small camera
frames while perceiving, speech and world-model changes. A fixed amount of
CPU work per sim tick stands in for the executor and the simulator, so that
tracing overhead is measured against something.

Used by the tracing tests (the run keeps its own record of what it did, to
compare with the file) and by `scripts/bench_traces.py` until a real scenario
can be run.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np

import smach_compat as smach
from gpsr_smach.introspection import EventBus, EventRecorder, instrument
from gpsr_smach.tracing.protocol import Recorder
from interpretation.actions import Role, action_for
from world_model.reasons import Reason

TICK = 0.1  # sim seconds between robot poses (10 Hz)
ROOT = "SM_ROOT"
COMMAND = "get the coke from the kitchen table and deliver it to anna in the kitchen"
TASKS = [
    {"plan": "user_speech", "action_type": action_for(Role.TAKE_OBJECT), "params": ["coke", "kitchen_table"],
     "step": 1},
    {"plan": "user_speech", "action_type": "deliver_object", "params": ["anna", "kitchen"],
     "step": 2},
]


@dataclass(frozen=True)
class SkillCall:
    """One leaf state's skill: its goal, how long it takes (sim s), how it ends, what it changes."""

    label: str
    skill: str
    goal: dict[str, Any]
    duration: float
    reason: str = Reason.OK
    target: tuple[float, float] | None = None  # navigate: where the robot drives to
    frames: int = 0
    said: str | None = None
    world: tuple[tuple[str, str, str, str | None], ...] = ()  # (item, change, status, zone)


PLAN: dict[str, list[SkillCall]] = {
    "TASK_1_get_object": [
        SkillCall("NAVIGATE", "navigate", {"place": "kitchen_table"}, 24.0, target=(6.0, 3.0)),
        SkillCall("ATTEND", "attend", {"location": "kitchen_table"}, 2.0),
        SkillCall("FIND_OBJECTS", "find_objects", {"objects": ["coke"], "place": "kitchen_table"},
                  3.0, frames=2, world=(("coke", "seen", "seen", "kitchen_table"),)),
        SkillCall("GRASP", "grasp", {"object": "coke"}, 8.0,
                  world=(("coke", "grasped", "held", "robot"),)),
    ],
    "TASK_2_deliver_object": [
        SkillCall("NAVIGATE", "navigate", {"place": "kitchen"}, 12.0, target=(4.0, 6.0)),
        SkillCall("FIND_PEOPLE", "find_people", {"person": "anna"}, 3.0, frames=1,
                  world=(("anna", "seen", "seen", "kitchen"),)),
        SkillCall("NAVIGATE_TO_PERSON", "navigate", {"pose": [4.5, 6.5, 0.0]}, 4.0,
                  target=(4.5, 6.5)),
        SkillCall("RELEASE", "release", {"object": "coke", "to": "anna"}, 5.0,
                  world=(("coke", "handed_over", "given", "anna"),)),
        SkillCall("SAY", "say", {"text": "here is the coke"}, 2.0, said="here is the coke"),
    ],
}


def calibrate_work(seconds: float = 0.2) -> float:
    """How many work units (`do_work`) this machine does per wall second."""
    units, start = 0, time.perf_counter()
    while time.perf_counter() - start < seconds:
        do_work(50)
        units += 50
    return units / (time.perf_counter() - start)


_WORK = np.random.default_rng(0).random((24, 24))


def do_work(units: int) -> None:
    """A fixed amount of CPU work (small matrix products), standing in for the robot's own."""
    m = _WORK
    for _ in range(units):
        m = (m @ _WORK) * 0.01


@dataclass
class SyntheticRun:
    """Plays the command through a recorder; `record` is its own account of what happened."""

    recorder: Recorder
    work_units_per_tick: int = 0
    sim_time: float = 0.0
    pose: tuple[float, float, float] = (0.5, 0.5, 0.0)
    actions: list[tuple[str, str, bool, str]] = field(default_factory=list)
    transitions: EventRecorder = field(default_factory=EventRecorder)
    camera_shape: tuple[int, int, int] = (240, 320, 3)
    outcome: str | None = None

    # ---------------------------------------------------------------- sim time

    def _tick(self) -> None:
        self.sim_time = round(self.sim_time + TICK, 6)
        if self.work_units_per_tick:
            do_work(self.work_units_per_tick)
        self.recorder.record_pose(*self.pose, sim_time=self.sim_time)

    def _run_skill(self, call: SkillCall) -> str:
        rec = self.recorder
        goal_id = rec.record_action_goal(call.skill, call.goal, sim_time=self.sim_time)
        ticks = int(round(call.duration / TICK))
        start = self.pose
        frames_at = {int(ticks * (i + 1) / (call.frames + 1)) for i in range(call.frames)}
        for i in range(1, ticks + 1):
            if call.target is not None:
                f = i / ticks
                x = start[0] + f * (call.target[0] - start[0])
                y = start[1] + f * (call.target[1] - start[1])
                yaw = math.atan2(call.target[1] - start[1], call.target[0] - start[0])
                self.pose = (x, y, yaw)
            self._tick()
            if i % 10 == 0 and i < ticks:
                rec.record_action_feedback(call.skill, {"progress": round(i / ticks, 3)},
                                           goal_id=goal_id, sim_time=self.sim_time)
            if i in frames_at:
                frame = np.full(self.camera_shape, (i * 7) % 255, dtype=np.uint8)
                rec.record_camera_frame(frame, sim_time=self.sim_time)
        if call.said:
            rec.record_speech("robot", call.said, sim_time=self.sim_time)
        for item, change, status, zone in call.world:
            kind = "person" if item == "anna" else "object"
            rec.record_world_change(item, change, {"type": kind, "status": "expected"},
                                    {"type": kind, "status": status, "zone": zone,
                                     "pose": {"x": self.pose[0], "y": self.pose[1], "yaw": 0.0}},
                                    sim_time=self.sim_time)
        success = call.reason == Reason.OK
        rec.record_action_result(call.skill, success, call.reason,
                                 "done" if success else call.reason.lower(),
                                 {"pose": list(self.pose)}, goal_id=goal_id,
                                 sim_time=self.sim_time)
        self.actions.append((call.skill, goal_id, success, call.reason))
        return "succeeded" if success else "failed"

    # ---------------------------------------------------------------- the machine

    def build_machine(self) -> Any:
        """The compiled machine: one container per task, one skill state per primitive."""
        run = self

        class SkillState(smach.State):  # type: ignore[misc, name-defined]
            def __init__(self, call: SkillCall) -> None:
                smach.State.__init__(self, outcomes=["succeeded", "failed"])
                self.call = call

            def execute(self, ud: Any) -> str:
                return run._run_skill(self.call)

        root = smach.StateMachine(outcomes=["succeeded", "failed"])
        with root:
            tasks = list(PLAN.items())
            for n, (task_label, calls) in enumerate(tasks):
                task = smach.StateMachine(outcomes=["succeeded", "failed"])
                with task:
                    for i, call in enumerate(calls):
                        nxt = calls[i + 1].label if i + 1 < len(calls) else "succeeded"
                        smach.StateMachine.add(call.label, SkillState(call),
                                               transitions={"succeeded": nxt, "failed": "failed"})
                after = tasks[n + 1][0] if n + 1 < len(tasks) else "succeeded"
                smach.StateMachine.add(task_label, task,
                                       transitions={"succeeded": after, "failed": after})
        return root

    def play(self, arena: Any = None) -> str:
        """Run the whole command; returns the machine's outcome."""
        rec = self.recorder
        if arena is not None:
            rec.record_arena(arena)
        rec.record_pose(*self.pose, sim_time=self.sim_time)
        rec.record_speech("operator", COMMAND, sim_time=self.sim_time)
        rec.record_command(COMMAND, sim_time=self.sim_time)
        rec.record_interpretation(COMMAND, True, tasks=TASKS,
                                  template="get_object+deliver_object", score=0.93,
                                  tokens=COMMAND.split(), paraphrase="you want the coke for anna")
        rec.record_speech("robot", "you want me to bring the coke to anna, right?",
                          sim_time=self.sim_time)
        for _ in range(20):
            self._tick()
        rec.record_speech("operator", "robot yes", sim_time=self.sim_time)
        machine = self.build_machine()
        rec.record_machine(machine, ROOT, sim_time=self.sim_time)
        bus = EventBus()
        bus.subscribe(self.transitions)
        bus.subscribe(lambda event: rec.record_machine_event(event, sim_time=self.sim_time))
        inst = instrument(machine, bus, root_path=ROOT, clock=lambda: self.sim_time)
        try:
            outcome = machine.execute(smach.UserData())
        finally:
            inst.remove()
        self.outcome = str(outcome)
        rec.record_command_result({
            "text": COMMAND, "tasks": TASKS, "outcome": self.outcome,
            "outcomes": [{"step": t["step"], "action_type": t["action_type"],
                          "outcome": "succeeded", "reason": Reason.OK, "message": ""} for t in TASKS],
        }, sim_time=self.sim_time)
        return self.outcome


def run_synthetic(recorder: Recorder, work_units_per_tick: int = 0, arena: Any = None,
                  close: Callable[[], None] | None = None) -> SyntheticRun:
    """Play the synthetic command into `recorder` and return the run (with its own record)."""
    run = SyntheticRun(recorder, work_units_per_tick)
    run.play(arena)
    if close is not None:
        close()
    return run
