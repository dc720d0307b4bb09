"""People who walk: along waypoints to a spot, or behind the robot when it guides them, and
the person of a `person_absent_until {looks: N}` fault who walks in once the robot has
looked for them N times.

People move at walking speed on sim time, stepped with the physics, never teleported, so
that a robot looking for or guiding someone sees them where they really are on the way.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field

from sim_bridge.planner import OccupancyGrid
from sim_bridge.robot import Robot
from sim_bridge.scene import PERSON_RADIUS, Scene
from world_model.arena import Arena, Door, Pose2D
from world_model.geometry import Point

WALK_SPEED = 0.6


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
    speed: float = WALK_SPEED
    #: sim seconds of walking after which the person stops (None: walks on)
    stops_after: float | None = None
    walked_for: float = 0.0
    stopped: bool = False


@dataclass
class GuideStyle:
    """How a person walks when the robot guides them (a staging's `pace` and `stops_after`):
    their speed, and how many sim seconds of guiding are left before they stop (once: a
    stopped person walks along again when the next guide asks them, and does not stop again)."""

    pace: float = WALK_SPEED
    stops_after: float | None = None


@dataclass
class PeopleMotion:
    """Who walks (`walkers`, by person) and who is still to walk in after looks
    (`looks_left`: person -> looks left before they walk in)."""

    scene: Scene
    arena: Arena
    static_grid: OccupancyGrid
    walkers: dict[str, Walker] = field(default_factory=dict)
    looks_left: dict[str, int] = field(default_factory=dict)
    #: person -> how they walk when guided (staged); people without one walk as they always did
    guide_styles: dict[str, GuideStyle] = field(default_factory=dict)
    #: person -> the place they walk to once the robot has met them (staged ``after_met``)
    after_met: dict[str, str] = field(default_factory=dict)

    def room_at(self, point: Point) -> str:
        return self.arena.room_at(point) or ""

    def step(self, robot: Robot, dt: float) -> None:
        """Every walker moves on by one physics step of `dt`."""
        for name, w in list(self.walkers.items()):
            st = self.scene.people[name]
            if w.stopped:
                continue
            w.walked_for += dt
            if w.stops_after is not None and w.walked_for >= w.stops_after:
                w.stopped = True
                continue
            step = w.speed * dt
            x, y = st.pose.x, st.pose.y
            if w.follow_robot:
                rx, ry, _ = robot.base_pose()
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

    def person_path(self, person: str, goal: Point, now: float) -> list[Point] | None:
        """A walkable path for a person from where they stand to goal: with a margin from walls
        and furniture where there is room for it, else squeezing through (a person fits gaps
        the robot does not, such as between a table and the wall)."""
        st = self.scene.people[person]
        obs = self.scene.door_obstacles(now) + self.scene.floor_obstacles()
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

    def note_look(self, robot_at: Point, walk_in: Callable[[str], None]) -> None:
        """A find_people call ended: it counts as a look for every person with looks left whose
        room the robot is in; after their last absent look, `walk_in` brings the person in."""
        room = self.room_at(robot_at)
        for person, n in list(self.looks_left.items()):
            st = self.scene.people[person]
            if not room or self.room_at(st.pose.point) != room:
                continue
            if n <= 1:
                del self.looks_left[person]
                walk_in(person)
            else:
                self.looks_left[person] = n - 1

    def walk_in(self, person: str, enters_from: Mapping[str, str], now: float) -> None:
        """The person appears just inside a door of the room of their spot (`enters_from`'s
        door for them, else the door nearest the spot) and walks to the spot; without a door or
        a path they appear at the spot."""
        st = self.scene.people[person]
        spot = st.pose
        room = self.room_at(spot.point)
        door_name = enters_from.get(person)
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
            path = self.person_path(person, spot.point, now)
        if path:
            self.walkers[person] = Walker(person, waypoints=list(path), final_yaw=spot.yaw)
        else:
            self.scene.pose_person(person, spot)
        self.scene.update_people(now)

    def _inside_door(self, door: Door, room: str) -> Point | None:
        """A point half a metre into `room` from the middle of `door`."""
        cx, cy = door.center
        for dx, dy in ((0.5, 0.0), (-0.5, 0.0), (0.0, 0.5), (0.0, -0.5)):
            p = (cx + dx, cy + dy)
            if self.room_at(p) == room:
                return p
        return None
