"""Where a staged person stands (`world_model.standing`), what the robot's camera sees
(`world_model.camera`), and whether the people search's views (`PersonViewpoints`) see every
plausible spot within the budget: on small arenas built here (furniture against walls, in a
corner, a tall wardrobe, a sofa off the wall, a narrow hall), on leipzig_2016 and on 20
generated homes."""

from __future__ import annotations

import math
from functools import cache
from types import SimpleNamespace
from typing import Any

import pytest
import yaml

from gpsr_smach.behaviours import Behaviours
from gpsr_smach.recovery import is_free_spot
from gpsr_smach.recovery import people as search
from world_model import camera, geometry, standing
from world_model.arena import Arena, Door, Pose2D, load_arena, parse_arena
from world_model.beliefs import RobotState
from world_model.floorplan import WALL_HALF_THICKNESS, OccupancyGrid
from world_model.generate import generate
from world_model.generate.reach import (
    PERSON_RADIUS,
    obstacles_in_scene,
    occupancy_grid,
    open_doorways,
    places,
    with_person,
)
from world_model.skills import DEFAULT_ATTEMPTS

#: A two-room home: a narrow hall (2 m wide, a bench at its far end) and a den with a
#: sideboard against the north wall, a cabinet in the south-east corner, a tall wardrobe
#: against the east wall and a sofa 0.6 m off the south wall.
SMALL_HOME: dict[str, Any] = {
    "name": "small_home",
    "rooms": {
        "hall": {"outline": [[0, 0], [2, 0], [2, 4], [0, 4]], "stand_pose": [1.0, 1.0, 1.5708]},
        "den": {"outline": [[2, 0], [7, 0], [7, 4], [2, 4]], "stand_pose": [5.2, 2.0, 3.1416]},
    },
    "doors": {
        "entrance": {"between": ["hall", "outside"], "center": [0.0, 1.0], "width": 1.0, "entrance": True},
        "den_door": {"between": ["hall", "den"], "center": [2.0, 2.0], "width": 0.9},
    },
    "robot": {"start": [-1.0, 1.0, 0.0], "entrance_door": "entrance", "waiting_pose": [1.0, 2.0, 0.0]},
    "operator": {"pose": [0.45, 2.9, 0.0]},
    "locations": {
        "sideboard": {"room": "den", "center": [4.0, 3.7], "size": [1.2, 0.45], "height": 0.9,
                      "stand_pose": [4.0, 2.9, 1.5708], "placement": True, "beacon": True},
        "corner_cabinet": {"room": "den", "center": [6.65, 0.35], "size": [0.5, 0.5], "height": 0.8,
                           "stand_pose": [6.45, 1.2, -1.34], "placement": True, "beacon": True},
        "sofa": {"room": "den", "center": [3.6, 1.0], "size": [1.6, 0.8], "height": 0.45,
                 "stand_pose": [3.6, 2.0, -1.5708], "placement": False, "beacon": True},
        "wardrobe": {"room": "den", "center": [6.65, 2.7], "size": [1.0, 0.55], "height": 1.9, "yaw": 1.5708,
                     "stand_pose": [5.85, 2.7, 0.0], "placement": False, "beacon": True},
        "bench": {"room": "hall", "center": [1.75, 3.45], "size": [0.4, 0.8], "height": 0.45,
                  "stand_pose": [0.95, 3.45, 0.0], "placement": True, "beacon": True},
    },
    "objects": {},
}
GENERATED_SEEDS = range(1, 21)


def small_home() -> Arena:
    return parse_arena(yaml.safe_dump(SMALL_HOME), "small_home.yaml")


@cache
def arena_named(name: str) -> Arena:
    if name == "small_home":
        return small_home()
    if name.startswith("random_"):
        return generate(int(name.split("_")[1])).arena
    return load_arena(name)


