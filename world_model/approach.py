"""Where the robot stands to deal with a person (meet them, talk to them, hand them something):
on the arena map and the people it believes are around, no simulator, no ROS.

An approach spot is

- `APPROACH_DISTANCES` from the person (0.8 m first; `FAR_DISTANCES` only where none of those
  fits), round them at `APPROACH_TURNS` from the side the robot saw them from (their believed
  heading: people face the robot that sees them), the least turn first, of two equal turns
  the one farther from everyone else;
- free: the robot fits there (`ROBOT_FREE` off walls and furniture), its body `PEOPLE_GAP` off
  everyone else's;
- reachable: on floor the robot can drive to (the arena's grid with nobody staged, doors open,
  the robot's radius and the planning margin of `world_model.generate.reach`);
- in sight of them: no wall or furniture between its camera and their face;
- nearer them than anyone else the robot believes is around, by `NEARER_BY`: whoever stands
  nearest the robot is the one who answers when it speaks to the person it came to.

`approach_poses` gives every such spot in that order, facing the person; `approach_pose` the
first, or when none fits, the free and reachable spot nearest them against the others, or at
last the plain spot 0.8 m towards the robot's side (the simulator's planner then stops at the
nearest free space).
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Iterator

from world_model import camera, geometry, standing
from world_model.arena import Arena, Pose2D
from world_model.floorplan import OccupancyGrid
from world_model.generate.reach import PERSON_RADIUS, PLAN_MARGIN, occupancy_grid, open_doorways
from world_model.geometry import Point
from world_model.memo import per_arena

#: How far from the person the robot stands (centre to centre), in order of preference: near
#: enough to talk and see their face, far enough for its body and theirs...
APPROACH_DISTANCES = (0.8, 0.6, 1.0, 1.2)
#: ... and, only where none of those is free (a person between a table and the walls), this
#: far: across the table, still within hearing and face range.
FAR_DISTANCES = (1.4, 1.6, 1.8)
#: Turns (from the side the robot saw the person from) of the spots tried round them.
APPROACH_TURNS = tuple(math.radians(a) for a in (0, 30, -30, 60, -60, 90, -90, 120, -120, 150, -150, 180))
#: The robot stands at least this much nearer the person it approaches than anyone else.
NEARER_BY = 0.3
#: Gap between the robot's body and anyone else's where it stops.
PEOPLE_GAP = 0.05
#: People farther than this from the person approached are no one the robot could talk to by
#: mistake there.
AROUND = 3.0
#: Clearance over its radius the robot keeps from walls and furniture where it stops: the
#: simulator's planning margin and what its grid's cells take off (where its planner still
#: finds the spot free, not the nearest free space beside it).
ROBOT_FREE = 0.1


def _reached(arena: Arena) -> tuple[OccupancyGrid, set[tuple[int, int]]]:
    """The arena's grid for the robot with nobody staged (doors open) and its cells reachable
    from the robot's start."""
    def build() -> tuple[OccupancyGrid, set[tuple[int, int]]]:
        grid = occupancy_grid(arena, clearance=arena.robot_radius + PLAN_MARGIN)
        grid = open_doorways(arena, grid, standing.DOOR_MARGIN)
        return grid, grid.reachable_from(arena.robot_start.point)
    return per_arena(arena, "approach.reach", build)


def reachable(arena: Arena, point: Point) -> bool:
    """Whether the robot can drive to ``point`` with nobody in its way (doors open)."""
    grid, reached = _reached(arena)
    return grid.cell_of(point) in reached


def spot_is_free(arena: Arena, point: Point, people: Iterable[Point] = ()) -> bool:
    """Whether the robot can stand at ``point``: in a room, off its walls and the furniture
    (`ROBOT_FREE` over its radius), its body `PEOPLE_GAP` off each of ``people``."""
    room = arena.room_at(point)
    if room is None:
        return False
    clear = arena.robot_radius + ROBOT_FREE
    if geometry.distance_to_outline(arena.rooms[room].outline, point) < clear:
        return False
    if any(geometry.distance_to_polygon(loc.footprint, point) < clear for loc in arena.locations.values()):
        return False
    body = arena.robot_radius + PERSON_RADIUS + PEOPLE_GAP
    return all(math.dist(point, p) >= body for p in people)


