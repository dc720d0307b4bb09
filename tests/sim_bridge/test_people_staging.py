"""Staging people: the scenario mapping and the Stage service's strings read by one parser
(`sim_bridge.person_staging`), bad values named by key; a staged look shows in the scene and
a reset undoes it; a guided person at their own pace lags or stops (PERSON_LAGGING,
PERSON_STOPPED) and walks along again when asked. In-process, without ROS."""

from __future__ import annotations

import math
from collections.abc import Iterator
from typing import Any

import pytest

from sim_bridge import skills
from sim_bridge.person_staging import (
    PersonStaging,
    PersonStagingError,
    format_item,
    parse_item,
    parse_person,
)
from sim_bridge.scenario import ScenarioError, Staging, parse_scenario
from sim_bridge.simulation import Simulation, SkillContext
from sim_bridge.staging import arms_clear
from world_model import standing
from world_model.arena import load_arena
from world_model.attributes import Clothes, Colour, Garment, Gesture, Posture

FULL = "anna=kitchen;posture=lying;gesture=waving;clothes=red jacket;known=false;pace=0.5;stops_after=4"


def test_a_stage_string_and_a_scenario_mapping_read_the_same() -> None:
    name, entry = parse_item(FULL)
    assert name == "anna"
    assert entry == PersonStaging("kitchen", Posture.LYING, Gesture.WAVING, Clothes(Colour.RED, Garment.JACKET),
                                  False, 0.5, 4.0)
    mapping = {"at": "kitchen", "posture": "lying", "gesture": "waving", "clothes": {"colour": "red", "garment": "jacket"},
               "known": False, "pace": 0.5, "stops_after": 4}
    assert parse_person(mapping, "people.anna") == entry
    assert parse_item(format_item(name, entry)) == (name, entry)
    assert parse_person("kitchen", "p") == PersonStaging("kitchen")
    assert parse_person({"gesture": "none"}, "p") == PersonStaging("", gesture="")   # arms down, stays put
    assert parse_person("hall;clothes=White T-shirt;gesture=raising left arm", "p") == PersonStaging(
        "hall", gesture=Gesture.RAISING_LEFT_ARM, clothes=Clothes(Colour.WHITE, Garment.T_SHIRT))


def test_a_scenario_stages_people_by_mapping_or_strings() -> None:
    text = """
staging:
  people:
    anna: {at: kitchen, posture: sitting, clothes: blue coat, known: false}
    emma: living_room
"""
    people = parse_scenario(text).staging.person_stagings()
    assert people["anna"] == PersonStaging("kitchen", Posture.SITTING, clothes=Clothes(Colour.BLUE, Garment.COAT),
                                           known=False)
    assert people["emma"] == PersonStaging("living_room")
    listed = parse_scenario("staging: {people: ['anna=kitchen;pace=0.3', 'emma=absent']}").staging
    assert listed.person_stagings() == {"anna": PersonStaging("kitchen", pace=0.3), "emma": PersonStaging("absent")}
    assert Staging(people={"anna": "kitchen;known=true"}).person_stagings()["anna"].known is True


@pytest.mark.parametrize(("raw", "key"), [
    ("anna=kitchen;posture=crouching", "posture"),
    ("anna=kitchen;gesture=dancing", "gesture"),
    ("anna=kitchen;clothes=purple jacket", "clothes"),
    ("anna=kitchen;clothes=red cape", "clothes"),
    ("anna=kitchen;clothes=red", "clothes"),
    ("anna=kitchen;known=maybe", "known"),
    ("anna=kitchen;pace=0", "pace"),
    ("anna=kitchen;pace=fast", "pace"),
    ("anna=kitchen;stops_after=-1", "stops_after"),
    ("anna=kitchen;hat=red", "hat"),
    ("anna=kitchen;posture", "posture"),
])
def test_a_bad_stage_string_names_the_key(raw: str, key: str) -> None:
    with pytest.raises(PersonStagingError, match=key):
        parse_item(raw)


def test_a_bad_scenario_entry_names_the_person_and_key() -> None:
    with pytest.raises(ScenarioError, match=r"staging\.people\.anna.*unknown key.*'hat'"):
        parse_scenario("staging: {people: {anna: {at: kitchen, hat: red}}}")
    with pytest.raises(ScenarioError, match=r"staging\.people\.anna\.pace"):
        parse_scenario("staging: {people: {anna: {at: kitchen, pace: -2}}}")
    with pytest.raises(ScenarioError, match="name=place"):
        parse_scenario("staging: {people: ['anna']}")


# ---------------------------------------------------------------------------- the scene


def run(sim: Simulation, skill: str, ctx: SkillContext | None = None, **kw: Any) -> Any:
    return skills.SKILLS[skill](sim, ctx or SkillContext(), **kw)


@pytest.fixture(scope="module")
def sim() -> Iterator[Simulation]:
    s = Simulation(load_arena("leipzig_2016"), profile="ideal", seed=1)
    yield s
    s.close()


