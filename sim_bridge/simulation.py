"""The simulation: one pybullet world (scene + robot), its clock, faults, speech and the one
thread that steps it. No ROS here: the node (`simulator_node`) and the tests drive it.

Thread safety: every access to pybullet and to the world's state happens under `lock` (a
re-entrant lock; `cond` is a condition on it). The sim thread takes the lock for a small batch
of physics steps, then notifies `cond`; skill threads set up motions under the lock and wait on
`cond` until their motion ends, their goal is cancelled or their sim-time budget runs out.

Time: while some skill waits on sim time (`hurry`), physics steps as fast as the machine allows
(or at `real_time_factor` when that is > 0); while nobody waits, the clock runs at
`idle_factor` times real time, so timeouts of a client still pass.
"""

from __future__ import annotations

import math
import threading
import time
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from dataclasses import dataclass, field
from typing import Any

import pybullet as pb

from sim_bridge import perception
from sim_bridge.faults import Faults, garble
from sim_bridge.operator import OPERATOR, Script, Utterance
from sim_bridge.planner import Obstacle, OccupancyGrid, path_length
from sim_bridge.robot import (
    ARM_EXTEND,
    ARM_LIFT,
    BASE_RADIUS,
    HEAD_PAN,
    HEAD_TILT,
    NAMED_ARM_POSES,
    Motion,
    Robot,
)
from sim_bridge.scenario import Staging, parse_scripts
from sim_bridge.scene import PERSON_RADIUS, Scene
from world_model.arena import Arena, Door, Pose2D
from world_model.geometry import Point
from world_model.reasons import Reason

#: Robot radius the planner keeps from obstacles (the arena's robot radius).
PLAN_MARGIN = 0.03
COLLISION_SLACK = 0.07
SPEECH_WORDS_PER_SECOND = 2.5
LISTEN_MEMORY = 3.0  # sim seconds: what was said this long before listen starts is still heard
WALK_SPEED = 0.6
#: The box of an `object_hidden` fault: its gap in front of the object's surface, its
#: thickness and its margin on each side of the object's silhouette (metres).
OCCLUDER_GAP = 0.1
OCCLUDER_THICKNESS = 0.03
OCCLUDER_MARGIN = 0.012


@dataclass
class SkillResult:
    """What a skill returns: success, a Reason code, a message for people, and result fields."""

    success: bool
    reason: str
    message: str
    data: dict[str, Any] = field(default_factory=dict)

    @staticmethod
    def ok(message: str, **data: Any) -> SkillResult:
        return SkillResult(True, Reason.OK, message, data)

    @staticmethod
    def fail(reason: str, message: str, **data: Any) -> SkillResult:
        return SkillResult(False, reason, message, data)


@dataclass
class SkillContext:
    """What a skill gets from its caller: whether the goal was cancelled, where feedback goes,
    and a wall-clock cap for any wait (a guard, never the normal way a skill ends)."""

    cancelled: Callable[[], bool] = lambda: False
    feedback: Callable[[dict[str, Any]], None] = lambda fb: None
    wall_cap: float = 120.0


@dataclass
class Walker:
    """A person walking: along waypoints, or behind the robot at `keep` metres (guided)."""

    person: str
    waypoints: list[Point] = field(default_factory=list)
    follow_robot: bool = False
    keep: float = 1.0
    trail: list[Point] = field(default_factory=list)
    done: bool = False
    final_yaw: float | None = None  # turn to this on arrival


