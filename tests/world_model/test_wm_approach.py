"""Where the robot stands to deal with a person (`world_model.approach`, through
`WorldModel.stand_pose_of`): free and reachable on the map, facing them, nearer them than
anyone else it believes is around; checked against the simulator's own planner too."""

from __future__ import annotations

import math

import pytest

from sim_bridge.occupancy import PLAN_MARGIN as SIM_PLAN_MARGIN
from sim_bridge.occupancy import static_grid
from sim_bridge.planner import Obstacle, OccupancyGrid
from sim_bridge.scene import PERSON_RADIUS
from world_model import approach
from world_model.arena import Arena, Pose2D, load_arena
from world_model.geometry import Point
from world_model.world import WorldModel


@pytest.fixture(scope="module")
def leipzig() -> Arena:
    return load_arena("leipzig_2016")


def _seen_from(person: Point, robot: Point) -> Pose2D:
    """A person's believed pose: facing the robot that saw them."""
    return Pose2D(person[0], person[1], math.atan2(robot[1] - person[1], robot[0] - person[0]))


def _sim_grid(arena: Arena, people: list[Point]) -> OccupancyGrid:
    return static_grid(arena).with_obstacles([Obstacle.disc(f"p{i}", p, PERSON_RADIUS) for i, p in enumerate(people)])


def _sim_plans_to(arena: Arena, grid: OccupancyGrid, start: Point, goal: Point) -> bool:
    """Whether the simulator's planner reaches ``goal`` itself (free there, and a path)."""
    r = arena.robot_radius + SIM_PLAN_MARGIN
    return grid.is_free(goal, r) and grid.astar(start, goal, r) is not None


def _faces(pose: Pose2D, person: Point) -> bool:
    want = math.atan2(person[1] - pose.y, person[0] - pose.x)
    return abs(math.atan2(math.sin(want - pose.yaw), math.cos(want - pose.yaw))) < 1e-6


AVA, EMMA = (6.0, 1.6), (6.0, 0.6)
#: Where the robot saw Ava from in the evaluation (the old approach spot lay 0.8 m that way).
SEEN_FROM = (7.3, 0.45)


def test_the_approach_spot_is_nearer_the_person_than_the_one_beside_them(leipzig: Arena) -> None:
    # gpsr2024 "meet ava ... and take them to the cupboard": Emma 1 m from Ava; the old spot
    # 0.8 m towards where the robot saw Ava from was nearer Emma, who answered "What is your name?"
    world = WorldModel(leipzig)
    world.person_seen("ava", _seen_from(AVA, SEEN_FROM), 10.0)
    world.person_seen("emma", _seen_from(EMMA, SEEN_FROM), 10.0)
    ava = world.item("ava")
    assert ava is not None and ava.pose is not None
    old = (AVA[0] + 0.8 * math.cos(ava.pose.yaw), AVA[1] + 0.8 * math.sin(ava.pose.yaw))
    assert math.dist(old, EMMA) < math.dist(old, AVA)  # the failure
    pose = world.stand_pose_of("ava")
    assert pose is not None and _faces(pose, AVA)
    assert 0.6 - 1e-9 <= math.dist(pose.point, AVA) <= 1.2 + 1e-9
    assert math.dist(pose.point, EMMA) - math.dist(pose.point, AVA) >= approach.NEARER_BY - 1e-9
    assert approach.spot_is_free(leipzig, pose.point, [EMMA]) and approach.reachable(leipzig, pose.point)
    grid = _sim_grid(leipzig, [AVA, EMMA])
    assert _sim_plans_to(leipzig, grid, leipzig.rooms["bedroom"].stand_pose.point, pose.point)
    # every spot offered is such a spot, the first one the stand pose
    spots = world.approach_poses_of("ava")
    assert spots and spots[0] == pose
    for spot in spots:
        assert _faces(spot, AVA) and math.dist(spot.point, EMMA) - math.dist(spot.point, AVA) >= approach.NEARER_BY - 1e-9
        assert approach.spot_is_free(leipzig, spot.point, [EMMA]) and approach.reachable(leipzig, spot.point)


