"""People the robot can describe: find_people searches by the looks judged from the pixels,
describe_person says them, learn_person makes a face known, count_objects and count_people
count what several views show once, and attribute faults drop one attribute for an attempt.
The simulation and its skills run in the test's own thread, without ROS."""

from __future__ import annotations

from collections.abc import Iterator
from typing import Any

import pytest

from sim_bridge import perception, skills
from sim_bridge.scenario import Staging
from sim_bridge.simulation import Simulation, SkillContext
from world_model.arena import load_arena


def run(sim: Simulation, skill: str, **kw: Any) -> Any:
    return skills.SKILLS[skill](sim, SkillContext(), **kw)


@pytest.fixture(scope="module")
def harbour() -> Iterator[Simulation]:
    sim = Simulation(load_arena("harbour_flat"), profile="ideal", seed=1)
    yield sim
    sim.close()


@pytest.fixture(scope="module")
def leipzig() -> Iterator[Simulation]:
    sim = Simulation(load_arena("leipzig_2016"), profile="ideal", seed=1)
    yield sim
    sim.close()


def face_oskar(sim: Simulation, looks: str = "", faults: dict[str, Any] | None = None) -> None:
    """The robot at the navigation console, its head on Oskar (sitting, raising his right arm,
    blue sweater, unless `looks` stages him otherwise)."""
    oskar = sim.arena.people["oskar"]
    assert sim.stage(Staging(robot="navigation_console", people={"oskar": f"{oskar.room}{looks}"}),
                     faults=faults, clear_faults=True) == []
    sim.step(2.0)   # the gangway opens at 1 s
    o = sim.scene.people["oskar"].pose
    assert run(sim, "look", use_target=True, target_x=o.x, target_y=o.y, target_z=1.1).success


def oskar_seen(result: Any) -> dict[str, Any]:
    near = sorted(result.data["detections"], key=lambda d: d["pixel_count"], reverse=True)
    return near[0]


@pytest.mark.parametrize(("attribute", "right", "wrong"), [
    ("posture", "sitting", "lying"), ("gesture", "raising_right_arm", "raising_left_arm"),
    ("colour", "blue", "red"), ("garment", "sweater", "jacket")])
def test_find_people_by_each_attribute(harbour: Simulation, attribute: str, right: str, wrong: str) -> None:
    face_oskar(harbour)
    found = run(harbour, "find_people", **{attribute: right})
    assert found.success, found.message
    d = oskar_seen(found)
    assert (d["name"], d["posture"], d["gesture"], d["colour"], d["garment"], d["from_front"]) == (
        "oskar", "sitting", "raising right arm", "blue", "sweater", True)
    assert run(harbour, "find_people", **{attribute: wrong}).reason == "NOT_FOUND"


def test_find_people_judges_a_staged_look_and_tells_waving(harbour: Simulation) -> None:
    face_oskar(harbour, ";posture=standing;gesture=waving;clothes=red jacket")
    found = run(harbour, "find_people", gesture="waving", colour="red", garment="jacket", posture="standing")
    assert found.success, found.message
    assert oskar_seen(found)["gesture"] == "waving"
    assert run(harbour, "find_people", gesture="raising_right_arm").reason == "NOT_FOUND"
    assert run(harbour, "find_people", posture="flying").reason == "INVALID_GOAL"


def test_describe_person_says_what_the_camera_sees(harbour: Simulation) -> None:
    face_oskar(harbour)
    feedback: list[dict[str, Any]] = []
    o = harbour.scene.people["oskar"].pose
    said = skills.SKILLS["describe_person"](harbour, SkillContext(feedback=feedback.append), use_point=True,
                                            x=o.x, y=o.y)
    assert said.success, said.message
    assert said.message.lower() == "oskar, sitting, raising their right arm, wearing a blue sweater"
    assert said.data["person"]["garment"] == "sweater"
    assert feedback[-1]["frames_rendered"] >= 2
    assert run(harbour, "describe_person", use_point=True, x=o.x + 3.0, y=o.y + 3.0).reason == "NOT_FOUND"
    assert run(harbour, "look", pan=2.6, tilt=-0.5).success   # at the ceiling: nobody in view
    assert run(harbour, "describe_person").reason == "NOT_FOUND"


def test_learn_person_makes_an_unknown_face_known(harbour: Simulation) -> None:
    face_oskar(harbour, ";known=false")
    seen = run(harbour, "find_people")
    assert oskar_seen(seen)["name"] == "" and oskar_seen(seen)["face_visible"]
    assert run(harbour, "find_people", name="oskar").reason == "NOT_FOUND"
    o = harbour.scene.people["oskar"].pose
    assert run(harbour, "look", use_target=True, target_x=o.x, target_y=o.y, target_z=1.1).success
    assert run(harbour, "describe_person").message.startswith("a person, sitting")
    learnt = run(harbour, "learn_person", name="oskar")
    assert learnt.success and learnt.data["person"]["name"] == "oskar", learnt.message
    assert run(harbour, "find_people", name="oskar").success
    assert run(harbour, "learn_person", name="skipper").success   # another name: the face is his now
    assert run(harbour, "find_people", name="skipper").success
    assert run(harbour, "find_people", name="oskar").reason == "NOT_FOUND"
    harbour.reset()
    assert harbour.faces.name_of("oskar") == "oskar"   # a reset goes back to the arena's faces


def test_learn_person_needs_a_face(harbour: Simulation) -> None:
    face_oskar(harbour)
    assert run(harbour, "learn_person").reason == "INVALID_GOAL"
    assert harbour.stage(Staging(reset=False, people={"oskar": "absent", "marta": "absent"})) == []
    assert run(harbour, "learn_person", name="oskar").reason == "NOT_FOUND"


