"""The simulation: one pybullet world (scene + robot) and the parts around it, composed into
the `Simulation` the simulator node, the skill servers and the tests drive. No ROS here.

The parts, each in its own module: the clock and its thread (`clock`: locking, pacing,
waits), the occupancy grids (`occupancy`), running the robot's motions (`motions`), the
robot's believed pose (`localisation`), speech and scripts (`conversation`), walking people
(`people_motion`), the map's places (`places`), staging and reset (`staging`), targeted
faults in the scene (`fault_effects`) and the truth (`truth`). This class holds the state
parts and calls the function modules, keeping the attributes and methods callers have
always used; an attribute whose value lives in a part is forwarded to it (`forwarding`).
"""

from __future__ import annotations

from collections.abc import Callable
from contextlib import AbstractContextManager
from typing import Any

import pybullet as pb

from sim_bridge import bodies, fault_effects, motions, occupancy, perception, places, staging, truth
from sim_bridge.clock import SimClock
from sim_bridge.conversation import LISTEN_MEMORY, SPEECH_WORDS_PER_SECOND, Conversation, hear
from sim_bridge.faces import FaceMemory
from sim_bridge.faults import Faults
from sim_bridge.forwarding import Forward
from sim_bridge.localisation import Localisation
from sim_bridge.occupancy import PLAN_MARGIN
from sim_bridge.operator import Script, Utterance
from sim_bridge.people_motion import PeopleMotion, Walker
from sim_bridge.planner import Obstacle, OccupancyGrid, path_length
from sim_bridge.robot import HEAD_PAN, Motion, Robot
from sim_bridge.scenario import Staging
from sim_bridge.scene import Scene
from sim_bridge.skill_io import SkillContext, SkillResult
from world_model.arena import Arena, Pose2D
from world_model.geometry import Point

#: Besides `Simulation`, the names the skills have always imported from here.
__all__ = ["LISTEN_MEMORY", "SPEECH_WORDS_PER_SECOND", "Simulation", "SkillContext", "SkillResult",
           "Utterance", "Walker"]


