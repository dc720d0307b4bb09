"""The states that look at people and count, against fake servers: the goals they send, the
userdata they write, what they make the beliefs hold (attributes with their evidence, a
stranger's name learnt, counts merged over viewpoints) and how failures end."""

from __future__ import annotations

from typing import Any

import pytest

pytest.importorskip("rclpy")

import smach_compat as smach  # noqa: E402
from gpsr_interfaces.msg import Detection  # noqa: E402
from states import action_state as A  # noqa: E402
from states.action_state import from_key  # noqa: E402
from states.count_objects import COUNT_KEY, CountObjectsState  # noqa: E402
from states.count_people import CountPeopleState  # noqa: E402
from states.describe_person import DESCRIBED_KEY, DescribePersonState  # noqa: E402
from states.find_people import PERSON_KEY, FindPeopleState  # noqa: E402
from states.guide_person import GUIDED_DISTANCE_KEY, GUIDED_STATE_KEY, GuidePersonState  # noqa: E402
from states.learn_person import LearnPersonState  # noqa: E402
from world_model.arena import Pose2D  # noqa: E402
from world_model.beliefs import SEEN, TOLD, Counting  # noqa: E402
from world_model.world import OPERATOR  # noqa: E402

from .conftest import Rig, abort, succeed  # noqa: E402

pytestmark = pytest.mark.timeout(60)

ROBOT = Pose2D(0.0, 1.0, 0.0)


def person(name: str = "", x: float = 2.0, y: float = 1.0, **judged: Any) -> Detection:
    return Detection(name=name, kind="person", x=x, y=y, room="office", face_visible=bool(name), confidence=1.0,
                     **judged)


def thing(name: str, x: float, y: float = 7.75, location: str = "bookcase", category: str = "drinks") -> Detection:
    return Detection(name=name, kind="object", category=category, x=x, y=y, location=location, room="kitchen",
                     confidence=1.0)


def userdata(**values: Any) -> smach.UserData:
    ud = smach.UserData()
    for key, value in values.items():
        ud[key] = value
    return ud


@pytest.fixture
def here(rig: Rig) -> Rig:
    rig.world.set_robot_pose(ROBOT, 1.0)
    return rig


# --------------------------------------------------------------------------- find people


def test_find_people_searches_by_description_and_believes_what_it_judged(here: Rig) -> None:
    here.fake.script["find_people"] = [succeed(detections=[
        person("", x=1.5, posture="standing", colour="blue", garment="coat", from_front=True),
        person("", x=2.5, posture="sitting", colour="red", garment="jacket", from_front=False)])]
    state = FindPeopleState(here.ctx, posture="sitting", colour="red", garment="jacket", room="office",
                            output_keys=(PERSON_KEY,))
    ud = userdata()
    assert state.execute(ud) == A.SUCCEEDED
    goal = here.fake.goals["find_people"][0]
    assert (goal.posture, goal.colour, goal.garment, goal.room) == ("sitting", "red", "jacket", "office")
    found = ud[PERSON_KEY]
    assert found == state.found and found.startswith("person_")
    item = here.world.item(found)
    assert item is not None and dict(item.attributes) | {"identified": "no"} == {
        "identified": "no", "posture": "sitting", "colour": "red", "garment": "jacket"}
    evidence = item.evidence["garment"]
    assert evidence.provenance.source == SEEN and evidence.provenance.by == "find_people" and evidence.from_front is False
    assert evidence.provenance.robot_pose == ROBOT
    # two strangers, two tracks
    assert len({i.name for i in here.world.items("person") if i.name.startswith("person_")}) == 2


def test_find_people_of_a_description_nobody_matches_is_not_found(here: Rig) -> None:
    here.fake.script["find_people"] = [succeed(detections=[person("", posture="standing", colour="blue")])]
    state = FindPeopleState(here.ctx, posture="sitting", room="office")
    assert state.execute(userdata()) == A.ABORTED and state.record.reason == "NOT_FOUND"


# --------------------------------------------------------------------------- describe a person