def test_a_staged_look_is_the_truth_and_a_reset_undoes_it(sim: Simulation) -> None:
    assert sim.stage(Staging(people={"daniel": "living_room;posture=lying;gesture=waving;clothes=black coat;"
                                                "known=false"})) == []
    truth = {e["name"]: e for e in sim.ground_truth()}["daniel"]
    assert (truth["posture"], truth["gesture"], truth["clothes"]) == ("lying", "waving", "black coat")
    assert sim.faces.name_of("daniel") == ""
    assert sim.stage(Staging(people={"anna": {"clothes": "yellow shirt"}})) == []   # stays put, re-dressed
    anna = {e["name"]: e for e in sim.ground_truth()}["anna"]
    assert anna["clothes"] == "yellow shirt" and anna["room"] == sim.arena.people["anna"].room
    sim.reset()
    spec = sim.arena.people["daniel"]
    st = sim.scene.people["daniel"]
    assert (st.posture, st.gesture, st.clothes) == (spec.posture, spec.gesture, spec.clothes)
    assert sim.scene.people["anna"].clothes == sim.arena.people["anna"].clothes
    assert sim.faces.name_of("daniel") == "daniel"


@pytest.mark.parametrize("gesture", ["pointing_right", "pointing_left", "waving"])
def test_a_person_staged_with_an_arm_held_out_holds_it_clear_of_the_walls(sim: Simulation, gesture: str) -> None:
    # the corridor is 1.6 m wide: facing along it, an arm held out sideways reaches a wall from
    # most of its spots, and a body shows that arm inside the wall, where no camera sees it
    for person in ("michael", "emma", "daniel", "jacob"):
        assert sim.stage(Staging(reset=True, people={person: f"corridor;gesture={gesture}"})) == []
        st = sim.scene.people[person]
        assert st.pose in standing.spots_at(sim.arena, "corridor")   # still a spot the search covers
        assert arms_clear(sim, person, st.pose, sim.scene.looks[person]), (person, st.pose)


def test_a_person_pointing_right_in_the_corridor_is_seen_pointing_right(sim: Simulation) -> None:
    # michael's first corridor spot (by the staging's hash) has his right arm in the north wall
    assert sim.stage(Staging(reset=True, robot="corridor",
                             people={"michael": "corridor;gesture=pointing_right"})) == []
    michael = sim.scene.people["michael"].pose
    assert run(sim, "navigate", x=michael.x - 1.6, y=michael.y, tolerance=0.3).success
    assert run(sim, "look", use_target=True, target_x=michael.x, target_y=michael.y, target_z=1.2).success
    found = run(sim, "find_people", gesture="pointing_right")
    assert found.success, found.message
    assert [(d["name"], d["gesture"]) for d in found.data["detections"]] == [("michael", "pointing right")]


def guide(sim: Simulation, extra: str, place: str = "office") -> tuple[Any, list[dict[str, Any]]]:
    """Alexander staged in the corridor with `extra`, the robot beside him, guided to `place`."""
    assert sim.stage(Staging(robot="corridor", people={"alexander": "corridor" + extra})) == []
    a = sim.scene.people["alexander"].pose
    assert run(sim, "navigate", x=a.x - 1.2, y=a.y, tolerance=0.3).success
    feedback: list[dict[str, Any]] = []
    return run(sim, "guide_person", SkillContext(feedback=feedback.append), person="alexander", place=place), feedback


def test_a_guided_person_who_stops_ends_the_guide_and_walks_on_when_asked_again(sim: Simulation) -> None:
    result, feedback = guide(sim, ";stops_after=3")
    assert (result.success, result.reason) == (False, "PERSON_STOPPED"), result.message
    assert result.data["person_state"] == "stopped" and not result.data["person_arrived"]
    assert result.data["person_distance"] > 1.5
    states = [f["person_state"] for f in feedback]
    assert states[0] == "following" and states[-1] == "stopped"
    again = run(sim, "guide_person", person="alexander", place="office")
    assert again.success and again.data["person_state"] == "following", again.message
    assert sim.room_at(sim.scene.people["alexander"].pose.point) == "office"


def test_a_slow_guided_person_lags(sim: Simulation) -> None:
    result, feedback = guide(sim, ";pace=0.15")
    assert (result.success, result.reason) == (False, "PERSON_LAGGING"), result.message
    assert result.data["person_state"] == "lagging" and result.data["person_distance"] > 3.0
    assert "lagging" in {f["person_state"] for f in feedback}
    assert all(f["person_distance"] >= 0 for f in feedback)
    # still walking: they come up behind where the robot stopped
    x, y, _ = sim.robot.base_pose()
    sim.step(30.0)
    assert math.dist(sim.scene.people["alexander"].pose.point, (x, y)) < 1.5


def test_a_person_at_their_own_easy_pace_is_guided_there(sim: Simulation) -> None:
    result, _ = guide(sim, ";pace=0.5", place="living_room")
    assert result.success and result.data["person_arrived"], result.message


def test_a_person_without_a_guide_style_is_guided_as_before(sim: Simulation) -> None:
    result, feedback = guide(sim, "")
    assert result.success and result.data["person_arrived"], result.message
    assert result.data["person_state"] == "following"
    assert {"person_state", "person_distance", "distance_remaining"} <= set(feedback[0])
