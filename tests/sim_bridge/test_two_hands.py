"""The simulated robot's two hands, without ROS: a grasp fills a free hand (the right first),
a third finds both full, a release and a hand-over open the hand that holds the named
object, staging "robot" fills a free hand, and a slip empties only its own hand."""

from __future__ import annotations

from collections.abc import Iterator
from typing import Any

import pytest

from sim_bridge import skills
from sim_bridge.scenario import Staging
from sim_bridge.simulation import Simulation, SkillContext, SkillResult
from sim_bridge.truth import robot_holding
from world_model.arena import Arena, load_arena
from world_model.hands import Hand
from world_model.reasons import Reason

FULL = "my hands are full: I hold the soap and the tray"


@pytest.fixture(scope="module")
def arena() -> Arena:
    return load_arena("leipzig_2016")


@pytest.fixture
def sim(arena: Arena) -> Iterator[Simulation]:
    """The robot at the desk with the soap, the tray and the coke on it, all three seen."""
    s = Simulation(arena, profile="ideal", seed=1)
    try:
        s.stage(Staging(robot="desk", objects={"soap": "desk", "tray": "desk", "coke": "desk"}))
        assert run(s, "find_objects", names=["soap", "tray", "coke"], location="desk").success
        yield s
    finally:
        s.close()


def run(sim: Simulation, skill: str, **kw: Any) -> SkillResult:
    return skills.SKILLS[skill](sim, SkillContext(), **kw)


def truth_of(sim: Simulation, name: str) -> dict[str, Any]:
    return next(e for e in sim.ground_truth() if e["name"] == name)


def test_two_grasps_fill_both_hands_and_a_third_finds_them_full(sim: Simulation) -> None:
    first = run(sim, "grasp", object_name="soap")
    assert first.success and first.data == {"hand": Hand.RIGHT, "held_object": "soap", "held_left": "",
                                            "held_right": "soap"}
    second = run(sim, "grasp", object_name="tray")
    assert second.success and (second.data["hand"], second.data["held_object"]) == (Hand.LEFT, "tray")
    assert sim.robot.holding() == {Hand.RIGHT: "soap", Hand.LEFT: "tray"}
    third = run(sim, "grasp", object_name="coke")
    assert (third.success, third.reason, third.message) == (False, Reason.INVALID_GOAL, FULL)
    assert (third.data["held_left"], third.data["held_right"], third.data["held_object"]) == ("tray", "soap", "")
    assert sim.scene.location_of("coke") == "desk"  # the failed grasp never touched it
    # each hand holds at its own point: the two objects are apart, beside the gripper's middle
    soap, tray = truth_of(sim, "soap"), truth_of(sim, "tray")
    assert ((soap["x"] - tray["x"]) ** 2 + (soap["y"] - tray["y"]) ** 2) ** 0.5 > 0.15
    assert (soap["held_by"], soap["hand"], tray["hand"]) == ("robot", Hand.RIGHT, Hand.LEFT)
    robot = truth_of(sim, "robot")
    assert (robot["held_left"], robot["held_right"]) == ("tray", "soap")
    assert robot_holding(sim.robot) == "soap,tray"


def test_an_object_already_held_is_not_grasped_again(sim: Simulation) -> None:
    assert run(sim, "grasp", object_name="soap").success
    again = run(sim, "grasp", object_name="soap")
    assert again.success and again.data["hand"] == Hand.RIGHT
    assert sim.robot.holding() == {Hand.RIGHT: "soap"}


def test_a_goal_may_name_the_hand(sim: Simulation) -> None:
    left = run(sim, "grasp", object_name="soap", hand="left")
    assert left.success and left.data["hand"] == Hand.LEFT and sim.robot.held_in(Hand.LEFT) == "soap"
    taken = run(sim, "grasp", object_name="tray", hand="left")
    assert (taken.reason, taken.message) == (Reason.INVALID_GOAL, "my left hand holds the soap")
    assert run(sim, "grasp", object_name="tray", hand="middle").reason == Reason.INVALID_GOAL
    assert run(sim, "grasp", object_name="tray").data["hand"] == Hand.RIGHT  # the free one


