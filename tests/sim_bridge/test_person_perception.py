"""Perception of people from the pixels (`sim_bridge.person_perception`): posture, gesture,
clothes colour and garment judged from the rendered RGB, depth and per-link mask of the
posed bodies (`sim_bridge.bodies`), never from the scene's labels."""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Iterator

import numpy as np
import pybullet as pb
import pytest

from sim_bridge import bodies
from sim_bridge.person_perception import PersonLooks, combine, judge
from sim_bridge.robot import HEAD_PAN, HEAD_TILT
from sim_bridge.scene import FRAME_WAVE_S, _phase
from sim_bridge.simulation import Simulation
from world_model.arena import Pose2D, load_arena
from world_model.attributes import Clothes, Colour, Garment, Gesture, Posture
from world_model.camera import PEOPLE_TILT

#: The robot stands on the open floor south of the home, looking away from it (-y).
ROBOT = (5.0, -2.0, -math.pi / 2)
WHO = "anna"
BLUE_SWEATER = Clothes(Colour.BLUE, Garment.SWEATER)


@pytest.fixture(scope="module")
def sim() -> Iterator[Simulation]:
    s = Simulation(load_arena("leipzig_2016"), profile="ideal", seed=0)
    try:
        for st in s.scene.people.values():
            st.absent = True
        st = s.scene.people[WHO]
        st.absent, st.present_from = False, None
        s.scene.update_people(s.now)
        s.robot.set_base_pose(*ROBOT)
        s.robot.set_joint(HEAD_TILT, PEOPLE_TILT)
        yield s
    finally:
        s.close()


def show(sim: Simulation, distance: float = 2.5, turned: float = 0.0, posture: Posture = Posture.STANDING,
         gesture: Gesture | None = None, clothes: Clothes = BLUE_SWEATER,
         aside: float = 0.0) -> int:
    """Pose the person ``distance`` in front of the eye, facing it (turned by ``turned``
    radians), in the look; returns their body."""
    eye_y = ROBOT[1] - 0.1
    sim.scene.pose_person(WHO, Pose2D(ROBOT[0] + aside, eye_y - distance, math.pi / 2 + turned))
    sim.scene.set_person_looks(WHO, posture=posture, gesture=gesture or "none", clothes=clothes)
    return sim.scene.people[WHO].body


def look(sim: Simulation, body: int) -> PersonLooks:
    frame = sim.render()
    seen = judge(frame, body)
    assert seen is not None
    return seen


def wave_near_the_top(sim: Simulation) -> None:
    """Render on until the next two frames show a waving forearm well turned (a wave goes on
    by `FRAME_WAVE_S` per rendered frame: two frames at the same swing cannot tell it)."""
    phase = _phase(WHO)

    def swing(frame: int) -> float:
        return bodies.wave_angle(frame * FRAME_WAVE_S, phase)

    while abs(swing(sim.scene._frames + 1) - swing(sim.scene._frames + 2)) < 0.4 * bodies.WAVE_SWING:
        sim.render()


def two_looks(sim: Simulation, body: int, apart: float = 0.3, pan: float = 0.0) -> PersonLooks:
    """Two frames ``apart`` sim seconds, the head turned by ``pan`` for the second, combined."""
    wave_near_the_top(sim)
    first = look(sim, body)
    sim.step(apart)
    sim.robot.set_joint(HEAD_PAN, pan)
    try:
        both = combine([first, look(sim, body)])
    finally:
        sim.robot.set_joint(HEAD_PAN, 0.0)
    assert both is not None
    return both


def test_the_depth_puts_the_pixels_back_where_the_body_is(sim: Simulation) -> None:
    body = show(sim, 3.0)
    frame = sim.render()
    rows, cols = np.nonzero((frame.mask >= 0) & ((frame.mask & ((1 << 24) - 1)) == body)
                            & ((frame.mask >> 24) - 1 == bodies.FACE))
    face = frame.points(rows, cols)
    head = sim.scene.people[WHO].head_point()
    # the face's front (0.1 m before the head's centre, towards the camera)
    assert np.allclose(np.median(face, axis=0), (head[0], head[1] + 0.1, head[2]), atol=0.03)
    seen = judge(frame, body)
    assert seen is not None and seen.head is not None
    assert math.dist(seen.head, head) < 0.12 and math.dist(seen.position[:2], head[:2]) < 0.2


@pytest.mark.parametrize("posture", list(Posture))
def test_each_posture_is_judged(sim: Simulation, posture: Posture) -> None:
    for distance in (2.0, 3.0, 4.0):
        assert look(sim, show(sim, distance, posture=posture)).posture is posture


