"""Doors from the loader's minimum width up, wherever they lie on the 0.1 m grid: the
simulator's planner finds the way through and the reach check passes them, a real
`Simulation` drives the robot through one without touching the jambs, and the loader refuses
a narrower one with a message that says why."""

from __future__ import annotations

import math
from typing import Any

import pybullet as pb
import pytest
import yaml

from sim_bridge import skills
from sim_bridge.occupancy import PLAN_MARGIN, static_grid
from sim_bridge.planner import (
    WALL_THICKNESS,
    Obstacle,
    OccupancyGrid,
    wall_direction,
    wall_segments,
)
from sim_bridge.robot import BASE_RADIUS
from sim_bridge.scene import PERSON_RADIUS
from sim_bridge.simulation import Simulation, SkillContext
from world_model.arena import Arena, ArenaError, parse_arena
from world_model.arena.validate import DOOR_SLACK
from world_model.generate.reach import examine, obstacles_in_scene
from world_model.geometry import Point, segment_distance

RADIUS = 0.3
#: The loader's minimum door width for the robot's radius.
MIN_WIDTH = round(2 * RADIUS + DOOR_SLACK, 6)
WIDTHS = sorted({MIN_WIDTH, 0.82, 0.85, 0.87, 0.9, 0.95, 1.0})
#: Ten positions of the door along its wall, a cell's width in all.
OFFSETS = [k / 100 for k in range(10)]
#: The shared wall's line: off the grid lines (the grid starts 3 m west of the rooms).
WALL_X = 4.03
#: How far the shared wall's far end leans east of its near end, per wall: square to the grid
#: either way, or slanted.
WALLS = {"north-south": (0.0, False), "east-west": (0.0, True), "slanted": (1.5, False)}


def home(wall: str, offset: float, width: float) -> dict[str, Any]:
    """Two rooms 3 m deep (west from 0 m to the shared wall, east to 8 m), the entrance in the
    west wall, a shelf at the east end; the door in the shared wall at 1.5 m + `offset` up it.
    The east-west wall is the same home with x and y swapped."""
    slant, swapped = WALLS[wall]
    top = WALL_X + slant

    def at(x: float, y: float) -> list[float]:
        return [y, x] if swapped else [x, y]

    def pose(x: float, y: float, yaw: float) -> list[float]:
        return at(x, y) + [math.pi / 2 - yaw if swapped else yaw]

    def outline(*corners: tuple[float, float]) -> list[list[float]]:
        points = [at(*c) for c in corners]
        return points[::-1] if swapped else points  # swapping x and y turns the outline round

    door_y = 1.5 + offset
    return {
        "rooms": {
            "west": {"outline": outline((0, 0), (WALL_X, 0), (top, 3), (0, 3)), "stand_pose": pose(1.0, 1.5, 0.0)},
            "east": {"outline": outline((WALL_X, 0), (8, 0), (8, 3), (top, 3)), "stand_pose": pose(6.5, 1.5, 0.0)},
        },
        "doors": {
            "front": {"between": ["west", "outside"], "center": at(0.0, 1.5), "width": 1.0, "entrance": True},
            "inner": {"between": ["west", "east"], "center": at(WALL_X + slant * door_y / 3, door_y), "width": width},
        },
        "robot": {"start": pose(-1.0, 1.5, 0.0), "entrance_door": "front", "waiting_pose": at(1.0, 2.2),
                  "radius": RADIUS},
        "operator": {"pose": at(1.0, 0.6)},
        "locations": {
            "shelf": {"room": "east", "center": at(7.7, 1.5), "size": [1.0, 0.4] if swapped else [0.4, 1.0],
                      "height": 0.8, "stand_pose": pose(6.9, 1.5, 0.0), "placement": True},
        },
        "categories": {"things": {"default_location": "shelf"}},
        "objects": {"cup": {"category": "things", "size": [0.08, 0.08, 0.1], "start": "shelf"}},
    }


def load(data: dict[str, Any]) -> Arena:
    return parse_arena(yaml.safe_dump(data), "narrow_doors.yaml")


def planning_grid(arena: Arena) -> OccupancyGrid:
    """The simulator's static grid with the present people and the operator, as it plans."""
    return static_grid(arena).with_obstacles([Obstacle.disc(str(i), pose.point, PERSON_RADIUS)
                                              for i, pose in enumerate(obstacles_in_scene(arena))])


def wall_clearance(arena: Arena, point: Point) -> float:
    """How far `point` is from the nearest wall face."""
    walls = wall_segments([r.outline for r in arena.rooms.values()], [(d.center, d.width) for d in arena.doors.values()])
    return min(segment_distance(point, a, b) for a, b in walls) - WALL_THICKNESS / 2


def along(path: list[Point], step: float = 0.01) -> list[Point]:
    """Points `step` apart along a path's legs."""
    out = [path[0]]
    for a, b in zip(path, path[1:], strict=False):
        n = max(1, math.ceil(math.dist(a, b) / step))
        out += [(a[0] + (b[0] - a[0]) * k / n, a[1] + (b[1] - a[1]) * k / n) for k in range(1, n + 1)]
    return out