def test_release_opens_the_hand_that_holds_the_named_object(sim: Simulation) -> None:
    run(sim, "grasp", object_name="soap")
    run(sim, "grasp", object_name="tray")
    unnamed = run(sim, "release", location="desk")
    assert unnamed.reason == Reason.INVALID_GOAL and "soap" in unnamed.message and "tray" in unnamed.message
    left = run(sim, "release", object_name="tray", location="desk")
    assert left.success and (left.data["hand"], left.data["landed_on"]) == (Hand.LEFT, "desk")
    assert (left.data["held_left"], left.data["held_right"]) == ("", "soap")
    assert "left hand" in left.message and sim.scene.location_of("tray") == "desk"
    assert sim.robot.holding() == {Hand.RIGHT: "soap"}
    assert run(sim, "release", object_name="tray", location="desk").reason == Reason.NOT_HOLDING
    right = run(sim, "release", object_name="soap", location="desk")
    assert right.success and right.data["hand"] == Hand.RIGHT and sim.scene.location_of("soap") == "desk"
    assert sim.robot.holding() == {} and robot_holding(sim.robot) == ""


def test_the_freed_hand_takes_the_next_object(sim: Simulation) -> None:
    run(sim, "grasp", object_name="soap")
    run(sim, "grasp", object_name="tray")
    assert run(sim, "release", object_name="soap", location="desk").data["hand"] == Hand.RIGHT
    coke = run(sim, "grasp", object_name="coke")
    assert coke.success and coke.data["hand"] == Hand.RIGHT
    assert sim.robot.holding() == {Hand.RIGHT: "coke", Hand.LEFT: "tray"}


def test_hand_over_from_the_left_hand(sim: Simulation) -> None:
    run(sim, "grasp", object_name="soap")
    run(sim, "grasp", object_name="tray")
    sim.stage(Staging(reset=False, people={"alfred": "2.0,1.3,3.1416"}))  # beside the robot at the desk
    handed = run(sim, "release", object_name="tray", person="alfred")
    assert handed.success, handed.message
    assert (handed.data["hand"], handed.data["landed_on"]) == (Hand.LEFT, "alfred")
    assert truth_of(sim, "tray")["held_by"] == "alfred" and truth_of(sim, "tray")["hand"] == ""
    assert sim.robot.holding() == {Hand.RIGHT: "soap"}


def test_staging_robot_twice_fills_both_hands(sim: Simulation) -> None:
    assert sim.stage(Staging(reset=False, objects={"soap": "robot"})) == []
    assert sim.stage(Staging(reset=False, objects={"tray": "robot"})) == []
    assert sim.robot.holding() == {Hand.RIGHT: "soap", Hand.LEFT: "tray"}
    problems = sim.stage(Staging(reset=False, objects={"coke": "robot"}))
    assert len(problems) == 1 and "hands are full" in problems[0]
    assert sim.scene.location_of("coke") == "desk"
    # the same object staged "robot" again stays held, once
    assert sim.stage(Staging(reset=False, objects={"soap": "robot"})) == []
    assert sorted(sim.robot.holding().values()) == ["soap", "tray"]
    sim.reset()
    assert sim.robot.holding() == {}


def test_a_slip_empties_only_its_own_hand(arena: Arena) -> None:
    sim = Simulation(arena, profile="ideal", seed=1)
    try:
        sim.stage(Staging(robot="desk", objects={"soap": "desk", "tray": "desk"}),
                  faults={"grasp_slips": [{"object": "tray", "after": 2.0}]})
        assert run(sim, "grasp", object_name="soap").success
        assert run(sim, "grasp", object_name="tray").success
        assert sim.robot.holding() == {Hand.RIGHT: "soap", Hand.LEFT: "tray"}
        sim.step(3.0)
        assert sim.robot.holding() == {Hand.RIGHT: "soap"}
        assert run(sim, "release", object_name="tray", location="desk").reason == Reason.NOT_HOLDING
        assert run(sim, "release", object_name="soap", location="desk").success
    finally:
        sim.close()
