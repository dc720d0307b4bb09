"""How the simulator shows a person's gesture and clothes (`sim_bridge.scene`), and what its
perception says of the gesture: the canonical value with spaces ("raising right arm")."""

from __future__ import annotations

from typing import Any

from sim_bridge import skills
from sim_bridge.scene import CLOTHES_RGBA, _clothes_colour, _gesture_arm
from sim_bridge.simulation import Simulation
from sim_bridge.skill_io import SkillContext
from world_model.arena import load_arena
from world_model.attributes import Colour, Gesture


def test_every_gesture_poses_an_arm_and_an_unknown_one_none() -> None:
    hanging = _gesture_arm(None, 0.5)
    poses = {g: _gesture_arm(g, 0.5) for g in Gesture}
    assert all(pose != hanging for pose in poses.values())
    # an arm up on the right (waving, raising the right arm), on the left, or pointing either way
    assert poses[Gesture.WAVING] == poses[Gesture.RAISING_RIGHT_ARM]
    assert len({poses[g] for g in Gesture if g is not Gesture.WAVING}) == 4
    assert poses[Gesture.RAISING_LEFT_ARM][0][1] > 0 > poses[Gesture.RAISING_RIGHT_ARM][0][1]   # +y: the left
    assert _gesture_arm("raising left arm", 0.5) == poses[Gesture.RAISING_LEFT_ARM]   # written either way
    assert _gesture_arm("rising_left_arm", 0.5) == hanging   # the 2016 wording is no value


def test_the_body_wears_the_clothes_colour() -> None:
    arena = load_arena("harbour_flat")
    assert set(CLOTHES_RGBA) == set(Colour)
    assert _clothes_colour(arena.people["oskar"], "oskar") == CLOTHES_RGBA[Colour.BLUE]
    assert _clothes_colour(arena.people["ingrid"], "ingrid") != _clothes_colour(arena.people["ingrid"], "another")


def test_a_gesture_is_found_and_said_with_spaces() -> None:
    sim = Simulation(load_arena("harbour_flat"), profile="ideal", seed=1)

    def run(skill: str, **kw: Any) -> Any:
        return skills.SKILLS[skill](sim, SkillContext(), **kw)

    try:
        sim.step(2.0)   # the gangway opens at 1 s
        assert run("navigate", place="navigation_console").success
        oskar = sim.arena.people["oskar"].pose   # sitting, raising his right arm
        run("look", use_target=True, target_x=oskar.x, target_y=oskar.y, target_z=1.1)
        found = run("find_people", gesture="raising_right_arm")
        assert found.success, found.message
        assert [(d["name"], d["gesture"]) for d in found.data["detections"]] == [("oskar", "raising right arm")]
        assert not run("find_people", gesture="pointing_left").success
    finally:
        sim.close()