ARENAS = ["small_home", "leipzig_2016", *(f"random_{seed}" for seed in GENERATED_SEEDS)]
#: The arenas every spot of which is checked against the rule on a grid of the test's own (a
#: whole-floor search per spot: the evaluation's ten homes; the others' spots are covered by
#: the search test below).
RULE_ARENAS = ARENAS[:12]


def searched_places(arena: Arena) -> list[str]:
    return [*arena.beacons, *arena.rooms]


# ---------------------------------------------------------------------------- the rule


@cache
def floor(name: str) -> tuple[OccupancyGrid, frozenset[tuple[int, int]]]:
    """The robot's grid of an arena with nobody staged, and the cells it reaches."""
    arena = arena_named(name)
    grid = occupancy_grid(arena, clearance=arena.robot_radius + standing.ROBOT_MARGIN,
                          people=obstacles_in_scene(arena))
    grid = open_doorways(arena, grid, standing.DOOR_MARGIN)  # doors are passed on their axis
    return grid, frozenset(grid.reachable_from(arena.robot_start.point))


def blocked_places(arena: Arena, spot: Pose2D) -> list[str]:
    """The places the robot reaches with nobody staged but not with a person at ``spot``
    (the whole grid searched again: no shortcut of the module's own)."""
    grid, before = floor(arena.name)
    body = arena.robot_radius + standing.ROBOT_MARGIN + PERSON_RADIUS
    after = with_person(grid, spot.point, body).reachable_from(arena.robot_start.point)
    targets = {**places(arena), "the robot's start": arena.robot_start}
    return [what for what, pose in targets.items() if grid.cell_of(pose.point) in before
            and grid.cell_of(pose.point) not in after]


def stops_near(arena: Arena, spot: Pose2D, what: str) -> bool:
    """Whether the robot still stops within `STOP_SHORT` of a place a person at ``spot``
    crowds (allowed only for other pieces' and rooms' stand poses, where nothing else fits)."""
    grid, _ = floor(arena.name)
    body = arena.robot_radius + standing.ROBOT_MARGIN + PERSON_RADIUS
    reached = with_person(grid, spot.point, body).reachable_from(arena.robot_start.point)
    pose = places(arena)[what]
    return any(math.dist(pose.point, (grid.origin[0] + (i + 0.5) * grid.resolution,
                                      grid.origin[1] + (j + 0.5) * grid.resolution)) <= standing.STOP_SHORT
               for i, j in reached)


def check_spot(arena: Arena, place: str, spot: Pose2D) -> None:
    own = arena.locations.get(place)
    room = arena.rooms[own.room if own is not None else place]
    where = f"{arena.name}: {place} at ({spot.x:.2f}, {spot.y:.2f})"
    assert room.contains(spot.point), f"{where}: not in {room.name}"
    assert geometry.distance_to_outline(room.outline, spot.point) >= PERSON_RADIUS + WALL_HALF_THICKNESS, \
        f"{where}: against a wall"
    for loc in arena.locations.values():
        assert geometry.distance_to_polygon(loc.footprint, spot.point) >= PERSON_RADIUS - 1e-9, \
            f"{where}: inside or touching {loc.name}"
    for door in arena.doors.values():
        a, b = doorway(arena, door)
        assert geometry.segment_distance(spot.point, a, b) >= PERSON_RADIUS + standing.DOOR_SIDE - 1e-6, \
            f"{where}: in door {door.name}"
    if own is not None:
        gap = geometry.distance_to_polygon(own.footprint, spot.point)
        boxed_in = standing.boxed_in(arena, place)
        assert gap <= (standing.FALLBACK_FROM_EDGE if boxed_in else standing.MAX_FROM_EDGE) + 1e-6, \
            f"{where}: {gap:.2f} m from it"
        if not boxed_in:
            assert gap >= standing.MIN_FROM_EDGE - 1e-6, f"{where}: pressed against it"
            # facing away from the piece: within a right angle of the way out from its nearest point
            nearest = min((geometry.segment_distance(spot.point, own.footprint[i], own.footprint[(i + 1) % 4]), i)
                          for i in range(4))
            a, b = own.footprint[nearest[1]], own.footprint[(nearest[1] + 1) % 4]
            towards = _towards_segment(spot.point, a, b)
            assert geometry.angle_difference(spot.yaw, towards) > math.pi / 2, f"{where}: faces the piece"
    cut = blocked_places(arena, spot)
    own_places = {"the waiting pose", "the robot's start"} | (
        {f"the stand pose of location '{place}'"} if own is not None else {f"the stand pose of room '{place}'"})
    assert not [c for c in cut if c in own_places], f"{where}: blocks {cut}"
    assert all(stops_near(arena, spot, c) for c in cut), f"{where}: blocks {cut}"