def test_describe_aims_at_the_person_believed_and_writes_the_description(here: Rig) -> None:
    here.world.person_seen("person_1", Pose2D(2.0, 1.5), 1.0)
    here.fake.script["describe_person"] = [succeed(person=person("", x=2.0, y=1.5, posture="sitting",
                                                                 gesture="raising left arm", colour="red",
                                                                 garment="jacket", from_front=False))]
    state = DescribePersonState(here.ctx, person=from_key(PERSON_KEY), output_keys=(DESCRIBED_KEY, PERSON_KEY))
    assert PERSON_KEY in state.get_registered_input_keys()
    ud = userdata(**{PERSON_KEY: "person_1"})
    assert state.execute(ud) == A.SUCCEEDED
    goal = here.fake.goals["describe_person"][0]
    assert goal.use_point and (goal.x, goal.y) == (2.0, 1.5)
    described = ud[DESCRIBED_KEY]
    assert described == {"person": "person_1", "posture": "sitting", "gesture": "raising_left_arm", "colour": "red",
                         "garment": "jacket", "from_front": False,
                         "text": "a person I don't know, sitting and raising left arm, wearing a red jacket"}
    item = here.world.item("person_1")
    assert item is not None and item.evidence["colour"].from_front is False
    assert item.evidence["posture"].provenance.by == "describe_person"


def test_describe_without_a_person_looks_at_the_nearest_and_names_a_stranger(here: Rig) -> None:
    here.fake.script["describe_person"] = [succeed(person=person("", posture="lying", from_front=True))]
    state = DescribePersonState(here.ctx)
    assert state.execute(userdata()) == A.SUCCEEDED
    assert not here.fake.goals["describe_person"][0].use_point
    assert state.described is not None and here.world.item(state.described["person"]) is not None


def test_describe_of_someone_else_and_of_nobody_fails(here: Rig) -> None:
    here.world.person_seen("anna", Pose2D(2.0, 1.5), 1.0)
    here.fake.script["describe_person"] = [succeed(person=person("noah")), abort("NOT_FOUND", "nobody there")]
    state = DescribePersonState(here.ctx, person="anna")
    assert state.execute(userdata()) == A.ABORTED and state.record.reason == "NOT_FOUND"
    assert state.execute(userdata()) == A.ABORTED
    anna = here.world.item("anna")
    assert anna is not None and anna.status == "lost"  # nobody where she was believed to be


# --------------------------------------------------------------------------- learn a person


def test_learning_a_strangers_name_merges_their_track(here: Rig) -> None:
    here.world.person_seen("person_1", Pose2D(2.0, 1.5), 1.0, attributes={"colour": "red"}, from_front=True)
    here.fake.script["learn_person"] = [succeed(person=person("anna", x=2.0, y=1.5, posture="standing",
                                                              from_front=True))]
    state = LearnPersonState(here.ctx, name=from_key("heard"), person=from_key(PERSON_KEY), output_keys=(PERSON_KEY,))
    ud = userdata(heard="Anna", **{PERSON_KEY: "person_1"})
    assert state.execute(ud) == A.SUCCEEDED
    assert here.fake.goals["learn_person"][0].name == "anna"
    assert ud[PERSON_KEY] == "anna" and here.world.item("person_1") is None
    anna = here.world.item("anna")
    assert anna is not None and anna.attributes["colour"] == "red" and anna.attributes["posture"] == "standing"
    assert anna.evidence["name"].provenance.source == TOLD and anna.status == "seen"


def test_learning_without_a_name_or_a_name_that_is_no_person_is_an_invalid_goal(here: Rig) -> None:
    for said in ("", "kitchen", OPERATOR):
        state = LearnPersonState(here.ctx, name=said)
        assert state.execute(userdata()) == A.ABORTED and state.record.reason == "INVALID_GOAL"
    assert "learn_person" not in here.fake.goals


# --------------------------------------------------------------------------- count


def test_counts_of_objects_merge_over_viewpoints(here: Rig) -> None:
    here.fake.script["count_objects"] = [
        succeed(count=2, detections=[thing("beer", 3.3), thing("", 3.6)]),
        succeed(count=2, detections=[thing("beer", 3.32), thing("", 3.62), thing("tea", 3.4, location="desk")]),
        succeed(count=1, detections=[thing("coconut_milk", 4.2)])]  # farther than 0.3 m from all
    state = CountObjectsState(here.ctx, placement=from_key("where"), category="drink", output_keys=(COUNT_KEY,))
    counts = []
    for _ in range(3):
        ud = userdata(where="bookcase")
        assert state.execute(ud) == A.SUCCEEDED
        counts.append(ud[COUNT_KEY])
    assert counts == [2, 2, 3]  # the second look saw the same two (and one elsewhere, not counted)
    goal = here.fake.goals["count_objects"][0]
    assert (goal.placement, goal.category) == ("bookcase", "drinks")
    record = here.world.count("bookcase", Counting.objects("drinks"))
    assert record is not None and record.num == 3 and record.attributes["views"] == "3"
    beer = here.world.item("beer")
    assert beer is not None and beer.zone == "bookcase" and beer.provenance.by == "count_objects"


