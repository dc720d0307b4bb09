"""Commands with missing information run on the fake in-process skill servers: the object a
category search chose is the one grasped and later put down, a room search visits the room's
placements in turn, a room destination gets the placement chosen in it, and the room the
operator names is where the guide goes (or, unnamed, the guide is skipped, saying why)."""

from __future__ import annotations

from typing import Any

import pytest

pytest.importorskip("rclpy")

from gpsr_interfaces.msg import Detection  # noqa: E402
from gpsr_smach.behaviours import Behaviours  # noqa: E402
from gpsr_smach.compiler import PlanCompiler  # noqa: E402
from gpsr_smach.subtasks import PlanKey  # noqa: E402
from interpretation.tasks import TaskList  # noqa: E402
from world_model.arena import Pose2D  # noqa: E402

from .conftest import Rig, abort, succeed  # noqa: E402

pytestmark = pytest.mark.timeout(120)


def said(rig: Rig) -> list[str]:
    return [goal.text for goal in rig.fake.goals.get("say", [])]


def seen(name: str, category: str, location: str, room: str) -> Detection:
    return Detection(name=name, kind="object", category=category, location=location, room=room, x=1.0, y=1.0,
                     confidence=0.9)


def run(rig: Rig, pairs: list[tuple[str, list[str]]]) -> tuple[str, list[dict[str, Any]], Any]:
    plan = PlanCompiler(rig.ctx).compile(TaskList.of(pairs))
    return plan.execute(rig.world.robot.command_pose), plan.outcomes(), plan


def test_the_snack_found_is_grasped_and_put_on_the_bookcase(rig: Rig) -> None:
    rig.world.set_robot_pose(Pose2D(1.0, 1.0, 0.0), 1.0)
    # from the desk the robot sees the chips on the drawer (not where it looks) and the pringles
    rig.fake.script["find_objects"] = [succeed(detections=[seen("chips", "snacks", "drawer", "office"),
                                                           seen("pringles", "snacks", "desk", "office")])]
    rig.fake.script["grasp"] = [succeed(held_object="pringles", hand="right", held_right="pringles")]
    rig.fake.script["release"] = [succeed(landed_on="bookcase", hand="right")]
    outcome, outcomes, plan = run(rig, [("update_object_location", ["snacks", "office"]),
                                        ("get_object", ["snacks", "office"]),
                                        ("put_object_in_location", ["bookcase", "snacks"])])
    assert outcome == "succeeded", outcomes
    find = rig.fake.goals["find_objects"][0]
    assert (list(find.names), find.category, find.location) == ([], "snacks", "desk")  # its usual place first
    assert [g.object_name for g in rig.fake.goals["move_arm"] if g.pose == "reach"] == ["pringles"]
    assert rig.fake.goals["grasp"][0].object_name == "pringles"
    assert (rig.fake.goals["release"][0].object_name, rig.fake.goals["release"][0].location) == ("pringles", "bookcase")
    assert "I found the pringles. I will take it." in said(rig)
    assert plan.userdata[PlanKey.CHOSEN] == {"snacks": "pringles"}
    assert rig.world.location_of("pringles") == "bookcase"


def test_a_category_search_goes_on_to_the_next_placement(rig: Rig) -> None:
    rig.world.set_robot_pose(Pose2D(1.0, 1.0, 0.0), 1.0)
    # at the desk a snack is seen only on the drawer: that is not one found where it looked
    rig.fake.script["find_objects"] = [succeed(detections=[seen("chips", "snacks", "drawer", "office")]),
                                       succeed(detections=[seen("chips", "snacks", "drawer", "office")])]
    rig.fake.script["grasp"] = [succeed(held_object="chips", hand="right", held_right="chips")]
    outcome, outcomes, plan = run(rig, [("get_object", ["snacks", "office"])])
    assert outcome == "succeeded", outcomes
    assert [g.location for g in rig.fake.goals["find_objects"]] == ["desk", "drawer"]
    assert rig.fake.goals["grasp"][0].object_name == "chips"
    assert plan.userdata[PlanKey.CHOSEN] == {"snacks": "chips"}