def doorway(arena: Arena, door: Door) -> tuple[tuple[float, float], tuple[float, float]]:
    """The gap a door leaves in its wall, as a segment on the wall line."""
    outline = next(arena.rooms[r].outline for r in door.rooms if r in arena.rooms)
    a, b = min(((outline[i], outline[(i + 1) % len(outline)]) for i in range(len(outline))),
               key=lambda e: geometry.segment_distance(door.center, e[0], e[1]))
    length = math.dist(a, b)
    ux, uy = (b[0] - a[0]) / length, (b[1] - a[1]) / length
    half = door.width / 2
    return ((door.center[0] - half * ux, door.center[1] - half * uy), (door.center[0] + half * ux, door.center[1] + half * uy))


def _towards_segment(p: tuple[float, float], a: tuple[float, float], b: tuple[float, float]) -> float:
    """The heading from ``p`` to the nearest point of the segment a-b."""
    dx, dy = b[0] - a[0], b[1] - a[1]
    t = max(0.0, min(1.0, ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / (dx * dx + dy * dy)))
    q = (a[0] + t * dx, a[1] + t * dy)
    return math.atan2(q[1] - p[1], q[0] - p[0])


@pytest.mark.parametrize("name", RULE_ARENAS)
def test_every_spot_follows_the_rule(name: str) -> None:
    arena = arena_named(name)
    without = [p for p in arena.beacons if not standing.spots_at(arena, p)]
    # a generated home may box one piece in (random_17's bench: at the far end of a long corridor)
    assert len(without) <= (1 if name.startswith("random_") else 0), f"no spot at {without}"
    for place in searched_places(arena):
        spots = standing.spots_at(arena, place)
        assert len(set(spots)) == len(spots)
        for spot in spots:
            check_spot(arena, place, spot)
        for i, spot in enumerate(spots):
            assert all(math.dist(spot.point, other.point) >= standing.SPOT_SPACING - 1e-6 for other in spots[:i])


def test_the_spots_are_deterministic() -> None:
    first, again = small_home(), small_home()
    for place in searched_places(first):
        assert standing.spots_at(first, place) == standing.spots_at(again, place)
    leipzig = load_arena("leipzig_2016")
    assert standing.spots_at(leipzig, "sink") is standing.spots_at(leipzig, "Sink")  # kept per (arena, place)
    assert standing.spots_at(leipzig, "coke") == ()


def test_furniture_against_walls_in_corners_and_in_a_narrow_hall() -> None:
    arena = arena_named("small_home")
    spots = {place: standing.spots_at(arena, place) for place in arena.beacons}
    assert all(spots.values()), spots
    # nobody behind the sofa (0.6 m off the south wall), the sideboard or the wardrobe: who
    # stands level with its back stands beside it
    assert all(p.y > 0.6 or not 2.8 < p.x < 4.4 for p in spots["sofa"])
    assert all(p.y < 3.475 or not 3.4 < p.x < 4.6 for p in spots["sideboard"])
    assert all(p.x < 6.375 or not 2.2 < p.y < 3.2 for p in spots["wardrobe"])
    # the corner cabinet: beside it on the room's side, none in its corner
    assert all(p.x < 6.4 or p.y > 0.6 for p in spots["corner_cabinet"])
    # the narrow hall: the bench's spots leave the way to the den and the waiting pose open
    for spot in spots["bench"]:
        assert not blocked_places(arena, spot)