@pytest.mark.parametrize("wall", list(WALLS))
@pytest.mark.parametrize("width", WIDTHS)
@pytest.mark.parametrize("offset", OFFSETS)
def test_the_planner_and_the_reach_check_pass_every_door_the_loader_accepts(wall: str, width: float,
                                                                            offset: float) -> None:
    arena = load(home(wall, offset, width))
    grid = planning_grid(arena)
    radius = arena.robot_radius + PLAN_MARGIN
    for goal in (arena.rooms["east"].stand_pose.point, arena.locations["shelf"].stand_pose.point):
        path = grid.astar(arena.robot_start.point, goal, radius)
        assert path is not None, (wall, width, offset, goal)
        # the robot (a disc of the arena's radius) touches no wall on the way, jambs included
        assert min(wall_clearance(arena, p) for p in along(path)) >= arena.robot_radius, path
    assert examine(arena).problems == []


def test_a_leg_through_the_narrowest_door_keeps_to_its_axis() -> None:
    arena = load(home("north-south", 0.07, MIN_WIDTH))
    grid = planning_grid(arena)
    radius = arena.robot_radius + PLAN_MARGIN
    x, y = arena.doors["inner"].center
    assert grid.line_free((x - 0.5, y), (x + 0.5, y), radius)
    # the same leg a few centimetres off the axis comes too near a jamb
    assert not grid.line_free((x - 0.5, y + 0.04), (x + 0.5, y + 0.04), radius)


def test_a_closed_door_or_a_person_in_the_doorway_still_shuts_the_narrowest_door() -> None:
    arena = load(home("slanted", 0.03, MIN_WIDTH))
    door = arena.doors["inner"]
    ux, uy = wall_direction([r.outline for r in arena.rooms.values()], door.center)
    panel = Obstacle.box("inner", door.center, (door.width + 0.1, WALL_THICKNESS), math.atan2(uy, ux))
    person = Obstacle.disc("someone", door.center, PERSON_RADIUS)
    radius = arena.robot_radius + PLAN_MARGIN
    goal = arena.locations["shelf"].stand_pose.point
    assert planning_grid(arena).astar(arena.robot_start.point, goal, radius) is not None
    for blocker in (panel, person):
        assert planning_grid(arena).with_obstacles([blocker]).astar(arena.robot_start.point, goal, radius) is None


@pytest.mark.parametrize(("wall", "offset"), [("north-south", 0.07), ("slanted", 0.04)])
def test_the_robot_drives_through_the_narrowest_door_off_the_grid_without_touching_it(
        wall: str, offset: float, monkeypatch: pytest.MonkeyPatch) -> None:
    arena = load(home(wall, offset, MIN_WIDTH))
    sim = Simulation(arena, profile="ideal", seed=1)
    try:
        solid = [body for body, thing in sim.scene.things.items() if thing.kind in ("wall", "furniture")]
        touched: list[tuple[Point, str]] = []
        driven: list[Point] = []
        place = sim.robot.set_base_pose

        def watched(x: float, y: float, yaw: float) -> None:
            """Every move of the base, checked for contact with pybullet's own collision test."""
            place(x, y, yaw)
            driven.append((x, y))
            for body in solid:
                if pb.getClosestPoints(sim.robot.body, body, 0.0, physicsClientId=sim.client):
                    touched.append(((x, y), sim.scene.things[body].name))

        monkeypatch.setattr(sim.robot, "set_base_pose", watched)
        result = skills.SKILLS["navigate"](sim, SkillContext(wall_cap=60.0), place="shelf", timeout=60.0)
        assert result.success, result.message
        assert touched == []
        door = arena.doors["inner"]
        ux, uy = wall_direction([r.outline for r in arena.rooms.values()], door.center)
        side = [(p[0] - door.center[0]) * -uy + (p[1] - door.center[1]) * ux for p in driven]
        assert min(side) < -0.5 and max(side) > 0.5  # from one side of the wall to the other
        # where it crosses the wall line it keeps the planner's clearance from the jambs, and on
        # the whole way the arena's robot (0.3 m, larger than the pybullet base) touches no wall
        crossing = [p for p, s in zip(driven, side, strict=True) if abs(s) < 0.01]
        assert crossing and min(wall_clearance(arena, p) for p in crossing) >= arena.robot_radius + PLAN_MARGIN - 1e-6
        assert min(wall_clearance(arena, p) for p in driven) >= arena.robot_radius > BASE_RADIUS
        assert sim.arena.room_at(sim.robot.base_pose()[:2]) == "east"
    finally:
        sim.close()


@pytest.mark.parametrize("width", [round(MIN_WIDTH - 0.01, 6), round(2 * RADIUS + 0.16, 6), 0.7])
def test_a_door_narrower_than_the_minimum_is_refused_with_the_rule(width: float) -> None:
    with pytest.raises(ArenaError) as info:
        load(home("north-south", 0.03, width))
    found = [p for p in info.value.problems if p.startswith("door 'inner', field 'width'")]
    assert len(found) == 1, info.value.problems
    assert "too narrow for the robot" in found[0] and f"needs at least {MIN_WIDTH:.2f} m" in found[0]
    assert f"its diameter + {DOOR_SLACK} m" in found[0]


def test_a_door_of_the_minimum_width_loads() -> None:
    assert load(home("north-south", 0.03, MIN_WIDTH)).doors["inner"].width == MIN_WIDTH