def test_a_room_search_visits_its_placements_in_turn(rig: Rig) -> None:
    rig.world.set_robot_pose(Pose2D(1.0, 1.0, 0.0), 1.0)
    rig.fake.script["find_objects"] = [abort("NOT_FOUND", "no coke"), abort("NOT_FOUND", "no coke"),
                                       succeed(detections=[seen("coke", "drinks", "bar", "kitchen")])]
    rig.fake.script["grasp"] = [succeed(held_object="coke", hand="right", held_right="coke")]
    outcome, outcomes, _ = run(rig, [("update_object_location", ["coke", "kitchen"]), ("get_object", ["coke", "kitchen"])])
    assert outcome == "succeeded", outcomes
    # where it was believed first, then where drinks usually are, then the room's others
    assert [g.location for g in rig.fake.goals["find_objects"]] == ["kitchen_table", "bookcase", "bar"]
    assert [g.place for g in rig.fake.goals["navigate"]][-2:] == ["bookcase", "bar"]


def test_put_in_a_room_goes_to_the_placement_chosen_and_says_it(rig: Rig) -> None:
    rig.world.set_robot_pose(Pose2D(1.0, 1.0, 0.0), 1.0)
    rig.world.taken("coke", 1.0)
    rig.fake.script["release"] = [succeed(landed_on="bookcase", hand="right")]
    outcome, outcomes, plan = run(rig, [("put_object_in_location", ["kitchen", "coke"])])
    assert outcome == "succeeded", outcomes
    assert rig.fake.goals["navigate"][0].place == "bookcase"
    assert rig.fake.goals["attend"][0].location == "bookcase"
    assert rig.fake.goals["release"][0].location == "bookcase"
    assert said(rig)[-1] == "I put the coke on the bookcase."
    assert plan.userdata[PlanKey.CHOSEN] == {"kitchen": "bookcase"}


ASK_ROOM = [("ask_operator", ["room"]), ("find_person_in_room", ["noah", "kitchen"]), ("guide_person", ["noah", "room"])]


def noah_seen() -> Any:
    return succeed(detections=[Detection(name="noah", kind="person", x=1.0, y=1.0, room="kitchen",
                                         face_visible=True, confidence=1.0)])


def test_the_room_named_is_where_noah_is_guided(rig: Rig) -> None:
    rig.world.set_robot_pose(Pose2D(1.0, 1.0, 0.0), 1.0)
    rig.fake.script["listen"] = [succeed(text="to the bedroom please", speaker="operator")]
    rig.fake.script["find_people"] = [noah_seen()]
    rig.fake.script["guide_person"] = [succeed(person_arrived=True)]
    outcome, outcomes, plan = run(rig, ASK_ROOM)
    assert outcome == "succeeded", outcomes
    assert said(rig)[0] == "You asked me to guide Noah to the room. Which room do you mean?"
    assert "The bedroom, thank you." in said(rig) and "Please follow me to the bedroom." in said(rig)
    assert plan.userdata[PlanKey.TOLD] == {"room": "bedroom"}
    assert rig.fake.goals["guide_person"][0].place == "bedroom"
    assert rig.fake.goals["guide_person"][0].person == "noah"


def test_no_room_named_the_ask_fails_and_the_guide_is_skipped(rig: Rig) -> None:
    rig.world.set_robot_pose(Pose2D(1.0, 1.0, 0.0), 1.0)
    rig.fake.script["listen"] = [succeed(text="I do not know", speaker="operator")]  # every attempt
    rig.fake.script["find_people"] = [noah_seen()]
    outcome, outcomes, plan = run(rig, ASK_ROOM)
    assert outcome == "failed"
    assert [o["outcome"] for o in outcomes] == ["failed", "succeeded", "skipped"]
    assert outcomes[0]["reason"] == "NOT_UNDERSTOOD"
    assert (outcomes[2]["reason"], outcomes[2]["message"]) == (
        "NOT_FOUND", "I cannot guide Noah to the room because I do not know which room you mean")
    assert len(rig.fake.goals["listen"]) == Behaviours().budget  # bounded: the budget, asked again between
    assert not rig.fake.goals.get("guide_person")
    assert plan.userdata[PlanKey.TOLD] == {}