def test_spots_at_a_piece_face_the_room_away_from_it() -> None:
    arena = load_arena("leipzig_2016")
    sink = arena.locations["sink"]
    for spot in standing.spots_at(arena, "sink"):
        assert spot.y < sink.center[1]  # in front, in the kitchen
        assert math.sin(spot.yaw) < 0.2  # not towards the wall behind the sink


# ---------------------------------------------------------------------------- the camera


def test_the_camera_sees_a_face_ahead_not_one_turned_away_hidden_far_or_too_close() -> None:
    arena = arena_named("small_home")
    robot = camera.View(Pose2D(3.6, 2.6, -math.pi / 2))  # in the den, looking south over the sofa
    assert camera.sees_face(arena, robot, Pose2D(3.6, 0.3, math.pi / 2))  # behind the low sofa
    assert not camera.sees_face(arena, robot, Pose2D(3.6, 0.3, -math.pi / 2))  # turned away
    assert not camera.sees_face(arena, robot, Pose2D(3.6, 1.9, math.pi / 2))  # 0.7 m: above the image
    tall = camera.View(Pose2D(6.65, 1.2, math.pi / 2))
    assert not camera.sees_face(arena, tall, Pose2D(6.65, 3.6, -math.pi / 2))  # behind the wardrobe
    wall = camera.View(Pose2D(1.0, 1.0, 0.0))
    assert not camera.sees_face(arena, wall, Pose2D(3.0, 1.0, math.pi))  # through the hall's wall
    leipzig = load_arena("leipzig_2016")
    corridor = camera.View(Pose2D(0.8, 3.8, 0.0))
    assert camera.sees_face(leipzig, corridor, Pose2D(4.0, 3.8, math.pi))
    assert not camera.sees_face(leipzig, corridor, Pose2D(6.5, 3.8, math.pi))  # beyond face range


def test_a_scan_sees_beside_where_the_head_points() -> None:
    arena = load_arena("leipzig_2016")
    robot = arena.waiting_pose  # in the living room, looking north
    ex, ey, _ = camera.eye(robot)
    bearing = robot.yaw + math.radians(40)  # left of the image, within the scan's second frame
    x, y = ex + 2.2 * math.cos(bearing), ey + 2.2 * math.sin(bearing)
    person = Pose2D(x, y, math.atan2(ey - y, ex - x))
    assert camera.HALF_FOV_H < math.radians(40) < camera.PEOPLE_SCAN[1] + camera.HALF_FOV_H
    assert not camera.sees_face(arena, camera.View(robot), person)
    assert camera.scan_sees_face(arena, camera.View(robot), person)
    assert camera.looking_round_sees_face(arena, Pose2D(robot.x, robot.y, robot.yaw - math.pi / 2), person)
    assert camera.scan_pans(2.5) == (2.5, camera.PAN_LIMIT, 1.75)


def test_objects_are_seen_on_their_placement_within_range() -> None:
    arena = arena_named("small_home")
    coke = (4.0, 3.7, 0.96)  # on the sideboard
    assert camera.sees_point(arena, camera.View(Pose2D(4.0, 2.9, math.pi / 2)), coke, tilt=0.5)
    assert not camera.sees_point(arena, camera.View(Pose2D(1.0, 3.7, 0.0)), coke, tilt=0.5)  # the hall's wall
    assert not camera.sees_point(arena, camera.View(Pose2D(4.0, 0.2, math.pi / 2)), coke, tilt=0.2)  # 3.5 m off


# ---------------------------------------------------------------------------- the search


def test_the_budget_is_the_behaviours() -> None:
    assert Behaviours().budget == DEFAULT_ATTEMPTS == 4
    assert Behaviours.none().budget == 1


