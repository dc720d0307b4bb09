"""How the simulator shows a person's posture, gesture and clothes (`sim_bridge.bodies`,
`sim_bridge.scene`), and what its perception says of the gesture: the canonical value with
spaces ("raising right arm")."""

from __future__ import annotations

import math
from typing import Any

import pybullet as pb

from sim_bridge import bodies, skills
from sim_bridge.scene import CLOTHES_RGBA, _clothes_colour
from sim_bridge.simulation import Simulation
from sim_bridge.skill_io import SkillContext
from world_model import camera
from world_model.arena import Pose2D, load_arena
from world_model.attributes import Clothes, Colour, Garment, Gesture, Posture


def test_every_gesture_poses_the_arms_its_own_way() -> None:
    hanging = bodies.arm_angles(None)
    poses = {g: bodies.arm_angles(g) for g in Gesture}
    assert all(pose != hanging for pose in poses.values())
    assert len({tuple(p.items()) for p in poses.values()}) == len(Gesture)
    # the left arm turns out to the person's left (+y) with positive angles, the right with negative
    assert poses[Gesture.RAISING_LEFT_ARM][bodies.LEFT_UPPER] > 0 > poses[Gesture.RAISING_RIGHT_ARM][bodies.RIGHT_UPPER]
    assert poses[Gesture.POINTING_LEFT][bodies.RIGHT_UPPER] == 0.0
    # a waving forearm swings with sim time; nothing else does
    a, b = bodies.arm_angles(Gesture.WAVING, bodies.wave_angle(0.0, 0.0)), \
        bodies.arm_angles(Gesture.WAVING, bodies.wave_angle(0.3, 0.0))
    assert a[bodies.RIGHT_FORE] != b[bodies.RIGHT_FORE] and a[bodies.RIGHT_UPPER] == b[bodies.RIGHT_UPPER]


def test_the_garment_wears_the_clothes_colour_and_people_without_clothes_a_stable_one() -> None:
    arena = load_arena("harbour_flat")
    assert set(CLOTHES_RGBA) == set(Colour)
    assert set(bodies.CUTS) == set(Garment) and len(set(bodies.CUTS.values())) == len(Garment)
    assert _clothes_colour(arena.people["oskar"].clothes, "oskar") == CLOTHES_RGBA[Colour.BLUE]
    assert _clothes_colour(None, "ingrid") == _clothes_colour(None, "ingrid") != _clothes_colour(None, "another")


def test_every_body_has_the_same_links_in_the_documented_order() -> None:
    sim = Simulation(load_arena("harbour_flat"), profile="ideal", seed=1)
    try:
        scene = sim.scene
        parents = {bodies.LEFT_FORE: bodies.LEFT_UPPER, bodies.LEFT_SLEEVE: bodies.LEFT_FORE,
                   bodies.RIGHT_SLEEVE: bodies.RIGHT_FORE, bodies.LEFT_SHIN: bodies.LEFT_THIGH,
                   bodies.LEFT_TAIL: bodies.LEFT_THIGH, bodies.RIGHT_TAIL: bodies.RIGHT_THIGH,
                   bodies.COLLAR: -1, bodies.OPEN_FRONT: -1, bodies.HAIR: -1}
        shown = [st for st in scene.people.values() if st.body >= 0]
        assert {st.name for st in shown} == {n for n, st in scene.people.items() if st.present(sim.now)}
        for st in shown:   # only people in the scene have a body
            assert pb.getNumJoints(st.body, physicsClientId=sim.client) == 16
            for link, parent in parents.items():
                assert pb.getJointInfo(st.body, link, physicsClientId=sim.client)[16] == parent
            assert pb.getDynamicsInfo(st.body, -1, physicsClientId=sim.client)[0] == 0.0   # kinematic
    finally:
        sim.close()


def test_head_and_hands_follow_the_posture_and_faces_are_where_the_camera_model_says() -> None:
    sim = Simulation(load_arena("harbour_flat"), profile="ideal", seed=1)
    try:
        scene = sim.scene
        scene.people["ingrid"].absent = False   # not in the scene at the start
        scene.update_people(sim.now)
        scene.pose_person("ingrid", Pose2D(1.0, 1.7, 0.5))
        heights = {}
        for posture in Posture:
            scene.set_person_looks("ingrid", posture=posture)
            st = scene.people["ingrid"]
            assert st.posture is posture
            head = st.head_point()
            assert head[:2] == (1.0, 1.7) and head[2] == camera.FACE_HEIGHT[posture.value]
            face = pb.getLinkState(st.body, bodies.FACE, computeForwardKinematics=True, physicsClientId=sim.client)[4]
            assert abs(face[0] - 1.0) < 0.01 and abs(face[1] - 1.7) < 0.01 and abs(face[2] - head[2]) < 0.01
            heights[posture] = st.height
            assert st.hand_point()[2] < st.height
        assert heights[Posture.STANDING] > heights[Posture.SITTING] > heights[Posture.LYING]
    finally:
        sim.close()


def test_new_clothes_rebuild_the_body_and_keep_the_maps_right() -> None:
    sim = Simulation(load_arena("harbour_flat"), profile="ideal", seed=1)
    try:
        scene = sim.scene
        st = scene.people["oskar"]
        old = st.body
        scene.set_person_looks("oskar", clothes=Clothes(Colour.RED, Garment.COAT), gesture="none")
        assert st.clothes == Clothes(Colour.RED, Garment.COAT) and st.gesture is None
        assert scene.things[st.body].name == "oskar" and (old == st.body or old not in scene.things)
        assert sum(1 for t in scene.things.values() if t.name == "oskar") == 1
    finally:
        sim.close()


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


def test_the_arms_a_gesture_holds_out_run_where_the_body_shows_them() -> None:
    sim = Simulation(load_arena("harbour_flat"), profile="ideal", seed=1)
    try:
        scene = sim.scene
        scene.people["ingrid"].absent = False
        scene.update_people(sim.now)
        for posture in Posture:
            for gesture in [*Gesture, None]:
                scene.pose_person("ingrid", Pose2D(1.0, 1.7, 0.5))
                scene.set_person_looks("ingrid", posture=posture, gesture=gesture or "")
                st = scene.people["ingrid"]
                arms = bodies.arm_segments(st.pose, posture, gesture)
                assert set(arms) == ({"left"} if "left" in (gesture or "") else set() if gesture is None
                                     else {"right"}), gesture
                for side, (shoulder, elbow, hand) in arms.items():
                    upper, fore = bodies.ARM_LINKS[side][:2]
                    at = {link: pb.getLinkState(st.body, link, computeForwardKinematics=True,
                                                physicsClientId=sim.client) for link in (upper, fore)}
                    turn = pb.getMatrixFromQuaternion(at[fore][5])
                    shown_hand = [at[fore][4][i] - bodies.FOREARM * turn[3 * i + 2] for i in range(3)]
                    for mine, shown in ((shoulder, at[upper][4]), (elbow, at[fore][4]), (hand, shown_hand)):
                        assert math.dist(mine, shown) < 1e-4, (posture, gesture, side)
    finally:
        sim.close()
