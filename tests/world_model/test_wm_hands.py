"""The robot's two hands in its beliefs: which hand holds which object, `holding` kept as
before for callers that only ask what it holds, the journal codec, and a hand a grasp found
free although the robot believed it held something there."""

from __future__ import annotations

import pytest

from world_model.arena import Arena, Pose2D
from world_model.beliefs import (
    STATUS_HELD,
    STATUS_MISSING,
    RobotState,
    robot_from_dict,
    robot_to_dict,
)
from world_model.hands import GRASP_ORDER, Hand, hands_full, parse_hand
from world_model.world import WorldModel


@pytest.fixture
def world(leipzig: Arena) -> WorldModel:
    w = WorldModel(leipzig)
    w.set_robot_pose(Pose2D(1.2, 1.3, -1.57), 1.0)
    return w


def test_each_hand_holds_its_object(world: WorldModel) -> None:
    soap = world.taken("soap", 2.0, hand=Hand.RIGHT)
    assert soap.status == STATUS_HELD and soap.grasp == "right"
    world.taken("tray", 3.0, hand=Hand.LEFT)
    robot = world.robot
    assert robot.holding == ("soap", "tray") and dict(robot.hands) == {Hand.RIGHT: "soap", Hand.LEFT: "tray"}
    assert robot.hand_of("tray") == Hand.LEFT and robot.hands_full
    world.placed_on("tray", "dining_table", 4.0)
    assert world.robot.holding == ("soap",) and dict(world.robot.hands) == {Hand.RIGHT: "soap"}
    assert not world.robot.hands_full
    world.handed_to("soap", "operator", 5.0)
    assert world.robot.holding == () and dict(world.robot.hands) == {}


def test_a_take_that_names_no_hand_counts_but_has_no_hand(world: WorldModel) -> None:
    assert world.taken("coke", 2.0).grasp == "gripper"
    assert world.robot.holding == ("coke",) and world.robot.hand_of("coke") is None
    world.taken("soap", 3.0)
    assert world.robot.hands_full


def test_the_same_object_taken_again_moves_to_the_hand_reported(world: WorldModel) -> None:
    world.taken("soap", 2.0, hand=Hand.RIGHT)
    world.taken("soap", 3.0, hand=Hand.LEFT)
    assert world.robot.holding == ("soap",) and dict(world.robot.hands) == {Hand.LEFT: "soap"}


def test_a_hand_found_free_lost_what_the_robot_believed_in_it(world: WorldModel) -> None:
    world.taken("soap", 2.0, hand=Hand.RIGHT)
    world.taken("coke", 3.0, hand=Hand.RIGHT)  # the grasp used the right hand: the soap was not there
    assert world.robot.holding == ("coke",) and dict(world.robot.hands) == {Hand.RIGHT: "coke"}
    soap = world.item("soap")
    assert soap is not None and soap.status == STATUS_MISSING and soap.possession is None


def test_the_codec_keeps_the_hands_and_reads_old_journals(world: WorldModel) -> None:
    world.taken("soap", 2.0, hand=Hand.RIGHT)
    world.taken("tray", 3.0, hand=Hand.LEFT)
    data = robot_to_dict(world.robot)
    assert data["hands"] == {"right": "soap", "left": "tray"}
    assert robot_from_dict(data) == world.robot
    old = {k: v for k, v in data.items() if k != "hands"}  # written before the robot had two hands
    restored = robot_from_dict(old)
    assert restored.holding == ("soap", "tray") and dict(restored.hands) == {}
    assert RobotState(hands={Hand.LEFT: "tray"}) == RobotState(hands={Hand.LEFT: "tray"})


def test_hand_words() -> None:
    assert GRASP_ORDER[0] == Hand.RIGHT and set(GRASP_ORDER) == set(Hand)
    assert parse_hand("") is None and parse_hand(" Left ") == Hand.LEFT
    with pytest.raises(ValueError, match="no hand called 'middle'"):
        parse_hand("middle")
    assert hands_full(["soap", "tray"]) == "my hands are full: I hold the soap and the tray"