def _facing(point: Point, person: Pose2D) -> Pose2D:
    return Pose2D(point[0], point[1], math.atan2(person.y - point[1], person.x - point[0]))


def _candidates(person: Pose2D) -> Iterator[tuple[float, float, Point]]:
    for turn in APPROACH_TURNS:
        for distance in APPROACH_DISTANCES + FAR_DISTANCES:
            a = person.yaw + turn
            yield turn, distance, (person.x + distance * math.cos(a), person.y + distance * math.sin(a))


def _in_sight(arena: Arena, point: Point, person: Pose2D) -> bool:
    eye = camera.eye(_facing(point, person))
    return camera.clear_line(arena, eye, (person.x, person.y, camera.FACE_HEIGHT["standing"]))


def _margin(point: Point, person: Pose2D, others: list[Point]) -> float:
    """How much nearer ``point`` is to the person than to the nearest of ``others``."""
    here = math.dist(point, person.point)
    return min((math.dist(point, o) for o in others), default=math.inf) - here


def _around(person: Pose2D, others: Iterable[Point]) -> list[Point]:
    return [o for o in others if 1e-6 < math.dist(o, person.point) <= AROUND]


def _free_spots(arena: Arena, person: Pose2D, others: list[Point]) -> list[tuple[float, float, Point]]:
    """The free, reachable candidates in sight of the person, in the order of preference:
    `APPROACH_DISTANCES` before `FAR_DISTANCES`; the least turn, then distance in that order,
    then (of the two sides of one turn) the one farther from the others."""
    spots = [(turn, distance, point) for turn, distance, point in _candidates(person)
             if spot_is_free(arena, point, others) and reachable(arena, point) and _in_sight(arena, point, person)]
    order = {d: i for i, d in enumerate(APPROACH_DISTANCES + FAR_DISTANCES)}
    spots.sort(key=lambda s: (s[1] in FAR_DISTANCES, round(abs(s[0]), 6), order[s[1]], -_margin(s[2], person, others)))
    return spots


def approach_poses(arena: Arena, person: Pose2D, others: Iterable[Point] = ()) -> list[Pose2D]:
    """Every approach spot for a person at ``person`` (its heading: the side the robot saw
    them from) with ``others`` (where anyone else the robot believes is around stands), in the
    order of preference, each facing the person: see the module's rule."""
    near = _around(person, others)
    return [_facing(point, person) for _turn, _distance, point in _free_spots(arena, person, near)
            if _margin(point, person, near) >= NEARER_BY]


def approach_pose(arena: Arena, person: Pose2D, others: Iterable[Point] = ()) -> Pose2D:
    """The first of `approach_poses` within `APPROACH_DISTANCES`; when none fits, the free and
    reachable one of those nearest the person against the others; when none is free (only far
    spots are), the spot 0.8 m from them towards the side the robot saw them from, facing
    them."""
    near = _around(person, others)
    spots = _free_spots(arena, person, near)
    for _turn, distance, point in spots:
        if distance in FAR_DISTANCES:
            # only spots across a table fit: first the spot 0.8 m from them, where the drive
            # stops at the free floor nearest it, within reach of a handover (from 1.6 m across
            # the kitchen table the arm could not hand Anna the chips); the far spots are the
            # later attempts' (`approach_poses`)
            break
        if _margin(point, person, near) >= NEARER_BY:
            return _facing(point, person)
    near_spots = [sp for sp in spots if sp[1] not in FAR_DISTANCES]
    if near_spots:
        best = max(near_spots, key=lambda sp: _margin(sp[2], person, near))
        return _facing(best[2], person)
    d = APPROACH_DISTANCES[0]
    return Pose2D(person.x + d * math.cos(person.yaw), person.y + d * math.sin(person.yaw), person.yaw + math.pi)