class Simulation:
    """The simulated home and robot, stepped by one thread."""

    def __init__(self, arena: Arena, profile: str = "ideal", seed: int = 0, physics_hz: float = 240.0,
                 real_time_factor: float = 0.0, idle_factor: float = 1.0, gui: bool = False):
        self.arena = arena
        self.dt = 1.0 / physics_hz
        self.real_time_factor = real_time_factor
        self.idle_factor = idle_factor
        self.client = pb.connect(pb.GUI if gui else pb.DIRECT)
        pb.setGravity(0, 0, -9.81, physicsClientId=self.client)
        pb.setTimeStep(self.dt, physicsClientId=self.client)
        self.scene = Scene(self.client, arena)
        self.robot = Robot(self.client)
        for body in self.scene.objects.values():
            self.robot.disable_collisions_with(body)
        self.robot.collides = self._robot_collides
        self.faults = Faults.for_profile(profile, seed)
        self.lock = threading.RLock()
        self.cond = threading.Condition(self.lock)
        self.now = 0.0
        self.epoch = 0.0
        self.belief_offset = (0.0, 0.0)
        self.belief_frozen: Point | None = None
        self.drift_active = False
        self.known_obstacles: set[str] = set()
        self.scripts_raw: dict[str, Any] = {}
        self.scripts: dict[str, Script] = {OPERATOR: Script(OPERATOR)}
        self.speech: list[Utterance] = []
        self.pending_speech: list[tuple[float, str, str]] = []
        self.walkers: dict[str, Walker] = {}
        #: person -> looks left before they walk in (the person_absent_until {looks: N} fault)
        self.looks_left: dict[str, int] = {}
        self.held_since = 0.0
        self.on_speech: list[Callable[[Utterance], None]] = []
        self.on_frame: list[Callable[[perception.Frame], None]] = []
        self._hurry = 0
        self._running = False
        self._closed = False
        self._thread: threading.Thread | None = None
        self._truth_grid: OccupancyGrid | None = None
        self._last_slow = -1.0
        self.static_grid = self._static_grid()
        self.reset()

    # ------------------------------------------------------------------ grids
    def _static_grid(self) -> OccupancyGrid:
        xs = [p[0] for r in self.arena.rooms.values() for p in r.outline]
        ys = [p[1] for r in self.arena.rooms.values() for p in r.outline]
        extra = [self.arena.robot_start.point, self.arena.waiting_pose.point]
        xs += [p[0] for p in extra]
        ys += [p[1] for p in extra]
        from sim_bridge.planner import MARGIN
        grid = OccupancyGrid.empty((min(xs) - MARGIN, min(ys) - MARGIN, max(xs) + MARGIN, max(ys) + MARGIN))
        grid.add_segments(self.scene.wall_segments)
        for ob in self.scene.static_obstacles():
            grid.add_obstacle(ob)
        return grid

    @property
    def plan_radius(self) -> float:
        return self.arena.robot_radius + PLAN_MARGIN

    def planning_grid(self, exclude_people: tuple[str, ...] = ()) -> OccupancyGrid:
        """What the robot's map says: walls, furniture, closed doors, people it sees and the
        obstacles it has bumped into."""
        obs = self.scene.door_obstacles(self.now) + self.scene.person_obstacles(self.now, exclude_people)
        obs += [ob for name, (_, ob) in self.scene.obstacles.items() if name in self.known_obstacles and ob.polygon]
        return self.static_grid.with_obstacles(obs)

    def truth_grid(self, exclude_people: tuple[str, ...] = ()) -> OccupancyGrid:
        obs = self.scene.door_obstacles(self.now) + self.scene.person_obstacles(self.now, exclude_people)
        obs += self.scene.floor_obstacles()
        return self.static_grid.with_obstacles(obs)

    def _robot_collides(self, point: Point) -> bool:
        grid = self._truth_grid
        if grid is None:
            return False
        here = self.robot.base_pose()
        c_new = grid.clearance(point)
        # the grid's distances are good to about a cell: count contact only clearly inside
        if c_new >= BASE_RADIUS - COLLISION_SLACK:
            return False
        return c_new < grid.clearance((here[0], here[1])) - 1e-6

    # ------------------------------------------------------------------ thread
    def start(self) -> None:
        if self._thread is not None:
            return
        self._running = True
        self._thread = threading.Thread(target=self._loop, name="sim", daemon=True)
        self._thread.start()

    def stop(self) -> None:
        self._running = False
        if self._thread is not None:
            self._thread.join(timeout=5.0)
            self._thread = None
        with self.cond:
            self.cond.notify_all()

    def close(self) -> None:
        """Stop for good: waiting skills return at once, then pybullet disconnects."""
        self._closed = True
        self.stop()
        with self.lock:
            if pb.isConnected(self.client):
                pb.disconnect(self.client)

    def _loop(self) -> None:
        wall0, sim0, mode = time.monotonic(), self.now, None
        while self._running:
            hurry = self._hurry > 0
            factor = self.real_time_factor if self.real_time_factor > 0 else (0.0 if hurry else self.idle_factor)
            if factor != mode:
                wall0, sim0, mode = time.monotonic(), self.now, factor
            if factor <= 0:
                with self.cond:
                    for _ in range(8):
                        self._step()
                    self.cond.notify_all()
                time.sleep(0)  # let other threads take the GIL
                continue
            target = sim0 + (time.monotonic() - wall0) * factor
            with self.cond:
                n = 0
                while self.now + self.dt <= target and n < 64:
                    self._step()
                    n += 1
                if n:
                    self.cond.notify_all()
            if n < 64:
                time.sleep(0.002)

    @contextmanager
    def hurry(self) -> Iterator[None]:
        """While inside, the clock runs as fast as it can (someone waits on sim time)."""
        with self.lock:
            self._hurry += 1
        try:
            yield
        finally:
            with self.lock:
                self._hurry -= 1

    def step(self, seconds: float) -> None:
        """Advance sim time by `seconds` in the calling thread (tests without the sim thread)."""
        with self.cond:
            for _ in range(max(1, int(round(seconds / self.dt)))):
                self._step()
            self.cond.notify_all()

    def _step(self) -> None:
        dt = self.dt
        self.now += dt
        self.robot.update(dt)
        if self.walkers:
            self._walk(dt)
        if self.now - self._last_slow >= 0.1:
            self._last_slow = self.now
            self._slow_update()
        pb.stepSimulation(physicsClientId=self.client)

    def _slow_update(self) -> None:
        """Ten times a sim second: doors, people appearing, drift, slips, due speech."""
        self.scene.update_doors(self.now)
        self.scene.update_people(self.now)
        self._update_drift()
        if self.robot.held is not None:
            slip = self.faults.slip_for(self.robot.held)
            if slip is not None and slip.after > 0 and self.now - self.held_since >= slip.after:
                slip.times -= 1
                self.robot.detach()
        while self.pending_speech and self.pending_speech[0][0] <= self.now:
            t, speaker, text = self.pending_speech.pop(0)
            self._say_out(Utterance(t, speaker, text))

    def wait_until(self, predicate: Callable[[], bool], timeout: float, ctx: SkillContext) -> str:
        """Wait (holding no lock meanwhile) until predicate() holds: "ok"; or the sim-time
        budget runs out: "timeout"; or the goal is cancelled: "cancelled"; or the wall cap:
        "wall_timeout". The predicate runs under the lock."""
        wall_end = time.monotonic() + ctx.wall_cap
        with self.hurry(), self.cond:
            end = self.now + timeout
            while True:
                if predicate():
                    return "ok"
                if ctx.cancelled():
                    return "cancelled"
                if self.now >= end:
                    return "timeout"
                if time.monotonic() > wall_end or self._closed:
                    return "wall_timeout"
                if self._thread is None:  # no sim thread (tests): step here
                    for _ in range(8):
                        self._step()
                    continue
                self.cond.wait(0.02)

    def run_motion(self, motion: Motion, timeout: float, ctx: SkillContext, head: bool = False,
                   feedback: Callable[[], dict[str, Any]] | None = None, check_collisions: bool = True) -> str:
        """Run a motion until it ends; returns its status, "cancelled", "timeout" or "wall_timeout"
        (then the motion is stopped where it is)."""
        with self.lock:
            if head:
                self.robot.head_motion = motion
            else:
                self._truth_grid = self.truth_grid(tuple(self.walkers)) if check_collisions else None
                self.robot.motion = motion
        last_fb = [self.now]

        def finished() -> bool:
            if feedback is not None and self.now - last_fb[0] >= 0.5:
                last_fb[0] = self.now
                ctx.feedback(feedback())
            return motion.status != "running"

        outcome = self.wait_until(finished, timeout, ctx)
        with self.lock:
            if motion.status == "running":
                motion.status = "stopped"
            if head and self.robot.head_motion is motion:
                self.robot.head_motion = None
            if not head and self.robot.motion is motion:
                self.robot.motion = None
        return motion.status if outcome == "ok" else outcome

    def sleep(self, seconds: float, ctx: SkillContext) -> str:
        return self.wait_until(lambda: False, seconds, ctx) if seconds > 0 else "ok"

    # ------------------------------------------------------------------ belief
    def believed_pose(self) -> Pose2D:
        """Where localisation believes the robot is: the truth, shifted under an offset drift,
        or stuck at one spot under a "believes it is still in that room" drift."""
        x, y, yaw = self.robot.base_pose()
        if self.belief_frozen is not None:
            return Pose2D(self.belief_frozen[0], self.belief_frozen[1], yaw)
        return Pose2D(x + self.belief_offset[0], y + self.belief_offset[1], yaw)

    def belief_error(self) -> Point:
        """Believed minus true position now."""
        b = self.believed_pose()
        x, y, _ = self.robot.base_pose()
        return (b.x - x, b.y - y)

    def room_at(self, point: Point) -> str:
        return self.arena.room_at(point) or ""

    def _update_drift(self) -> None:
        drift = self.faults.drift
        if drift is None or self.drift_active:
            return
        x, y, _ = self.robot.base_pose()
        if drift.in_room is not None and self.room_at((x, y)) != drift.in_room:
            return
        if drift.offset is not None:
            self.belief_offset = drift.offset
        elif drift.believes_room in self.arena.rooms:
            self.belief_frozen = self.arena.rooms[drift.believes_room].stand_pose.point
        self.drift_active = True

    # ------------------------------------------------------------------ places
    def resolve_place(self, place: str) -> tuple[Pose2D | None, str]:
        """A fixed place of the map as a goal pose: (pose, "") or (None, reason) with reason
        NOT_FOUND (unknown name) or INVALID_GOAL (a name of the wrong kind)."""
        if place in ("waiting_pose", "robot_waiting_pose"):
            return self.arena.waiting_pose, ""
        name = self.arena.resolve(place)
        if name is None:
            return None, Reason.NOT_FOUND
        if name in self.arena.rooms:
            return self.arena.rooms[name].stand_pose, ""
        if name in self.arena.locations:
            return self.arena.locations[name].stand_pose, ""
        if name in self.arena.doors:
            d = self.arena.doors[name]
            return Pose2D(d.center[0], d.center[1], math.nan), ""
        return None, Reason.INVALID_GOAL

    def place_pose(self, text: str) -> Pose2D | None:
        """A staging place: a place name or "x,y[,yaw]"."""
        parts = text.split(",")
        if len(parts) in (2, 3):
            try:
                nums = [float(p) for p in parts]
                return Pose2D(nums[0], nums[1], nums[2] if len(nums) == 3 else 0.0)
            except ValueError:
                pass
        pose, _ = self.resolve_place(text)
        if pose is not None and math.isnan(pose.yaw):
            pose = Pose2D(pose.x, pose.y, 0.0)
        return pose

    # ------------------------------------------------------------------ speech
    def _say_out(self, u: Utterance) -> None:
        self.speech.append(u)
        for cb in self.on_speech:
            cb(u)

    def robot_says(self, text: str, end_time: float) -> None:
        """The robot said `text` (finishing at end_time): the listeners react by their rules."""
        self._say_out(Utterance(self.now, "robot", text, heard=True))
        rx, ry, _ = self.robot.base_pose()
        best: tuple[float, str, str, float] | None = None
        for speaker, script in self.scripts.items():
            st = self.scene.people.get(speaker)
            if st is None or not st.present(self.now):
                continue
            d = math.hypot(st.pose.x - rx, st.pose.y - ry)
            if script.hearing_range is not None and d > script.hearing_range:
                continue
            matched, reply = script.react(text)
            if matched and reply is not None and (best is None or d < best[0]):
                best = (d, speaker, reply, script.reply_delay)
        if best is not None:
            _, speaker, reply, delay = best
            self.scripts[speaker].last_said = reply
            self.pending_speech.append((end_time + delay, speaker, reply))
            self.pending_speech.sort(key=lambda e: e[0])

    def someone_says(self, speaker: str, text: str, delay: float = 0.0) -> None:
        """Make a speaker say something (tests, tools)."""
        with self.lock:
            self.pending_speech.append((self.now + delay, speaker, text))
            self.pending_speech.sort(key=lambda e: e[0])

    def next_heard(self, since: float) -> Utterance | None:
        for u in self.speech:
            if not u.heard and u.speaker != "robot" and u.t >= since:
                return u
        return None

    def hear(self, u: Utterance) -> tuple[str, str]:
        """Mark an utterance heard; returns (text, reason): the speech fault may garble it or
        lose it (reason NO_SPEECH)."""
        u.heard = True
        if self.faults.attempt_fails("speech_recognition"):
            rng = self.faults.rng("speech_recognition")
            if rng.random() < 0.5:
                return "", Reason.NO_SPEECH
            return garble(u.text.lower(), rng), Reason.OK
        return u.text.lower(), Reason.OK

    # ------------------------------------------------------------------ perception
    def render(self) -> perception.Frame:
        with self.lock:
            eye, target, up = self.robot.camera_pose()
            frame = perception.render(self.client, eye, target, up)
        for cb in self.on_frame:
            cb(frame)
        return frame

    # ------------------------------------------------------------------ people motion
    def _walk(self, dt: float) -> None:
        step = WALK_SPEED * dt
        for name, w in list(self.walkers.items()):
            st = self.scene.people[name]
            x, y = st.pose.x, st.pose.y
            if w.follow_robot:
                rx, ry, _ = self.robot.base_pose()
                w.waypoints = [p for p in w.waypoints if math.hypot(p[0] - x, p[1] - y) > 0.05]
                if not w.waypoints or math.hypot(w.waypoints[-1][0] - rx, w.waypoints[-1][1] - ry) > 0.1:
                    w.waypoints.append((rx, ry))
                if math.hypot(rx - x, ry - y) <= w.keep:
                    continue
            if not w.waypoints:
                if not w.done and w.final_yaw is not None:
                    self.scene.pose_person(name, Pose2D(x, y, w.final_yaw))
                w.done = True
                continue
            tx, ty = w.waypoints[0]
            d = math.hypot(tx - x, ty - y)
            if d <= step:
                w.waypoints.pop(0)
                nx, ny = tx, ty
            else:
                nx, ny = x + step * (tx - x) / d, y + step * (ty - y) / d
            yaw = math.atan2(ny - y, nx - x) if d > 1e-6 else st.pose.yaw
            self.scene.pose_person(name, Pose2D(nx, ny, yaw))
            if not w.trail or math.hypot(w.trail[-1][0] - nx, w.trail[-1][1] - ny) >= 0.1:
                w.trail.append((nx, ny))

    def person_path(self, person: str, goal: Point) -> list[Point] | None:
        """A walkable path for a person from where they stand to goal: with a margin from walls
        and furniture where there is room for it, else squeezing through (a person fits gaps
        the robot does not, such as between a table and the wall)."""
        st = self.scene.people[person]
        obs = self.scene.door_obstacles(self.now) + self.scene.floor_obstacles()
        grid = self.static_grid.with_obstacles(obs)
        for radius in (PERSON_RADIUS + 0.05, PERSON_RADIUS):
            start = grid.nearest_free(st.pose.point, radius, 1.0)
            end = grid.nearest_free(goal, radius, 1.0)
            if start is None or end is None:
                continue
            path = grid.astar(start, end, radius)
            if path is not None:
                return path[1:]
        return None

    def note_look(self) -> None:
        """A find_people call ended: it counts as a look for every person of the
        person_absent_until {looks: N} fault whose room the robot is in; after their last
        absent look, the person walks in."""
        with self.lock:
            room = self.room_at(self.robot.base_pose()[:2])
            for person, n in list(self.looks_left.items()):
                st = self.scene.people[person]
                if not room or self.room_at(st.pose.point) != room:
                    continue
                if n <= 1:
                    del self.looks_left[person]
                    self.walk_in(person)
                else:
                    self.looks_left[person] = n - 1

    def walk_in(self, person: str) -> None:
        """The person appears just inside a door of the room of their spot (the fault's
        `enters_from`, else the door nearest the spot) and walks to the spot; without a door or
        a path they appear at the spot."""
        st = self.scene.people[person]
        spot = st.pose
        room = self.room_at(spot.point)
        door_name = self.faults.person_enters_from.get(person)
        doors = [d for d in self.arena.doors.values() if room in d.rooms]
        if door_name in self.arena.doors:
            doors = [self.arena.doors[door_name]]
        doors.sort(key=lambda d: math.dist(d.center, spot.point))
        st.present_from = None
        start = self._inside_door(doors[0], room) if doors and room else None
        path = None
        if start is not None:
            self.scene.pose_person(person, Pose2D(start[0], start[1], math.atan2(spot.y - start[1],
                                                                                  spot.x - start[0])))
            path = self.person_path(person, spot.point)
        if path:
            self.walkers[person] = Walker(person, waypoints=list(path), final_yaw=spot.yaw)
        else:
            self.scene.pose_person(person, spot)
        self.scene.update_people(self.now)

    def _inside_door(self, door: Door, room: str) -> Point | None:
        """A point half a metre into `room` from the middle of `door`."""
        cx, cy = door.center
        for dx, dy in ((0.5, 0.0), (-0.5, 0.0), (0.0, 0.5), (0.0, -0.5)):
            p = (cx + dx, cy + dy)
            if self.room_at(p) == room:
                return p
        return None

    # ------------------------------------------------------------------ staging
    def reset(self) -> None:
        """Back to the arena's start: robot, objects, people, doors; faults' effects re-applied."""
        with self.lock:
            self.epoch = self.now
            self.robot.motion = None
            self.robot.head_motion = None
            if self.robot.held is not None:
                self.robot.detach()
            s = self.arena.robot_start
            self.robot.set_base_pose(s.x, s.y, s.yaw)
            self.robot.set_joint(ARM_LIFT, NAMED_ARM_POSES["home"][0])
            self.robot.set_joint(ARM_EXTEND, 0.0)
            self.robot.set_joint(HEAD_PAN, 0.0)
            self.robot.set_joint(HEAD_TILT, 0.0)
            self.belief_offset = (0.0, 0.0)
            self.belief_frozen = None
            self.drift_active = False
            self.known_obstacles.clear()
            self.walkers.clear()
            for name in self.scene.objects:
                self.scene.remove_object(name)
            for name, spec in self.arena.objects.items():
                if spec.start is not None and spec.start in self.arena.locations:
                    self.scene.place_object(name, spec.start)
            for name, st in self.scene.people.items():
                st.absent = not st.spec.present
                st.present_from = None if st.spec.arrives_at is None else self.epoch + st.spec.arrives_at
                st.route = st.spec.route
                self.scene.pose_person(name, st.spec.pose)
            self.scene.update_people(self.now)
            for name, door in self.scene.doors.items():
                door_spec = self.arena.doors[name]
                door.opened_at = None
                door.opens_at = None if door_spec.opens_at is None else self.epoch + door_spec.opens_at
                if door.body is not None and door_spec.opens_at is None:
                    door.opens_at = self.epoch  # a panel of a door without opening time stands open
            self.scene.clear_obstacles()
            self.pending_speech.clear()
            for u in self.speech:
                u.heard = True
            self.set_scripts(self.scripts_raw)
            self.apply_faults()
            self.scene.update_doors(self.now)
            self._settle()

    def _settle(self) -> None:
        for _ in range(30):
            pb.stepSimulation(physicsClientId=self.client)

    def set_scripts(self, raw: dict[str, Any]) -> None:
        """Operator and people scripts (a scenario's `operator:`/`people:` sections); dialogue
        state starts afresh. The arena's questions go to people without one, picked by seed."""
        with self.lock:
            self.scripts_raw = raw
            scripts = parse_scripts(raw)
            scripts.setdefault(OPERATOR, Script(OPERATOR))
            questions = self.arena.questions
            for i, name in enumerate(self.scene.people):
                if name == OPERATOR:
                    continue
                script = scripts.setdefault(name, Script(name, hearing_range=2.5))
                if script.question is None and questions:
                    q = questions[(self.faults.seed * 7 + i) % len(questions)]
                    script.question = (q.text, q.answer)
            self.scripts = scripts

    def apply_faults(self) -> None:
        """Make the targeted faults true in the scene (times relative to now)."""
        f = self.faults
        for obj in f.object_absent:
            if obj in self.scene.objects:
                if self.robot.held == obj:
                    self.robot.detach()
                self.scene.remove_object(obj)
        for obj in f.object_hidden:
            self._hide(obj)
        for person, t in f.person_absent_until.items():
            if person in self.scene.people:
                self.scene.people[person].present_from = self.now + t
        self.looks_left.clear()
        for person, n in f.person_absent_looks.items():
            if person in self.scene.people and n > 0:
                self.looks_left[person] = n
                self.walkers.pop(person, None)
                self.scene.people[person].present_from = math.inf
        for i, block in enumerate(f.path_blocked):
            center: Point = (block.x, block.y)
            if block.at:
                pose = self.place_pose(block.at)
                if pose is None:
                    continue
                center = pose.point
            self.scene.add_obstacle_box(f"blocked_{i}", center, block.size)
        for door, t in f.door_opens_at.items():
            if door in self.scene.doors:
                self.scene.doors[door].opens_at = self.now + t
                self.scene.doors[door].opened_at = None
        self.scene.update_people(self.now)
        self.scene.update_doors(self.now)

    def _hide(self, obj: str) -> None:
        """Put a narrow box right in front of an object, on the line of sight from its
        placement's stand pose: from the stand pose the object is hidden, from a step aside
        (about 0.4 m, the executor's lateral move) or another side of the furniture it shows."""
        loc_name = self.scene.location_of(obj)
        if loc_name is None:
            return
        loc = self.arena.locations[loc_name]
        (ox, oy, _), _ = self.scene.object_pose(obj)
        sp = loc.stand_pose
        d = math.hypot(sp.x - ox, sp.y - oy)
        if d < 1e-6:
            return
        ux, uy = (sp.x - ox) / d, (sp.y - oy) / d
        spec = self.scene.object_specs[obj]
        radius = max(spec.size[:2]) / 2
        # just wide enough to cover the object's silhouette from the stand pose (the shadow a
        # box at gap g casts grows by d / (d - g)), plus a margin for where the robot stops
        width = 2 * radius * d / (d - OCCLUDER_GAP) + 2 * OCCLUDER_MARGIN
        height = spec.size[2] + 0.25
        gap = radius + OCCLUDER_GAP
        cx, cy = ox + ux * gap, oy + uy * gap
        self.scene.add_occluder(f"occluder_{obj}", (cx, cy, loc.height + height / 2),
                                (OCCLUDER_THICKNESS, width, height), math.atan2(uy, ux))

    def clear_faults(self) -> None:
        with self.lock:
            self.faults.clear_targeted()
            self.scene.clear_obstacles()
            self.known_obstacles.clear()
            self.belief_offset = (0.0, 0.0)
            self.belief_frozen = None
            self.drift_active = False
            self.looks_left.clear()
            for st in self.scene.people.values():
                st.present_from = None if st.spec.arrives_at is None else self.epoch + st.spec.arrives_at
            for name, door in self.scene.doors.items():
                opens = self.arena.doors[name].opens_at
                door.opens_at = self.epoch if opens is None else self.epoch + opens
            self.scene.update_people(self.now)
            self.scene.update_doors(self.now)

    def stage(self, staging: Staging, faults: dict[str, Any] | None = None, clear_faults: bool = False,
              scripts: dict[str, Any] | None = None) -> list[str]:
        """Apply a staging: reset, clear faults, objects, people, faults, scripts, robot place.
        Returns the problems (nothing changes for a bad entry; the others still apply)."""
        problems: list[str] = []
        with self.lock:
            if clear_faults:
                self.clear_faults()
            if scripts is not None:
                self.scripts_raw = scripts
            if staging.reset:
                self.reset()
            for obj, where in staging.objects.items():
                problems += self._stage_object(obj, where)
            for person, where in staging.people.items():
                problems += self._stage_person(person, where)
            if faults:
                self.faults.apply(faults)
                self.apply_faults()
            if scripts is not None and not staging.reset:
                self.set_scripts(scripts)
            if staging.robot:
                pose = self.place_pose(staging.robot)
                if pose is None:
                    problems.append(f"robot: unknown place {staging.robot!r}")
                else:
                    self.robot.set_base_pose(pose.x, pose.y, pose.yaw)
                    self.belief_offset = (0.0, 0.0)
                    self.belief_frozen = None
                    self.drift_active = False
            self._settle()
        return problems

    def _stage_object(self, obj: str, where: str) -> list[str]:
        name = self.arena.resolve(obj)
        if name is None or name not in self.scene.objects:
            return [f"objects: unknown object {obj!r}"]
        if self.robot.held == name:
            self.robot.detach()
        if where == "absent":
            self.scene.remove_object(name)
            return []
        if where == "robot":
            if self.robot.held is not None:
                self.robot.detach()
            self.robot.set_joint(ARM_LIFT, NAMED_ARM_POSES["carry"][0])
            self.robot.set_joint(ARM_EXTEND, NAMED_ARM_POSES["carry"][1])
            gx, gy, gz = self.robot.gripper_point()
            self.scene.release_from_person(name)
            pb.changeDynamics(self.scene.objects[name], -1, mass=self.arena.objects[name].mass,
                              physicsClientId=self.client)
            pb.resetBasePositionAndOrientation(self.scene.objects[name], (gx, gy, gz), (0, 0, 0, 1),
                                               physicsClientId=self.client)
            self.robot.attach(name, self.scene.objects[name])
            self.held_since = self.now
            return []
        if where in self.scene.people:
            self.scene.give_to_person(name, where)
            return []
        place = self.arena.resolve(where)
        if place is None or place not in self.arena.locations:
            return [f"objects.{obj}: unknown placement {where!r}"]
        if not self.scene.place_object(name, place):
            return [f"objects.{obj}: no room left on {where}"]
        return []

    def _stage_person(self, person: str, where: str) -> list[str]:
        name = self.arena.resolve(person)
        if name is None or name not in self.scene.people:
            return [f"people: unknown person {person!r}"]
        st = self.scene.people[name]
        self.walkers.pop(name, None)
        if where == "absent":
            st.absent = True
            self.scene.update_people(self.now)
            return []
        pose = self.person_spot(name, where)
        if pose is None:
            return [f"people.{person}: unknown place {where!r}"]
        st.absent = False
        st.present_from = None
        self.scene.pose_person(name, pose)
        self.scene.update_people(self.now)
        return []

    def person_spot(self, person: str, where: str) -> Pose2D | None:
        """Where a person stands when staged at a place: their own spot if it is in that room;
        else in front of the robot's stand pose of the place (so the robot, arriving there,
        sees them), moved to free space."""
        spec = self.scene.people[person].spec
        canon = self.arena.resolve(where) or where
        if canon in self.arena.rooms and spec.room == canon:
            return spec.pose
        pose = self.place_pose(where)
        if pose is None:
            return None
        if canon in self.arena.locations or canon in self.arena.rooms:
            sp = pose
            ahead = 1.2 if canon in self.arena.rooms else 0.9
            side = 0.0 if canon in self.arena.rooms else 0.7
            px = sp.x + ahead * math.cos(sp.yaw) - side * math.sin(sp.yaw)
            py = sp.y + ahead * math.sin(sp.yaw) + side * math.cos(sp.yaw)
            grid = self.static_grid.with_obstacles(self.scene.door_obstacles(self.now))
            spot = grid.nearest_free((px, py), PERSON_RADIUS + 0.05, 1.5) or (px, py)
            return Pose2D(spot[0], spot[1], math.atan2(sp.y - spot[1], sp.x - spot[0]))
        return pose

    # ------------------------------------------------------------------ truth
    def ground_truth(self) -> list[dict[str, Any]]:
        """Where everything really is."""
        out: list[dict[str, Any]] = []
        with self.lock:
            for name in self.scene.objects:
                if not self.scene.object_in_scene(name):
                    continue
                (x, y, z), yaw = self.scene.object_pose(name)
                held = "robot" if self.robot.held == name else self.scene.held_by_person.get(name, ("", 0))[0]
                out.append(dict(name=name, kind="object", x=x, y=y, z=z, yaw=yaw, room=self.room_at((x, y)),
                                location="" if held else (self.scene.location_of(name) or ""), held_by=held))
            for name, st in self.scene.people.items():
                if not st.present(self.now):
                    continue
                out.append(dict(name=name, kind="operator" if name == OPERATOR else "person", x=st.pose.x,
                                y=st.pose.y, z=0.0, yaw=st.pose.yaw, room=self.room_at(st.pose.point), location="",
                                held_by=""))
            x, y, yaw = self.robot.base_pose()
            out.append(dict(name="robot", kind="robot", x=x, y=y, z=0.0, yaw=yaw, room=self.room_at((x, y)),
                            location="", held_by=""))
        return out

    def travelled(self, path: list[Point]) -> float:
        return path_length(path)

    def obstacle_near(self, point: Point, radius: float = 1.2) -> list[str]:
        names = []
        for name, (_, ob) in self.scene.obstacles.items():
            if not ob.polygon:
                continue
            cx = sum(p[0] for p in ob.polygon) / len(ob.polygon)
            cy = sum(p[1] for p in ob.polygon) / len(ob.polygon)
            if math.hypot(cx - point[0], cy - point[1]) <= radius:
                names.append(name)
        return names

    def obstacle(self, name: str) -> Obstacle | None:
        entry = self.scene.obstacles.get(name)
        return None if entry is None else entry[1]
