"""A person staged at a beacon stands where `world_model.standing` says (`person_spot`), and
the simulator's `find_people` finds them from the views the people search chooses
(`gpsr_smach.recovery.people`), no later than the camera model (`world_model.camera`) says
it would; and that camera model is the simulated robot's. The simulation and its skills
run in the test's own thread, without ROS."""

from __future__ import annotations

import math
from collections.abc import Iterator
from typing import Any

import pytest

from gpsr_smach.recovery import people as search
from sim_bridge import perception, skills
from sim_bridge.robot import HEAD_PAN, PAN_LIMITS
from sim_bridge.scenario import Staging
from sim_bridge.simulation import Simulation, SkillContext
from sim_bridge.skills import sensing
from world_model import camera, standing
from world_model.arena import Arena, Pose2D, load_arena
from world_model.generate import generate

#: Two generated homes besides leipzig_2016, every beacon of each searched once.
HOMES = (3, 5)


def run(sim: Simulation, skill: str, **kw: Any) -> Any:
    return skills.SKILLS[skill](sim, SkillContext(), **kw)


@pytest.fixture(scope="module")
def leipzig() -> Iterator[Simulation]:
    sim = Simulation(load_arena("leipzig_2016"), profile="ideal", seed=1)
    yield sim
    sim.close()


@pytest.fixture(scope="module", params=HOMES, ids=[f"random_{seed}" for seed in HOMES])
def home(request: pytest.FixtureRequest) -> Iterator[Simulation]:
    sim = Simulation(generate(request.param).arena, profile="ideal", seed=1)
    yield sim
    sim.close()


def search_for(sim: Simulation, person: str, place: str, budget: int = search.DEFAULT_ATTEMPTS
               ) -> tuple[int | None, int | None]:
    """Search ``place`` for ``person`` as the executor does (drive to the place, look ahead,
    then the planned views in turn): the look that found them and the first look the camera
    model says shows their face (None: none did, none does)."""
    arena = sim.arena
    start = search.search_start(arena, place, None)
    assert start is not None
    plan = search.plan_views(arena, place, start, budget)
    looks = search.search_looks(arena, place, start, budget)
    spot = sim.scene.people[person].pose
    predicted = next((i for i, view in enumerate(looks) if camera.scan_sees_face(arena, view, spot)), None)
    for i, view in enumerate(looks):
        if i == 0:
            assert run(sim, "navigate", place=place).success
        elif plan[i - 1].label == search.GO_TO_VIEW:
            run(sim, "navigate", x=view.pose.x, y=view.pose.y, yaw=view.pose.yaw, use_yaw=True)
        run(sim, "look", pan=view.pan, tilt=camera.PEOPLE_TILT)
        if run(sim, "find_people", name=person).success:
            return i, predicted
    return None, predicted


def stage_and_search(sim: Simulation, person: str, place: str, at: str | None = None,
                     budget: int = search.DEFAULT_ATTEMPTS) -> None:
    problems = sim.stage(Staging(robot="waiting_pose", people={person: at or place}))
    assert not problems
    # the search plans its views for a standing face at a beacon's spots: a person lying (the
    # body lies with the head 0.45 m up, `sim_bridge.bodies`) stands up for this test
    if sim.scene.people[person].posture == "lying":
        sim.scene.set_person_looks(person, posture="standing")
    spot = sim.scene.people[person].pose
    found, predicted = search_for(sim, person, place, budget)
    where = f"{sim.arena.name}: {person} at {place} ({spot.x:.2f}, {spot.y:.2f}, {spot.yaw:.2f})"
    assert predicted is not None, f"{where}: no planned view shows them"
    assert found is not None and found <= predicted, f"{where}: found at look {found}, expected by {predicted}"


def a_stranger(arena: Arena, place: str) -> str:
    """A person of the arena whose own room is not the place's."""
    room = arena.room_of(place)
    return next(name for name, p in arena.people.items() if p.room != room)


# ---------------------------------------------------------------------------- the model