@pytest.mark.parametrize("name", ARENAS)
def test_the_search_views_see_the_spots_within_the_budget(name: str) -> None:
    arena = arena_named(name)
    total, unseen = 0, []
    for place in searched_places(arena):
        start = search.search_start(arena, place, None)
        assert start is not None
        plan = search.plan_views(arena, place, start, DEFAULT_ATTEMPTS)
        assert len(plan) <= DEFAULT_ATTEMPTS - 1
        labels = [step.label for step in plan]
        drives = [i for i, label in enumerate(labels) if label == search.GO_TO_VIEW]
        assert all(i > j for i in drives for j, label in enumerate(labels) if label != search.GO_TO_VIEW)
        room = arena.locations[place].room if place in arena.locations else place
        for step in plan:
            if step.label == search.GO_TO_VIEW:
                assert is_free_spot(arena, step.view.pose.point, room)
                assert standing.robot_can_reach(arena, step.view.pose.point)
            else:
                assert step.view.pose == start
        looks = search.search_looks(arena, place, start, DEFAULT_ATTEMPTS)
        for spot in standing.spots_at(arena, place):
            total += 1
            if any(camera.scan_sees_face(arena, view, spot) for view in looks):
                continue
            # the arena's people hide faces: now and then no views the budget allows see every
            # spot together; such a spot must still be seen from some pose of the place's
            views = search._views(arena, place)
            assert any(camera.scan_sees_face(arena, view, spot) for view, _ in views.walks), \
                f"{arena.name}: {place}: nobody can see ({spot.x:.2f}, {spot.y:.2f})"
            unseen.append(f"{place} ({spot.x:.2f}, {spot.y:.2f}) {labels}")
    # measured: 2 of 2681 spots over leipzig_2016 and random_1-20, both in random_20
    assert len(unseen) <= max(2, total // 100), f"{arena.name}: nobody looks at {unseen}"


def test_a_smaller_budget_gets_fewer_views_and_one_attempt_none() -> None:
    arena = load_arena("leipzig_2016")
    start = search.search_start(arena, "tv_stand", None)
    assert start == arena.locations["tv_stand"].stand_pose
    assert len(search.plan_views(arena, "tv_stand", start, 2)) == 1
    assert search.plan_views(arena, "tv_stand", start, 1) == []


def stub_ctx(arena: Arena, pose: Pose2D | None) -> Any:
    world = SimpleNamespace(arena=arena, robot=RobotState(pose=pose, room=arena.room_at(pose.point) if pose else None))
    return SimpleNamespace(world=world)


def test_the_recovery_takes_the_planned_views_in_turn() -> None:
    arena = load_arena("leipzig_2016")
    stand = arena.locations["sink"].stand_pose
    recovery = search.PersonViewpoints(stub_ctx(arena, stand), True, place="sink")
    recovery.reset()
    chosen = [recovery.choose(attempt, None, None) for attempt in (2, 3, 4)]  # type: ignore[arg-type]
    assert chosen == [step.label for step in search.plan_views(arena, "sink", stand)]
    assert chosen[:2] == [search.TURN_HEAD_LEFT, search.TURN_HEAD_RIGHT]
    # a robot away from the piece plans from its stand pose; a room search from where it is
    elsewhere = search.PersonViewpoints(stub_ctx(arena, Pose2D(8.5, 5.4, 0.0)), True, place="sink")
    assert elsewhere.choose(2, None, None) == chosen[0]  # type: ignore[arg-type]
    assert search.search_start(arena, "kitchen", Pose2D(2.0, 5.0, 0.0)) == Pose2D(2.0, 5.0, 0.0)


def test_recovery_off_keeps_one_view_and_no_pose_looks_ahead() -> None:
    arena = load_arena("leipzig_2016")
    off = search.PersonViewpoints(stub_ctx(arena, arena.rooms["kitchen"].stand_pose), False, place="kitchen")
    assert off.choose(2, None, None) is None  # type: ignore[arg-type]
    lost = search.PersonViewpoints(stub_ctx(arena, None), True, place="")
    assert lost.choose(2, None, None) == search.LOOK_AHEAD  # type: ignore[arg-type]