class Simulation:
    """The simulated home and robot, stepped by one thread."""

    now: Forward[float] = Forward("clock")
    dt: Forward[float] = Forward("clock")
    real_time_factor: Forward[float] = Forward("clock")
    idle_factor: Forward[float] = Forward("clock")
    belief_offset: Forward[Point] = Forward("localisation")
    belief_frozen: Forward[Point | None] = Forward("localisation")
    drift_active: Forward[bool] = Forward("localisation")
    scripts_raw: Forward[dict[str, Any]] = Forward("conversation")
    scripts: Forward[dict[str, Script]] = Forward("conversation")
    speech: Forward[list[Utterance]] = Forward("conversation")
    pending_speech: Forward[list[tuple[float, str, str]]] = Forward("conversation")
    on_speech: Forward[list[Callable[[Utterance], None]]] = Forward("conversation")
    walkers: Forward[dict[str, Walker]] = Forward("people_motion")
    looks_left: Forward[dict[str, int]] = Forward("people_motion")

    def __init__(self, arena: Arena, profile: str = "ideal", seed: int = 0, physics_hz: float = 240.0,
                 real_time_factor: float = 0.0, idle_factor: float = 1.0, gui: bool = False):
        self.arena = arena
        self.clock = SimClock(1.0 / physics_hz, self._advance, real_time_factor, idle_factor)
        self.lock = self.clock.lock
        self.cond = self.clock.cond
        self.client = pb.connect(pb.GUI if gui else pb.DIRECT)
        pb.setGravity(0, 0, -9.81, physicsClientId=self.client)
        pb.setTimeStep(self.dt, physicsClientId=self.client)
        self.scene = Scene(self.client, arena)
        self.robot = Robot(self.client)
        for body in self.scene.objects.values():
            self.robot.disable_collisions_with(body)
        self.robot.collides = self._robot_collides
        self.scene.held_by_robot = lambda name: self.robot.hand_of(name) is not None
        self.faults = Faults.for_profile(profile, seed)
        self.epoch = 0.0
        self.localisation = Localisation()
        self.known_obstacles: set[str] = set()
        self.conversation = Conversation()
        #: whose faces the robot recognises, by what name (reset to the arena's by `reset`)
        self.faces = FaceMemory()
        self.on_frame: list[Callable[[perception.Frame], None]] = []
        self._truth_grid: OccupancyGrid | None = None
        self._last_slow = -1.0
        self.static_grid = occupancy.static_grid(arena)
        self.people_motion = PeopleMotion(self.scene, arena, self.static_grid)
        self.reset()

    # ------------------------------------------------------------------ grids
    @property
    def plan_radius(self) -> float:
        return self.arena.robot_radius + PLAN_MARGIN

    def planning_grid(self, exclude_people: tuple[str, ...] = ()) -> OccupancyGrid:
        """What the robot's map says (see `occupancy.planning_grid`)."""
        return occupancy.planning_grid(self.static_grid, self.scene, self.now, self.known_obstacles,
                                       exclude_people)

    def truth_grid(self, exclude_people: tuple[str, ...] = ()) -> OccupancyGrid:
        return occupancy.truth_grid(self.static_grid, self.scene, self.now, exclude_people)

    def _robot_collides(self, point: Point) -> bool:
        return occupancy.robot_collides(self._truth_grid, self.robot, point)

    # ------------------------------------------------------------------ time
    def start(self) -> None:
        self.clock.start()

    def stop(self) -> None:
        self.clock.stop()

    def close(self) -> None:
        """Stop for good: waiting skills return at once, then pybullet disconnects."""
        self.clock.close()
        with self.lock:
            if pb.isConnected(self.client):
                pb.disconnect(self.client)

    def hurry(self) -> AbstractContextManager[None]:
        """While inside, the clock runs as fast as it can (someone waits on sim time)."""
        return self.clock.hurry()

    def step(self, seconds: float) -> None:
        """Advance sim time by `seconds` in the calling thread (tests without the sim thread)."""
        self.clock.step(seconds)

    def wait_until(self, predicate: Callable[[], bool], timeout: float, ctx: SkillContext) -> str:
        """See `SimClock.wait_until`: "ok", "timeout", "cancelled" or "wall_timeout"."""
        return self.clock.wait_until(predicate, timeout, ctx)

    def sleep(self, seconds: float, ctx: SkillContext) -> str:
        return self.clock.sleep(seconds, ctx)

    def _advance(self) -> None:
        """The world's share of one clock tick (the clock has already moved `now` on)."""
        dt = self.dt
        self.robot.update(dt)
        if self.walkers:
            self.people_motion.step(self.robot, dt)
        if self.now - self._last_slow >= 0.1:
            self._last_slow = self.now
            self._slow_update()
        pb.stepSimulation(physicsClientId=self.client)

    def _slow_update(self) -> None:
        """Ten times a sim second: doors, people appearing, drift, slips, due speech."""
        self.scene.update_doors(self.now)
        self.scene.update_people(self.now)
        self.localisation.update(self.faults.drift, self.arena, self.robot.base_pose()[:2])
        for hand, grip in list(self.robot.grips.items()):  # each hand's object slips on its own timer
            slip = self.faults.slip_for(grip.obj)
            if slip is not None and slip.after > 0 and self.now - grip.since >= slip.after:
                slip.times -= 1
                self.robot.detach(hand)
        self.conversation.say_due(self.now)

    def run_motion(self, motion: Motion, timeout: float, ctx: SkillContext, head: bool = False,
                   feedback: Callable[[], dict[str, Any]] | None = None, check_collisions: bool = True) -> str:
        """Run a motion until it ends (see `motions.run_motion`): its status, "cancelled",
        "timeout" or "wall_timeout"."""
        return motions.run_motion(self, motion, timeout, ctx, head, feedback, check_collisions)

    # ------------------------------------------------------------------ belief and places
    def believed_pose(self) -> Pose2D:
        """Where localisation believes the robot is (see `Localisation.believed_pose`); under
        the lock, so a staging half done (the robot reset to the start, not yet placed) is never
        published."""
        with self.lock:
            return self.localisation.believed_pose(self.robot.base_pose())

    def belief_error(self) -> Point:
        """Believed minus true position now."""
        b = self.believed_pose()
        x, y, _ = self.robot.base_pose()
        return (b.x - x, b.y - y)

    def room_at(self, point: Point) -> str:
        return self.arena.room_at(point) or ""

    def resolve_place(self, place: str) -> tuple[Pose2D | None, str]:
        """A fixed place of the map as a goal pose (see `places.resolve_place`)."""
        return places.resolve_place(self.arena, place)

    def place_pose(self, text: str) -> Pose2D | None:
        """A staging place: a place name or "x,y[,yaw]"."""
        return places.place_pose(self.arena, text)

    # ------------------------------------------------------------------ speech
    def robot_says(self, text: str, end_time: float) -> None:
        """The robot said `text` (finishing at end_time): the listeners react by their rules."""
        rx, ry, yaw = self.robot.base_pose()
        heading = yaw + self.robot.joint(HEAD_PAN)
        self.conversation.robot_says(text, self.now, end_time, (rx, ry), self.scene.people, heading=heading)

    def someone_says(self, speaker: str, text: str, delay: float = 0.0) -> None:
        """Make a speaker say something (tests, tools)."""
        with self.lock:
            self.conversation.queue(self.now + delay, speaker, text)

    def next_heard(self, since: float) -> Utterance | None:
        return self.conversation.next_heard(since)

    def hear(self, u: Utterance) -> tuple[str, str]:
        """Mark an utterance heard; returns (text, reason) through the speech fault."""
        return hear(u, self.faults)

    def set_scripts(self, raw: dict[str, Any]) -> None:
        """Operator and people scripts (see `Conversation.set_scripts`)."""
        with self.lock:
            self.conversation.set_scripts(raw, self.scene.people, self.arena.questions, self.faults.seed)

    # ------------------------------------------------------------------ perception
    def render(self) -> perception.Frame:
        with self.lock:
            self.scene.animate(self.now)  # a waving arm moves with sim time, set per frame only
            eye, target, up = self.robot.camera_pose()
            frame = perception.render(self.client, eye, target, up)
        for cb in self.on_frame:
            cb(frame)
        return frame

    # ------------------------------------------------------------------ people motion
    def person_path(self, person: str, goal: Point) -> list[Point] | None:
        """A walkable path for a person from where they stand to goal."""
        return self.people_motion.person_path(person, goal, self.now)

    def note_look(self) -> None:
        """A find_people call ended: one look for the person_absent_until {looks: N} fault."""
        with self.lock:
            self.people_motion.note_look(self.robot.base_pose()[:2], self.walk_in)

    def walk_in(self, person: str) -> None:
        """The person walks in at a door of their spot's room (see `PeopleMotion.walk_in`)."""
        self.people_motion.walk_in(person, self.faults.person_enters_from, self.now)

    # ------------------------------------------------------------------ staging and faults
    def reset(self) -> None:
        """Back to the arena's start: robot, objects, people, doors; faults' effects re-applied."""
        staging.reset(self)

    def stage(self, staging_: Staging, faults: dict[str, Any] | None = None, clear_faults: bool = False,
              scripts: dict[str, Any] | None = None) -> list[str]:
        """Apply a staging; returns the problems (see `staging.stage`)."""
        return staging.stage(self, staging_, faults, clear_faults, scripts)

    def person_spot(self, person: str, where: str, look: bodies.Look | None = None) -> Pose2D | None:
        """Where a person stands when staged at a place (see `staging.person_spot`)."""
        return staging.person_spot(self, person, where, look)

    def apply_faults(self) -> None:
        """Make the targeted faults true in the scene (times relative to now)."""
        fault_effects.apply_faults(self)

    def clear_faults(self) -> None:
        fault_effects.clear_faults(self)

    # ------------------------------------------------------------------ truth
    def ground_truth(self) -> list[dict[str, Any]]:
        """Where everything really is."""
        with self.lock:
            return truth.ground_truth(self.scene, self.robot, self.now, self.room_at)

    def travelled(self, path: list[Point]) -> float:
        return path_length(path)

    def obstacle_near(self, point: Point, radius: float = 1.2) -> list[str]:
        return occupancy.obstacles_near(self.scene, point, radius)

    def obstacle(self, name: str) -> Obstacle | None:
        entry = self.scene.obstacles.get(name)
        return None if entry is None else entry[1]