@pytest.mark.parametrize("gesture", [g for g in Gesture if g is not Gesture.WAVING])
def test_each_gesture_is_judged(sim: Simulation, gesture: Gesture) -> None:
    body = show(sim, 2.5, gesture=gesture)
    assert look(sim, body).gesture is gesture
    assert two_looks(sim, body).gesture is gesture   # a raised arm that stays put is no wave
    assert two_looks(sim, body, 0.4, pan=0.2).gesture is gesture   # seen from another angle neither
    assert look(sim, show(sim, 2.5, gesture=None)).gesture is None


@pytest.mark.parametrize("posture", [Posture.SITTING, Posture.LYING])
def test_gestures_are_judged_sitting_and_lying_too(sim: Simulation, posture: Posture) -> None:
    for gesture in (None, *(g for g in Gesture if g is not Gesture.WAVING)):
        seen = look(sim, show(sim, 2.8, posture=posture, gesture=gesture))
        assert (seen.posture, seen.gesture) == (posture, gesture)
    assert two_looks(sim, show(sim, 2.8, posture=posture, gesture=Gesture.WAVING)).gesture is Gesture.WAVING


def test_waving_is_a_raised_hand_that_moves_between_frames(sim: Simulation) -> None:
    body = show(sim, 3.0, gesture=Gesture.WAVING)   # nearer, the waving hand leaves the image's top
    one = look(sim, body)
    assert one.gesture is Gesture.RAISING_RIGHT_ARM   # one frame cannot tell a wave
    assert combine([one]) == one
    assert two_looks(sim, body, 0.3).gesture is Gesture.WAVING
    assert two_looks(sim, body, 0.45, pan=-0.15).gesture is Gesture.WAVING


def test_the_waving_arm_moves_only_when_a_frame_is_rendered(sim: Simulation) -> None:
    body = show(sim, 2.5, gesture=Gesture.WAVING)

    def forearm() -> float:
        return float(pb.getJointState(body, bodies.RIGHT_FORE, physicsClientId=sim.client)[0])

    sim.render()
    before = forearm()
    sim.step(0.3)
    assert forearm() == before   # physics steps do not move it
    sim.render()
    assert forearm() != before


@pytest.mark.parametrize("colour", list(Colour))
def test_each_colour_is_judged_from_the_front(sim: Simulation, colour: Colour) -> None:
    for distance, turned in ((2.0, 0.0), (2.5, 0.5), (3.0, -0.5)):
        for garment in (Garment.T_SHIRT, Garment.COAT):
            assert look(sim, show(sim, distance, turned, clothes=Clothes(colour, garment))).colour is colour


@pytest.mark.parametrize("garment", list(Garment))
def test_each_garment_is_judged_from_the_front(sim: Simulation, garment: Garment) -> None:
    for distance, turned in ((2.0, 0.0), (2.5, 0.4), (3.0, -0.4)):
        for posture, gesture in ((Posture.STANDING, None), (Posture.SITTING, Gesture.POINTING_LEFT)):
            seen = look(sim, show(sim, distance, turned, posture, gesture, Clothes(Colour.GRAY, garment)))
            assert seen.from_front and seen.garment is garment, (distance, turned, posture)


def test_from_behind_a_shirt_passes_for_a_sweater(sim: Simulation) -> None:
    clothes = Clothes(Colour.WHITE, Garment.SHIRT)
    front = look(sim, show(sim, 2.5, clothes=clothes))
    back = look(sim, show(sim, 2.5, math.pi, clothes=clothes))
    assert front.from_front and front.garment is Garment.SHIRT
    assert not back.from_front and back.garment is Garment.SWEATER   # the collar shows only from the front
    assert back.colour is Colour.WHITE and back.posture is Posture.STANDING
    assert combine([back, front]).garment is Garment.SHIRT   # type: ignore[union-attr]


def test_perception_ignores_the_labels(sim: Simulation) -> None:
    """THE CHECK: the labels say waving and a jacket; the body hangs its arms in a t-shirt."""
    body = show(sim, 2.5, gesture=None, clothes=Clothes(Colour.RED, Garment.T_SHIRT))
    st = sim.scene.people[WHO]
    spec = st.spec
    try:
        label = Clothes(Colour.BLUE, Garment.JACKET)
        st.gesture, st.clothes, st.posture = Gesture.WAVING, label, Posture.LYING
        st.spec = dataclasses.replace(spec, gesture=Gesture.WAVING, clothes=label, posture=Posture.LYING)
        seen = two_looks(sim, body)
        assert seen.gesture is None and seen.garment is Garment.T_SHIRT and seen.colour is Colour.RED
        assert seen.posture is Posture.STANDING
    finally:
        st.spec = spec


def test_a_body_hardly_in_view_is_not_judged(sim: Simulation) -> None:
    body = show(sim, 2.5, aside=8.0)   # far out to the side
    assert judge(sim.render(), body) is None
    assert combine([]) is None