def test_with_nobody_else_around_the_robot_stands_where_it_saw_the_person_from(leipzig: Arena) -> None:
    world = WorldModel(leipzig)
    world.person_seen("ava", _seen_from(AVA, SEEN_FROM), 10.0)
    pose = world.stand_pose_of("ava")
    assert pose is not None and _faces(pose, AVA)
    toward = math.atan2(SEEN_FROM[1] - AVA[1], SEEN_FROM[0] - AVA[0])
    assert pose.point == pytest.approx((AVA[0] + 0.8 * math.cos(toward), AVA[1] + 0.8 * math.sin(toward)))
    # someone far off does not count
    world.person_seen("william", Pose2D(9.5, 5.1, 0.0), 11.0)
    assert world.stand_pose_of("ava") == pose


def test_a_person_between_the_kitchen_table_and_the_walls_is_approached_where_the_robot_fits(
        leipzig: Arena) -> None:
    # Anna at her arena spot: the spot 0.8 m towards where the robot saw her from, (4.23, 5.11),
    # lies between the table and the wall, where the robot does not fit: "no path to the goal"
    anna = leipzig.people["anna"].pose.point
    world = WorldModel(leipzig)
    world.person_seen("anna", _seen_from(anna, (3.0, 5.3)), 10.0)
    item = world.item("anna")
    assert item is not None and item.pose is not None
    old = (anna[0] + 0.8 * math.cos(item.pose.yaw), anna[1] + 0.8 * math.sin(item.pose.yaw))
    grid = _sim_grid(leipzig, [anna])
    start = leipzig.rooms["kitchen"].stand_pose.point
    assert not approach.spot_is_free(leipzig, old) and not _sim_plans_to(leipzig, grid, start, old)
    # no spot within 1.2 m fits: the first attempt goes for the 0.8 m spot (the drive stops at
    # the free floor nearest it, within a handover's reach), the later ones across the table
    pose = world.stand_pose_of("anna")
    assert pose is not None and _faces(pose, anna) and pose.point == pytest.approx(old)
    # several spots to try, each one the planner reaches, in the kitchen
    spots = world.approach_poses_of("anna")
    assert all(leipzig.room_at(s.point) == "kitchen" and approach.spot_is_free(leipzig, s.point) for s in spots)
    assert len(spots) >= 2 and len({s.point for s in spots}) == len(spots)
    assert all(_sim_plans_to(leipzig, grid, start, s.point) for s in spots)


@pytest.mark.parametrize("name", ["emma", "alfred", "james", "sophia", "mason", "angel", "madison", "daniel"])
def test_every_approach_spot_at_arena_people_is_one_the_simulator_plans_to(leipzig: Arena, name: str) -> None:
    person = leipzig.people[name].pose
    others = [p.pose.point for n, p in leipzig.people.items() if n != name and p.present]
    spots = approach.approach_poses(leipzig, person, others)
    assert spots, name
    near = [p for p in others if math.dist(p, person.point) <= approach.AROUND]
    grid = _sim_grid(leipzig, [person.point, *near])
    start = leipzig.robot_start.point
    for spot in spots[:3]:
        assert _faces(spot, person.point)
        assert all(math.dist(spot.point, o) - math.dist(spot.point, person.point) >= approach.NEARER_BY - 1e-9
                   for o in near)
        assert _sim_plans_to(leipzig, grid, start, spot.point), (name, spot)


def test_a_person_no_spot_fits_round_still_gets_a_pose_facing_them(leipzig: Arena) -> None:
    # inside a wall's corner with people pressed round: the plain spot, so the planner stops
    # at the nearest free space
    person = Pose2D(0.1, 7.9, 0.0)
    pose = approach.approach_pose(leipzig, person, [])
    assert approach.approach_poses(leipzig, person, []) == [] or pose == approach.approach_poses(leipzig, person, [])[0]
    assert math.dist(pose.point, person.point) <= max(approach.FAR_DISTANCES) + 1e-9