def test_attribute_faults_drop_one_attribute_per_attempt(harbour: Simulation) -> None:
    face_oskar(harbour, faults={"fail_attempts": {"gesture_recognition": [1], "clothes_recognition": [2],
                                                  "posture_recognition": [3]}})
    first = run(harbour, "find_people", gesture="raising_right_arm")
    assert first.reason == "NOT_FOUND"
    d = oskar_seen(first)
    assert (d["gesture"], d["colour"], d["garment"], d["posture"]) == ("", "blue", "sweater", "sitting")
    second = run(harbour, "find_people", gesture="raising_right_arm")
    assert second.success and (oskar_seen(second)["colour"], oskar_seen(second)["garment"]) == ("", "")
    assert run(harbour, "find_people", colour="blue").success   # the clothes miss was for one attempt
    assert oskar_seen(run(harbour, "find_people")).get("posture") == "sitting"


def test_a_face_recognition_miss_still_finds_by_looks(harbour: Simulation) -> None:
    face_oskar(harbour, faults={"fail_attempts": {"face_recognition": [1, 2]}})
    assert run(harbour, "find_people").reason == "NOT_FOUND"   # "anybody" needs a face
    by_looks = run(harbour, "find_people", posture="sitting")
    assert by_looks.success and oskar_seen(by_looks)["name"] == ""
    assert run(harbour, "find_people", name="oskar").success


def test_count_objects_counts_each_object_once_over_the_views(leipzig: Simulation) -> None:
    objs = ["chips", "pretzels", "soup", "coke", "beer", "tea"]
    assert leipzig.stage(Staging(robot="desk", objects={o: "desk" for o in objs})) == []
    frames: list[perception.Frame] = []
    leipzig.on_frame.append(frames.append)
    try:
        counted = run(leipzig, "count_objects", placement="desk")
    finally:
        leipzig.on_frame.remove(frames.append)
    assert counted.success and counted.data["count"] == len(objs), counted.message
    assert sorted(d["name"] for d in counted.data["detections"]) == sorted(objs)
    per_view = [{s.name for s in perception.analyse(f, leipzig.scene, leipzig.now) if s.kind == "object"}
                for f in frames]
    assert len(per_view) >= 2
    seen_in = {o: sum(o in v for v in per_view) for o in objs}
    assert 1 in seen_in.values(), seen_in   # one view misses what another shows
    assert any(n >= 2 for n in seen_in.values()), seen_in   # and what two show counts once
    drinks = run(leipzig, "count_objects", placement="desk", category="drinks")
    assert drinks.data["count"] == 3
    assert run(leipzig, "count_objects", placement="desk", category="snacks").data["count"] == 2
    empty = run(leipzig, "count_objects", placement="desk", category="toiletries")
    assert empty.success and empty.data["count"] == 0
    assert run(leipzig, "count_objects", placement="moon").reason == "NOT_FOUND"
    assert run(leipzig, "count_objects").reason == "INVALID_GOAL"
    assert run(leipzig, "count_objects", placement="desk", category="weapons").reason == "NOT_FOUND"


def test_count_people_by_attribute(leipzig: Simulation) -> None:
    people = {"daniel": "living_room", "isabella": "living_room", "madison": "living_room"}
    assert leipzig.stage(Staging(robot="living_room", people=people)) == []
    there = [e for e in leipzig.ground_truth() if e["kind"] in ("person", "operator") and e["room"] == "living_room"]
    assert len(there) >= len(people)   # and whoever the arena has there (noah, the operator)
    everyone = run(leipzig, "count_people", room="living_room")
    assert everyone.success, everyone.message
    assert everyone.data["count"] == len(there), (everyone.data["detections"], there)
    names = sorted(d["name"] for d in everyone.data["detections"] if d["name"])
    assert len(names) == len(set(names))   # nobody counted twice

    # the people in clear view: Daniel sits, Isabella wears a blue coat, Madison points left
    assert run(leipzig, "count_people", room="living_room", posture="sitting").data["count"] == 1
    assert run(leipzig, "count_people", room="living_room", colour="blue", garment="coat").data["count"] == 1
    pointing = run(leipzig, "count_people", room="living_room", gesture="pointing_left")
    assert pointing.data["count"] == 1 and pointing.data["detections"][0]["name"] == "madison"
    assert run(leipzig, "count_people", room="living_room", posture="lying").data["count"] == 0
    assert run(leipzig, "count_people", room="kitchen").data["count"] == 0
    assert run(leipzig, "count_people", room="attic").reason == "NOT_FOUND"


def test_a_person_staged_after_met_walks_there_once_met(harbour: Simulation) -> None:
    """"Meet Oskar at the console, then find him in another room": once the robot learnt his
    face he walks to the room the staging named (``after_met``), and only then."""
    other = next(r for r in sorted(harbour.arena.rooms) if r != harbour.arena.people["oskar"].room)
    face_oskar(harbour, f";known=false;posture=standing;after_met={other}")
    harbour.step(3.0)
    assert harbour.room_at(harbour.scene.people["oskar"].pose.point) != other   # not before
    o = harbour.scene.people["oskar"].pose
    assert run(harbour, "look", use_target=True, target_x=o.x, target_y=o.y, target_z=1.5).success
    assert run(harbour, "learn_person", name="oskar").success
    for _ in range(120):   # he walks (bounded: 60 sim seconds)
        if harbour.room_at(harbour.scene.people["oskar"].pose.point) == other and "oskar" not in harbour.walkers:
            break
        harbour.step(0.5)
    assert harbour.room_at(harbour.scene.people["oskar"].pose.point) == other
    bad = harbour.stage(Staging(reset=False, people={"oskar": f"{other};after_met=nowhere"}))
    assert bad and "after_met" in bad[0]
