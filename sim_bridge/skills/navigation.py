"""Base skills: navigate, attend, follow a person, guide a person, wait for a door.

Navigation plans with A* on the robot's map from where the robot *believes* it is, and drives
the base along the path in sim time; what the base really hits decides BLOCKED.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

from sim_bridge.robot import (
    ANGULAR_SPEED,
    BASE_RADIUS,
    HEAD_PAN,
    LINEAR_SPEED,
    BaseMotion,
    JointMotion,
    Motion,
    Robot,
    wrap,
)
from sim_bridge.simulation import Simulation as Sim
from sim_bridge.simulation import SkillContext, SkillResult, Walker
from world_model import standing
from world_model.arena import Pose2D
from world_model.geometry import Point, distance_to_polygon, segment_distance
from world_model.reasons import Reason

DEFAULT_TOLERANCE = 0.15
DEFAULT_TIMEOUT = 120.0
#: How far the robot stands off furniture after attending it (base edge to furniture edge).
ATTEND_GAP = 0.12
ATTEND_RANGE = 1.6
NEAR_PERSON = 2.5
#: How close (m) the robot closes up behind a followed person who stopped before it is in the
#: room it follows them to.
FOLLOW_CLOSE_UP = 0.6
#: A head panned further than this (radians) turns ahead before the robot drives off.
HEAD_AHEAD = 0.05
#: How far from an occupied goal the planner looks for free space to stop at.
GOAL_SEARCH = 1.0


def _reason_of(status: str) -> tuple[str, str]:
    return {"cancelled": (Reason.CANCELLED, "cancelled"), "timeout": (Reason.TIMEOUT, "ran out of time"),
            "wall_timeout": (Reason.TIMEOUT, "the simulation did not advance in time")}.get(status, (Reason.INTERNAL, status))


@dataclass
class Drive:
    """The outcome of driving: status, path length driven, the goal actually used."""

    status: str
    travelled: float
    goal: Point
    message: str = ""
    faulted: bool = False
    waypoints: list[Point] = field(default_factory=list)


def drive_to(sim: Sim, ctx: SkillContext, goal: Point, final_yaw: float | None, tolerance: float,
             timeout: float, exclude_people: tuple[str, ...] = (),
             watch: Callable[[BaseMotion], dict[str, Any]] | None = None) -> Drive:
    """Plan from the believed pose to goal and drive there. Status: "done", "unreachable",
    "blocked", "cancelled", "timeout" or "wall_timeout". `watch`, if given, is called with
    the motion every half sim second: what it returns joins the feedback, and a status it
    sets on the motion (other than "running") stops the drive with that status."""
    with sim.lock:
        belief = sim.believed_pose()
        grid = sim.planning_grid(exclude_people)
        r = sim.plan_radius
        if not grid.inside(grid.cell(goal)):
            return Drive("unreachable", 0.0, goal, "the goal lies outside the map")
        start = belief.point
        prefix: list[Point] = []
        if not grid.is_free(start, r):
            free = grid.nearest_free(start, r, 1.0)
            if free is None:
                return Drive("unreachable", 0.0, goal, "the robot is stuck: no free space around it")
            prefix, start = [free], free
        target = goal
        if not grid.is_free(goal, r):
            free = grid.nearest_free(goal, r, max(GOAL_SEARCH, tolerance))
            if free is None:
                return Drive("unreachable", 0.0, goal, "the goal is not free space")
            target = free
        path = grid.astar(start, target, r)
        if path is None:
            closed = [d.name for d in sim.scene.doors.values() if not d.is_open(sim.now)]
            why = f" (closed: {', '.join(closed)})" if closed else ""
            return Drive("unreachable", 0.0, goal, f"no path to the goal{why}")
        waypoints = prefix + path[1:]
        faulted = sim.faults.attempt_fails("navigation")
        if faulted and waypoints:
            rng = sim.faults.rng("navigation")
            waypoints = _cut_path([belief.point] + waypoints, rng.uniform(0.3, 0.7))
            final_yaw = None
        ox, oy = sim.belief_error()
        truth = [(x - ox, y - oy) for x, y in waypoints]
        motion = BaseMotion(waypoints=truth, final_yaw=final_yaw, reverse_ok=True)

    def feedback() -> dict[str, Any]:
        b = sim.believed_pose()
        left = motion.waypoints
        rem = 0.0
        here: Point = sim.robot.base_pose()[:2]
        for p in left:
            rem += math.dist(here, p)
            here = p
        out: dict[str, Any] = {"x": b.x, "y": b.y, "yaw": b.yaw, "distance_remaining": rem}
        if watch is not None:
            out.update(watch(motion))
        return out

    status = sim.run_motion(motion, timeout, ctx, feedback=feedback)
    if status == "blocked":
        with sim.lock:
            x, y, _ = sim.robot.base_pose()
            sim.known_obstacles.update(sim.obstacle_near((x, y)))
    if status == "done" and faulted:
        status = "blocked"
    return Drive(status, motion.travelled, target, faulted=faulted)


def _cut_path(points: list[Point], fraction: float) -> list[Point]:
    total = sum(math.dist(a, b) for a, b in zip(points, points[1:], strict=False))
    want = total * fraction
    out: list[Point] = []
    for a, b in zip(points, points[1:], strict=False):
        leg = math.dist(a, b)
        if want <= leg:
            t = want / leg if leg > 0 else 0.0
            out.append((a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])))
            return out
        out.append(b)
        want -= leg
    return out


def navigate(sim: Sim, ctx: SkillContext, place: str = "", x: float = 0.0, y: float = 0.0, yaw: float = 0.0,
             use_yaw: bool = False, tolerance: float = 0.0, timeout: float = 0.0) -> SkillResult:
    """Drive to a fixed place of the map (room, placement, beacon, door, waiting pose) or a pose."""
    tolerance = tolerance or DEFAULT_TOLERANCE
    timeout = timeout or DEFAULT_TIMEOUT
    if place:
        pose, why = sim.resolve_place(place)
        if pose is None:
            msg = f"I know no place called {place!r}" if why == Reason.NOT_FOUND else \
                f"{place!r} is not a place I can drive to (it is a {sim.arena.kind_of(place)})"
            return _nav_result(sim, SkillResult.fail(why, msg), 0.0)
        final_yaw = None if math.isnan(pose.yaw) else pose.yaw
        goal: Point = pose.point
    else:
        if not all(math.isfinite(v) for v in (x, y, yaw)):
            return _nav_result(sim, SkillResult.fail(Reason.INVALID_GOAL, "the goal pose is not a number"), 0.0)
        goal, final_yaw = (x, y), (yaw if use_yaw else None)
    # the robot drives looking where it goes: a head left turned (by a search's look to one
    # side) turns ahead first, so what it sees on arrival is what lies ahead of it
    with sim.lock:
        turned = abs(sim.robot.joint(HEAD_PAN)) > HEAD_AHEAD
    if turned:
        status = sim.run_motion(JointMotion(targets={HEAD_PAN: 0.0}), 10.0, ctx, head=True)
        if status != "done":
            reason, text = _reason_of(status)
            return _nav_result(sim, SkillResult.fail(reason, f"turning the head ahead {text}"), 0.0)
    drive = drive_to(sim, ctx, goal, final_yaw, tolerance, timeout)
    where = place or f"({goal[0]:.2f}, {goal[1]:.2f})"
    if drive.status == "done":
        b = sim.believed_pose()
        short = math.dist(b.point, goal)
        if short > tolerance + GOAL_SEARCH:
            return _nav_result(sim, SkillResult.fail(Reason.UNREACHABLE, f"ended {short:.1f} m from {where}"),
                               drive.travelled)
        msg = f"arrived at {where}" if short <= tolerance + 0.05 else \
            f"stopped {short:.1f} m from {where}: the goal itself is not free"
        return _nav_result(sim, SkillResult.ok(msg), drive.travelled)
    if drive.status == "unreachable":
        return _nav_result(sim, SkillResult.fail(Reason.UNREACHABLE, f"cannot reach {where}: {drive.message}"),
                           drive.travelled)
    if drive.status == "blocked":
        msg = "the planner found no way out of a cluttered spot" if drive.faulted else "an obstacle blocks the way"
        return _nav_result(sim, SkillResult.fail(Reason.BLOCKED, f"stopped on the way to {where}: {msg}"),
                           drive.travelled)
    reason, text = _reason_of(drive.status)
    return _nav_result(sim, SkillResult.fail(reason, f"navigation to {where} {text}"), drive.travelled)


def _nav_result(sim: Sim, result: SkillResult, travelled: float) -> SkillResult:
    with sim.lock:
        b = sim.believed_pose()
        result.data.update(x=b.x, y=b.y, yaw=b.yaw, room=sim.room_at(b.point), distance_travelled=travelled)
    return result


def attend(sim: Sim, ctx: SkillContext, location: str = "") -> SkillResult:
    """Face a piece of furniture and move up to it, so the arm can work on it."""
    name = sim.arena.resolve(location)
    if name is None:
        return SkillResult.fail(Reason.NOT_FOUND, f"I know no furniture called {location!r}", distance=0.0)
    if name not in sim.arena.locations:
        return SkillResult.fail(Reason.INVALID_GOAL, f"{location!r} is not furniture", distance=0.0)
    loc = sim.arena.locations[name]
    with sim.lock:
        x, y, _ = sim.robot.base_pose()
        edge = distance_to_polygon(loc.footprint, (x, y)) - BASE_RADIUS
        if edge > ATTEND_RANGE:
            return SkillResult.fail(Reason.OUT_OF_REACH, f"the {sim.arena.display(name)} is {edge:.1f} m away: "
                                    "navigate there first", distance=edge)
        near = _nearest_on_polygon(loc.footprint, (x, y))
        if any(_crosses((x, y), near, a, b) for a, b in sim.scene.wall_segments):
            return SkillResult.fail(Reason.OUT_OF_REACH, f"a wall stands between me and the {sim.arena.display(name)}: "
                                    "navigate there first", distance=edge)
        d = math.dist((x, y), near)
        face = math.atan2(near[1] - y, near[0] - x)
        stand = BASE_RADIUS + ATTEND_GAP
        target = (near[0] - stand * math.cos(face), near[1] - stand * math.sin(face)) if d > stand else (x, y)
        motion = BaseMotion(waypoints=[target] if d > stand else [], final_yaw=face)
    status = sim.run_motion(motion, 30.0, ctx, check_collisions=False)
    with sim.lock:
        x, y, _ = sim.robot.base_pose()
        edge = distance_to_polygon(loc.footprint, (x, y)) - BASE_RADIUS
    if status != "done":
        reason, text = _reason_of(status)
        return SkillResult.fail(reason, f"attending the {sim.arena.display(name)} {text}", distance=edge)
    return SkillResult.ok(f"at the {sim.arena.display(name)}", distance=edge)


def _crosses(p1: Point, p2: Point, q1: Point, q2: Point) -> bool:
    """Whether segments p1-p2 and q1-q2 properly intersect."""
    def orient(a: Point, b: Point, c: Point) -> float:
        return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])
    d1, d2 = orient(q1, q2, p1), orient(q1, q2, p2)
    d3, d4 = orient(p1, p2, q1), orient(p1, p2, q2)
    return d1 * d2 < 0 and d3 * d4 < 0


def _nearest_on_polygon(poly: tuple[Point, ...], p: Point) -> Point:
    best: tuple[float, Point] = (math.inf, poly[0])
    for i in range(len(poly)):
        a, b = poly[i], poly[(i + 1) % len(poly)]
        d = segment_distance(p, a, b)
        if d < best[0]:
            dx, dy = b[0] - a[0], b[1] - a[1]
            ll = dx * dx + dy * dy
            t = 0.0 if ll == 0 else max(0.0, min(1.0, ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / ll))
            best = (d, (a[0] + t * dx, a[1] + t * dy))
    return best[1]


def _person_near(sim: Sim, person: str, reach: float = NEAR_PERSON) -> tuple[str | None, str]:
    """The person to follow/guide: by name, or the nearest present person (one in the robot's
    room before one behind a wall); must be within `reach` metres."""
    x, y, _ = sim.robot.base_pose()
    here = sim.room_at((x, y))
    candidates = []
    for name, st in sim.scene.people.items():
        if not st.present(sim.now) or (person and name != person) or (not person and name == "operator"):
            continue
        candidates.append((sim.room_at(st.pose.point) != here, math.hypot(st.pose.x - x, st.pose.y - y), name))
    if person and person not in sim.scene.people:
        return None, f"I know no person called {person!r}"
    if not candidates:
        return None, f"{person or 'nobody'} is not here"
    _, d, name = min(candidates)
    if d > reach:
        return None, f"{sim.arena.display(name)} is not near me ({d:.1f} m away)"
    return name, ""


@dataclass
class FollowMotion(Motion):
    """Drive behind a walking person along their trail, keeping `keep` metres."""

    walker: Walker | None = None
    keep: float = 1.0
    lost_at: float | None = None  # fraction of the trail after which the robot loses the person
    travelled: float = 0.0
    until_room: str = ""
    room_of: object = None
    #: whether the robot stands in `until_room` (None: no room to reach)
    robot_in_room: Callable[[], bool] | None = None
    #: whether the robot is closing up behind a person who stopped with it outside the room
    closing_up: bool = False

    def advance(self, robot: Robot, dt: float) -> bool:
        w = self.walker
        assert w is not None
        st_pose = self._person_pose()
        x, y, yaw = robot.base_pose()
        dist = math.hypot(st_pose[0] - x, st_pose[1] - y)
        if self.lost_at is not None and self.travelled >= self.lost_at:
            self.status = "lost"
            return True
        # a person who stopped just inside the room asked for leaves the robot, at its
        # following distance, still behind the door: it closes up until it is in the room too
        # (or as close as it comes behind them: `follow_person` then says it is not in the room)
        self.closing_up = self.closing_up or (w.done and self.robot_in_room is not None and not self.robot_in_room())
        closing_up = self.closing_up   # once begun, on to the close distance (not just over the door's line)
        keep = FOLLOW_CLOSE_UP if closing_up else self.keep
        if w.done and dist <= (keep + 0.05 if closing_up else keep + 0.4):
            self.status = "done"
            return True
        if dist <= keep:
            return False
        trail = w.trail
        while trail and math.hypot(trail[0][0] - x, trail[0][1] - y) < 0.15:
            trail.pop(0)
        tx, ty = trail[0] if trail else st_pose
        heading = math.atan2(ty - y, tx - x)
        err = wrap(heading - yaw)
        turn = ANGULAR_SPEED * dt
        yaw = heading if abs(err) <= turn else yaw + math.copysign(turn, err)
        if abs(err) < 0.6:
            move = min(LINEAR_SPEED * dt, math.hypot(tx - x, ty - y))
            x, y = x + move * math.cos(yaw), y + move * math.sin(yaw)
            self.travelled += move
        robot.set_base_pose(x, y, yaw)
        return False

    def _person_pose(self) -> Point:
        fn = self.room_of
        assert callable(fn)
        return fn()


def follow_person(sim: Sim, ctx: SkillContext, person: str = "", until_room: str = "",
                  timeout: float = 0.0) -> SkillResult:
    """The person walks their route (or to `until_room`); the robot follows close behind."""
    timeout = timeout or DEFAULT_TIMEOUT
    with sim.lock:
        name, why = _person_near(sim, sim.arena.resolve(person) or person if person else "")
        if name is None:
            return _follow_result(sim, SkillResult.fail(Reason.NOT_FOUND, why), "")
        room = sim.arena.resolve(until_room) if until_room else ""
        if until_room and room not in sim.arena.rooms:
            return _follow_result(sim, SkillResult.fail(Reason.NOT_FOUND, f"I know no room called {until_room!r}"), name)
        st = sim.scene.people[name]
        goals: list[Point] = [p.point for p in st.route]
        if room and (not goals or sim.room_at(goals[-1]) != room):
            goals.append(sim.arena.rooms[room].stand_pose.point)
        waypoints: list[Point] = []
        for g in goals:
            path = sim.person_path(name, g) if not waypoints else _path_from(sim, waypoints[-1], g)
            if path:
                waypoints += path
        walker = Walker(name, waypoints)
        sim.walkers[name] = walker
        total = sum(math.dist(a, b) for a, b in zip([st.pose.point] + waypoints, waypoints, strict=False))
        lost = None
        if sim.faults.attempt_fails("navigation") and total > 0.5:
            lost = total * sim.faults.rng("navigation").uniform(0.2, 0.6)

        def person_pose() -> Point:
            return sim.scene.people[name].pose.point

        def robot_in_room() -> bool:
            return sim.room_at(sim.robot.base_pose()[:2]) == room

        motion = FollowMotion(walker=walker, lost_at=lost, room_of=person_pose, until_room=room or "",
                              robot_in_room=robot_in_room if room else None)

    def until_room_reached() -> bool:
        # both in the room: the person stepping through its door is not the robot following them in
        # (closing up behind one who stopped, the robot goes on to the close distance)
        return bool(room) and sim.room_at(sim.scene.people[name].pose.point) == room and robot_in_room() and \
            not motion.closing_up and math.dist(sim.robot.base_pose()[:2], sim.scene.people[name].pose.point) <= 1.6

    def finished() -> bool:
        if until_room_reached():
            motion.status = "done"
        return motion.status != "running"

    def feedback() -> dict[str, object]:
        return {"distance_to_person": math.dist(sim.robot.base_pose()[:2], person_pose()),
                "room": sim.room_at(sim.robot.base_pose()[:2])}

    with sim.lock:
        sim._truth_grid = None
        sim.robot.motion = motion
    last = [sim.now]

    def check() -> bool:
        if sim.now - last[0] >= 0.5:
            last[0] = sim.now
            ctx.feedback(feedback())
        return finished()

    status = sim.wait_until(check, timeout, ctx)
    with sim.lock:
        if motion.status == "running":
            motion.status = "stopped"
        sim.robot.motion = None
        sim.walkers.pop(name, None)
        final = sim.room_at(sim.scene.people[name].pose.point)
        robot_room = sim.room_at(sim.robot.base_pose()[:2])
    if status == "ok" and motion.status == "done" and room and final != room:
        # the person stopped (no way for them to walk there) before the room asked for
        return _follow_result(sim, SkillResult.fail(
            Reason.UNREACHABLE, f"{sim.arena.display(name)} stopped in the {sim.arena.display(final) or 'outside'}, "
            f"not in the {sim.arena.display(room)}", final_room=final), name)
    if status == "ok" and motion.status == "done" and room and robot_room != room:
        # they are in the room, but the robot stopped behind them outside it: not followed there
        return _follow_result(sim, SkillResult.fail(
            Reason.UNREACHABLE, f"I stopped behind {sim.arena.display(name)} in the "
            f"{sim.arena.display(robot_room) or 'outside'}, not in the {sim.arena.display(room)}",
            final_room=final), name)
    if status == "ok" and motion.status == "done":
        return _follow_result(sim, SkillResult.ok(f"followed {sim.arena.display(name)} to the "
                                                  f"{sim.arena.display(final) or 'outside'}", final_room=final), name)
    if motion.status == "lost":
        return _follow_result(sim, SkillResult.fail(Reason.NOT_FOUND, f"I lost {sim.arena.display(name)}",
                                                    final_room=final), name)
    reason, text = _reason_of(status)
    return _follow_result(sim, SkillResult.fail(reason, f"following {text}", final_room=final), name)


def _path_from(sim: Sim, start: Point, goal: Point) -> list[Point] | None:
    grid = sim.static_grid.with_obstacles(sim.scene.door_obstacles(sim.now) + sim.scene.floor_obstacles())
    r = 0.3
    s = grid.nearest_free(start, r, 1.0)
    g = grid.nearest_free(goal, r, 1.0)
    if s is None or g is None:
        return None
    path = grid.astar(s, g, r)
    return None if path is None else path[1:]


def _follow_result(sim: Sim, result: SkillResult, name: str) -> SkillResult:
    with sim.lock:
        st = sim.scene.people.get(name)
        px, py = (st.pose.x, st.pose.y) if st is not None else (0.0, 0.0)
    result.data.setdefault("final_room", sim.room_at((px, py)) if st is not None else "")
    result.data.update(person_x=px, person_y=py)
    return result


#: A guided person further behind the robot than this (metres) is lagging.
LAG_DISTANCE = 3.0
#: A guided person who stopped walking and is this far behind (metres) stays behind.
STOPPED_BEHIND = 2.0
FOLLOWING, LAGGING, STOPPED = "following", "lagging", "stopped"


def guide_person(sim: Sim, ctx: SkillContext, person: str = "", place: str = "", timeout: float = 0.0) -> SkillResult:
    """Drive to a place with the person walking behind the robot.

    The feedback says how the person keeps up (`person_state`: following, lagging more than
    `LAG_DISTANCE` behind, stopped; `person_distance`). A person staged with a guide style
    (`pace`, `stops_after`) walks at their pace and may stop: the guide then ends with
    PERSON_LAGGING once they are more than `LAG_DISTANCE` behind (they walk on up to where
    the robot stopped), or PERSON_STOPPED once they stopped and stay `STOPPED_BEHIND`
    behind; the next guide asks them along again. Others walk as they always did."""
    timeout = timeout or DEFAULT_TIMEOUT
    with sim.lock:
        wanted = sim.arena.resolve(person) or person if person else ""
        # a lagging person still walking up behind the robot is asked along from further off
        reach = 2 * LAG_DISTANCE if wanted in sim.walkers and wanted in sim.people_motion.guide_styles else NEAR_PERSON
        name, why = _person_near(sim, wanted, reach)
        if name is None:
            return SkillResult.fail(Reason.NOT_FOUND, why, person_arrived=False, person_state="",
                                    person_distance=0.0)
        pose, why = sim.resolve_place(place)
        if pose is None:
            return _guide_result(sim, SkillResult.fail(why, f"I know no place called {place!r}"
                                                       if why == Reason.NOT_FOUND else f"{place!r} is not a place",
                                                       person_arrived=False), name, None)
        style = sim.people_motion.guide_styles.get(name)
        walker = Walker(name, follow_robot=True, keep=1.0)
        if style is not None:
            walker.speed, walker.stops_after = style.pace, style.stops_after
        sim.walkers[name] = walker
        # a person who starts further back than LAG_DISTANCE lags once they fall back further
        lag_limit = max(LAG_DISTANCE, _person_state(sim, name, None)[1] + 1.0)

    def watch(motion: BaseMotion) -> dict[str, Any]:
        state, distance = _person_state(sim, name, walker)
        if style is not None and state == STOPPED and distance > STOPPED_BEHIND:
            motion.status = "person_stopped"
        elif style is not None and state == LAGGING and distance > lag_limit:
            motion.status = "person_lagging"
        return {"person_state": state, "person_distance": distance}

    final_yaw = None if math.isnan(pose.yaw) else pose.yaw
    drive = drive_to(sim, ctx, pose.point, final_yaw, DEFAULT_TOLERANCE, timeout, exclude_people=(name,),
                     watch=watch)
    if drive.status == "done":
        # a person walking at their own pace gets the time their pace needs to come up
        wait = 10.0 if style is None else max(10.0, LAG_DISTANCE / style.pace + 2.0)
        sim.wait_until(lambda: math.dist(sim.scene.people[name].pose.point, sim.robot.base_pose()[:2]) <= 1.3
                       or walker.stopped, wait, ctx)
    with sim.lock:
        sim.walkers.pop(name, None)
        arrived = math.dist(sim.scene.people[name].pose.point, sim.robot.base_pose()[:2]) <= 1.6
        if style is not None:  # stopped once: walks on when asked again; else the guiding time counts
            style.stops_after = None if walker.stopped or style.stops_after is None else \
                max(0.0, style.stops_after - walker.walked_for)
        if drive.status == "person_lagging":
            _walk_up_behind(sim, name, walker)
    if drive.status == "done" and arrived:
        _step_out_of_the_way(sim, ctx, name)
    who = sim.arena.display(name)
    if drive.status == "done" and arrived:
        return _guide_result(sim, SkillResult.ok(f"guided {who} to {place}", person_arrived=True), name, walker)
    if drive.status == "person_stopped" or (drive.status == "done" and style is not None and walker.stopped):
        return _guide_result(sim, SkillResult.fail(Reason.PERSON_STOPPED, f"{who} stopped walking behind me",
                                                   person_arrived=False), name, walker)
    if drive.status == "person_lagging" or (drive.status == "done" and style is not None):
        return _guide_result(sim, SkillResult.fail(Reason.PERSON_LAGGING, f"{who} fell too far behind me",
                                                   person_arrived=False), name, walker)
    if drive.status == "done":
        return _guide_result(sim, SkillResult.fail(Reason.TIMEOUT, f"{who} did not keep up", person_arrived=False),
                             name, walker)
    if drive.status == "unreachable":
        result = SkillResult.fail(Reason.UNREACHABLE, f"cannot reach {place}: {drive.message}", person_arrived=arrived)
    elif drive.status == "blocked":
        result = SkillResult.fail(Reason.BLOCKED, f"stopped on the way to {place}", person_arrived=arrived)
    else:
        reason, text = _reason_of(drive.status)
        result = SkillResult.fail(reason, f"guiding {text}", person_arrived=arrived)
    return _guide_result(sim, result, name, walker)


def _person_state(sim: Sim, name: str, walker: Walker | None) -> tuple[str, float]:
    """How a guided person keeps up: following, lagging (over `LAG_DISTANCE` behind) or
    stopped, and how far from the robot they are."""
    distance = math.dist(sim.scene.people[name].pose.point, sim.robot.base_pose()[:2])
    if walker is not None and walker.stopped:
        return STOPPED, distance
    return (LAGGING if distance > LAG_DISTANCE else FOLLOWING), distance


def _guide_result(sim: Sim, result: SkillResult, name: str, walker: Walker | None) -> SkillResult:
    with sim.lock:
        state, distance = _person_state(sim, name, walker)
    result.data.update(person_state=state, person_distance=distance)
    return result


def _walk_up_behind(sim: Sim, name: str, walker: Walker) -> None:
    """A lagging person still walks: on along the robot's trail, up to a metre behind where
    the robot stopped."""
    rx, ry, _ = sim.robot.base_pose()
    trail = [p for p in walker.waypoints if math.dist(p, (rx, ry)) > walker.keep]
    if trail:
        sim.walkers[name] = Walker(name, trail, speed=walker.speed)


#: Sim seconds a guided person takes at most to step out of the way once they arrived.
STEP_ASIDE_S = 15.0


def _step_out_of_the_way(sim: Sim, ctx: SkillContext, name: str) -> None:
    """A guided person stops a metre behind the robot; where that is in everyone's way (a
    doorway, a passage the robot needs) they walk on to the nearest spot of the robot's room
    where a person plausibly stands and the ways stay open, as a person led somewhere would."""
    with sim.lock:
        here = sim.scene.people[name].pose.point
        arena = sim.arena
        if not standing.in_door_opening(arena, here) and standing.keeps_ways_open(arena, here):
            return
        room = sim.room_at(sim.robot.base_pose()[:2])
        others = [st.pose.point for n, st in sim.scene.people.items() if n != name and st.present(sim.now)]
        spots = sorted(standing.spots_at(arena, room) if room else (), key=lambda p: math.dist(p.point, here))
        spot = next((p for p in spots if all(math.dist(p.point, o) >= standing.PEOPLE_GAP for o in others)
                     and standing.keeps_ways_open(arena, p.point)), None)
        path = sim.person_path(name, spot.point) if spot is not None else None
        if spot is None or not path:
            return
        walker = Walker(name, path, final_yaw=spot.yaw)
        sim.walkers[name] = walker
    sim.wait_until(lambda: walker.done, STEP_ASIDE_S, ctx)
    with sim.lock:
        sim.walkers.pop(name, None)


def wait_for_door(sim: Sim, ctx: SkillContext, door: str = "", timeout: float = 0.0) -> SkillResult:
    """Wait until a door (the entrance by default) is open."""
    timeout = timeout or 300.0
    name = sim.arena.resolve(door) if door else sim.arena.entrance_door
    if name is None or name not in sim.scene.doors:
        return SkillResult.fail(Reason.NOT_FOUND, f"I know no door called {door!r}", opened_at=0.0)
    state = sim.scene.doors[name]
    start = sim.now
    last = [start]

    def is_open() -> bool:
        if sim.now - last[0] >= 1.0:
            last[0] = sim.now
            ctx.feedback({"waited": sim.now - start})
        return state.is_open(sim.now)

    status = sim.wait_until(is_open, timeout, ctx)
    if status == "ok":
        opened = state.opened_at if state.opened_at is not None else (state.opens_at or sim.now)
        return SkillResult.ok(f"the {sim.arena.display(name)} is open", opened_at=float(opened))
    reason, text = _reason_of(status)
    return SkillResult.fail(reason, f"waiting for the {sim.arena.display(name)}: {text}", opened_at=0.0)


def pose_of(sim: Sim) -> Pose2D:
    return sim.believed_pose()