def test_the_camera_model_is_the_simulated_robots(leipzig: Simulation) -> None:
    assert (perception.FOV_DEG, perception.WIDTH, perception.HEIGHT) == (camera.FOV_DEG, camera.WIDTH, camera.HEIGHT)
    assert (perception.OBJECT_RANGE, perception.FACE_RANGE) == (camera.OBJECT_RANGE, camera.FACE_RANGE)
    assert sensing.PEOPLE_SCAN is camera.PEOPLE_SCAN
    assert PAN_LIMITS == (-camera.PAN_LIMIT, camera.PAN_LIMIT)
    robot = leipzig.robot
    assert robot.head_height() == pytest.approx(camera.CAMERA_HEIGHT)
    pose = Pose2D(2.0, 5.0, 0.7)
    robot.set_base_pose(pose.x, pose.y, pose.yaw)
    for pan in (0.0, 1.2):
        robot.set_joint(HEAD_PAN, pan)
        eye, _, _ = robot.camera_pose()
        assert math.dist(eye, camera.eye(pose)) < 1e-3
    robot.set_joint(HEAD_PAN, 0.0)
    people = leipzig.scene.people
    standing_person = next(p for p in people.values() if p.posture == "standing")
    sitting_person = next(p for p in people.values() if p.posture == "sitting")
    assert standing_person.head_point()[2] == pytest.approx(camera.FACE_HEIGHT["standing"])
    assert sitting_person.head_point()[2] == pytest.approx(camera.FACE_HEIGHT["sitting"])


def test_a_staged_person_stands_at_a_plausible_spot_by_person_and_place(leipzig: Simulation) -> None:
    arena = leipzig.arena
    for beacon in arena.beacons:
        spots = standing.spots_at(arena, beacon)
        chosen = {name: leipzig.person_spot(name, beacon) for name in arena.people}
        assert all(pose in spots for pose in chosen.values()), beacon
        assert chosen == {name: leipzig.person_spot(name, beacon) for name in arena.people}  # the same every time
        if len(spots) > 1:
            assert len(set(chosen.values())) > 1, f"everyone at the same spot of {beacon}"
    anna = arena.people["anna"]
    assert leipzig.person_spot("anna", anna.room) == anna.pose  # their own spot in their own room
    assert leipzig.person_spot("emma", "kitchen") in standing.spots_at(arena, "kitchen")


# ---------------------------------------------------------------------------- the search


@pytest.mark.parametrize("beacon", sorted(load_arena("leipzig_2016").beacons))
def test_a_person_staged_at_a_leipzig_beacon_is_found(leipzig: Simulation, beacon: str) -> None:
    stage_and_search(leipzig, a_stranger(leipzig.arena, beacon), beacon)


@pytest.mark.parametrize("beacon", sorted(load_arena("leipzig_2016").beacons))
def test_a_person_at_a_beacon_is_found_by_a_search_of_its_room(leipzig: Simulation, beacon: str) -> None:
    """Category III "find Mason in the corridor" when he is at the cabinet: a room's search
    covers the spots at its beacons, with one more attempt per beacon."""
    room = leipzig.arena.locations[beacon].room
    stage_and_search(leipzig, a_stranger(leipzig.arena, beacon), room, at=beacon,
                     budget=search.search_budget(leipzig.arena, room))


@pytest.mark.parametrize("beacon", ["sink", "tv_stand"])
def test_every_spot_at_the_sink_and_the_tv_stand_is_searched(leipzig: Simulation, beacon: str) -> None:
    person = a_stranger(leipzig.arena, beacon)
    for spot in standing.spots_at(leipzig.arena, beacon):
        stage_and_search(leipzig, person, beacon, at=f"{spot.x},{spot.y},{spot.yaw}")


def test_a_person_staged_at_each_beacon_of_a_generated_home_is_found(home: Simulation) -> None:
    for beacon in sorted(home.arena.beacons):
        if standing.spots_at(home.arena, beacon):
            stage_and_search(home, a_stranger(home.arena, beacon), beacon)