def test_count_objects_refuses_what_is_no_placement(here: Rig) -> None:
    state = CountObjectsState(here.ctx, placement="kitchen")
    assert state.execute(userdata()) == A.ABORTED and state.record.reason == "INVALID_GOAL"
    state = CountObjectsState(here.ctx, placement="bookcase", category="furniture")
    assert state.execute(userdata()) == A.ABORTED and state.record.reason == "INVALID_GOAL"
    here.fake.script["count_objects"] = [abort("BLOCKED", "I cannot see the top")]
    state = CountObjectsState(here.ctx, placement="bookcase")
    assert state.execute(userdata()) == A.ABORTED and state.record.reason == "BLOCKED" and state.count is None
    assert here.world.counts() == []


def test_counts_of_people_merge_and_named_people_are_seen(here: Rig) -> None:
    here.fake.script["count_people"] = [
        succeed(count=2, detections=[person("", x=2.0, gesture="waving"), person("anna", x=3.0, gesture="waving",
                                                                                 from_front=True)]),
        succeed(count=2, detections=[person("", x=2.3, gesture="waving"), person(OPERATOR, x=0.5, gesture="waving"),
                                     person("", x=4.0, gesture="waving")])]
    state = CountPeopleState(here.ctx, room="office", gesture="waving", output_keys=(COUNT_KEY,))
    ud = userdata()
    assert state.execute(ud) == A.SUCCEEDED and ud[COUNT_KEY] == 2
    assert state.execute(ud) == A.SUCCEEDED and ud[COUNT_KEY] == 3
    goal = here.fake.goals["count_people"][0]
    assert (goal.room, goal.gesture, goal.posture) == ("office", "waving", "")
    anna = here.world.item("anna")
    assert anna is not None and anna.attributes["gesture"] == "waving" and anna.provenance.by == "count_people"
    record = here.world.count("office", Counting.people(gesture="waving"))
    assert record is not None and record.num == 3


def test_count_people_without_a_room_counts_in_the_robots(here: Rig) -> None:
    here.fake.script["count_people"] = [succeed(count=0, detections=[])]
    state = CountPeopleState(here.ctx)
    assert state.execute(userdata()) == A.SUCCEEDED and state.count == 0
    room = here.world.robot.room
    assert room is not None and here.fake.goals["count_people"][0].room == room
    assert here.world.count(room, Counting.people()) is not None
    state = CountPeopleState(here.ctx, room="bookcase")
    assert state.execute(userdata()) == A.ABORTED and state.record.reason == "INVALID_GOAL"


# --------------------------------------------------------------------------- guide


def test_guide_passes_on_how_the_person_kept_up(here: Rig) -> None:
    here.fake.script["guide_person"] = [
        abort("PERSON_LAGGING", "anna is far behind"),
        succeed(person_arrived=True, person_state="following", person_distance=1.1)]
    # the failed attempt's result carries the state too
    lagging = here.fake.script["guide_person"][0]

    def lag(handle: Any, action: Any) -> Any:
        result = lagging(handle, action)
        result.person_state, result.person_distance = "lagging", 6.5
        return result
    here.fake.script["guide_person"][0] = lag
    state = GuidePersonState(here.ctx, place="kitchen", person="anna",
                             output_keys=(GUIDED_STATE_KEY, GUIDED_DISTANCE_KEY))
    ud = userdata()
    assert state.execute(ud) == A.ABORTED and state.record.reason == "PERSON_LAGGING"
    assert (ud[GUIDED_STATE_KEY], ud[GUIDED_DISTANCE_KEY]) == ("lagging", 6.5)
    assert state.execute(ud) == A.SUCCEEDED
    assert (ud[GUIDED_STATE_KEY], ud[GUIDED_DISTANCE_KEY]) == ("following", 1.1)
    anna = here.world.item("anna")
    assert anna is not None and anna.room == "kitchen"
