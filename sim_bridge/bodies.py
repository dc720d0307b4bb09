"""People's bodies in pybullet: one kinematic multibody per person, boxes only, posed for a
posture and a gesture and dressed in a garment the camera can tell by its shape.

Every body has the same links (the indices below), so perception can read a person's parts
from the per-link segmentation mask as a part-segmenting detector would:

- the base is the torso, in the garment's colour (the hem at the hip);
- the head is two boxes: the FACE (skin, the front half) and the HAIR (the back half and the
  top), so which way a person faces shows in the pixels;
- each arm is an upper arm (the sleeve, garment colour) turning at the shoulder and a
  forearm with the hand (skin) turning at the elbow, and a forearm SLEEVE (garment colour,
  shown for long sleeves only, leaving the hand bare);
- legs are a thigh and a shin (trousers), turning at hip and knee;
- the garment's cues: a COLLAR with a button placket (shirt, blouse) and an OPEN FRONT (the
  inner shirt between the open sides of a jacket or coat) are thin boxes on the torso's front,
  hidden by the torso from behind; coat TAILS on the thighs (to the knee) show all round.

So the six garments differ by shape: t_shirt (short sleeves), blouse (short sleeves, collar),
shirt (long sleeves, collar), sweater (long sleeves), jacket (long sleeves, open front) and
coat (long sleeves, open front, tails). Seen from behind a shirt looks like a sweater and a
blouse like a t-shirt: the front cues need the front.

Postures: `standing` (hips 0.88 m up), `sitting` (hips at seat height, thighs forward, shins
down), `lying` (on one side, facing the way the person faces, the long axis horizontal 0.45 m
above the floor as on a bed or sofa, the head at the person's spot and the body stretching
away sideways; on the right side, unless the gesture is one of the right arm, which lies on
top then). The head is above the spot in every posture, so the camera model's face test
(`world_model.camera`, `FACE_HEIGHT`) holds for all three; a robot in front of a lying person
sees them from head to feet.

Gestures turn the shoulders (and the elbows) in the body's frontal plane: an arm hangs (no
gesture), points sideways (pointing_left/right: the person's own left is +y when they face
+x), is raised above the head (raising_left/right_arm), or, waving, the right upper arm is
held out and the forearm swings to and fro (`wave_angle`, on the frames' clock:
`Scene.animate` sets it when a frame is rendered, so physics steps cost nothing). All masses are 0, only the
torso has a collision shape and the body is put to sleep for good (resetting its pose still
moves it): asleep, its links cost a physics step about a quarter of what they cost awake,
and `Scene` keeps bodies only for the people in the scene.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import pybullet as pb

from world_model.arena import Pose2D
from world_model.attributes import Clothes, Garment, Gesture, Posture

RGBA = tuple[float, float, float, float]
Vec3 = tuple[float, float, float]

# ---------------------------------------------------------------- the links (mask link indices)
# in pybullet's order: depth first from the base (it renumbers links that way)
TORSO = -1
FACE, HAIR = 0, 1
LEFT_UPPER, LEFT_FORE, LEFT_SLEEVE = 2, 3, 4
RIGHT_UPPER, RIGHT_FORE, RIGHT_SLEEVE = 5, 6, 7
LEFT_THIGH, LEFT_SHIN, LEFT_TAIL = 8, 9, 10
RIGHT_THIGH, RIGHT_SHIN, RIGHT_TAIL = 11, 12, 13
COLLAR, OPEN_FRONT = 14, 15
HEAD_LINKS = (FACE, HAIR)
#: Per side: the links of the arm (upper arm, forearm, forearm sleeve).
ARM_LINKS = {"left": (LEFT_UPPER, LEFT_FORE, LEFT_SLEEVE), "right": (RIGHT_UPPER, RIGHT_FORE, RIGHT_SLEEVE)}
LEG_LINKS = (LEFT_THIGH, LEFT_SHIN, RIGHT_THIGH, RIGHT_SHIN)
TAIL_LINKS = (LEFT_TAIL, RIGHT_TAIL)

# ---------------------------------------------------------------- sizes (metres, body frame)
HIP_HEIGHT = {Posture.STANDING: 0.88, Posture.SITTING: 0.41}
#: The height of a lying person's long axis (and head centre) above the floor.
LYING_HEIGHT = 0.45
TORSO_HALF = (0.11, 0.18, 0.31)
TORSO_CENTRE_Z = 0.25          # the torso runs from the hip (-0.06) to the shoulders (0.56)
SHOULDER = (0.0, 0.23, 0.50)   # left shoulder joint; the right one mirrored
HEAD_Z = 0.72                  # head centre above the hips
FACE_HALF, FACE_X = (0.06, 0.085, 0.11), 0.04
HAIR_HALF, HAIR_X = (0.06, 0.09, 0.12), -0.035
UPPER_ARM, FOREARM, CUFF = 0.30, 0.28, 0.20   # the forearm sleeve leaves 8 cm of hand bare
HIP_Y, THIGH, SHIN = 0.09, 0.45, 0.43
#: The front of the head (as the camera sees a face) for the face-share test of `perception`.
HEAD_FRONT_AREA = (2 * FACE_HALF[1]) * (2 * FACE_HALF[2])

SKIN: RGBA = (0.95, 0.8, 0.65, 1.0)
HAIR_RGBA: RGBA = (0.3, 0.18, 0.08, 1.0)
TROUSERS: RGBA = (0.22, 0.22, 0.3, 1.0)
INNER_SHIRT: RGBA = (0.9, 0.9, 0.86, 1.0)

# ---------------------------------------------------------------- joints
#: Joint index per link (a link's joint has its index): revolute ones are posed.
_REVOLUTE_X = (LEFT_UPPER, LEFT_FORE, RIGHT_UPPER, RIGHT_FORE)
_REVOLUTE_Y = LEG_LINKS

#: Seconds of one to-and-fro of a waving forearm, and its swing either side of straight up.
WAVE_PERIOD = 1.1
WAVE_SWING = math.radians(45.0)


@dataclass(frozen=True)
class Look:
    """What a body shows: its posture, gesture and clothes (None: a neutral look)."""

    posture: Posture
    gesture: Gesture | None
    clothes: Clothes | None


@dataclass(frozen=True)
class Cut:
    """What a garment looks like: sleeves to the wrist, a collar, an open front, tails."""

    long_sleeves: bool
    collar: bool = False
    open_front: bool = False
    tails: bool = False


CUTS: dict[Garment, Cut] = {
    Garment.T_SHIRT: Cut(False), Garment.BLOUSE: Cut(False, collar=True), Garment.SHIRT: Cut(True, collar=True),
    Garment.SWEATER: Cut(True), Garment.JACKET: Cut(True, open_front=True),
    Garment.COAT: Cut(True, open_front=True, tails=True),
}


def lying_side(gesture: Gesture | None) -> int:
    """Which side a lying person lies on: +1 the right (the left arm free), -1 the left (for
    the gestures of the right arm)."""
    return -1 if gesture in (Gesture.RAISING_RIGHT_ARM, Gesture.POINTING_RIGHT, Gesture.WAVING) else 1


def hip_point(pose: Pose2D, posture: Posture, gesture: Gesture | None = None) -> Vec3:
    """Where the base (the hip centre) goes for a person on ``pose``."""
    if posture is Posture.LYING:
        # the head at the spot: the hips lie HEAD_Z away on the upper side (the right side
        # down: to the person's left)
        c, s = math.cos(pose.yaw), math.sin(pose.yaw)
        side = lying_side(gesture)
        return (pose.x - side * HEAD_Z * s, pose.y + side * HEAD_Z * c, LYING_HEIGHT)
    return (pose.x, pose.y, HIP_HEIGHT[posture])


def base_orientation(pose: Pose2D, posture: Posture, gesture: Gesture | None = None) -> tuple[float, ...]:
    yaw = (0.0, 0.0, math.sin(pose.yaw / 2), math.cos(pose.yaw / 2))
    if posture is not Posture.LYING:
        return yaw
    half = lying_side(gesture) * math.pi / 4   # a quarter turn about the facing axis
    roll = (math.sin(half), 0.0, 0.0, math.cos(half))
    return tuple(pb.multiplyTransforms((0, 0, 0), yaw, (0, 0, 0), roll)[1])


def height(posture: Posture) -> float:
    """The top of the body above the floor."""
    if posture is Posture.LYING:
        return LYING_HEIGHT + SHOULDER[1] + 0.05   # the upper (left) arm
    return HIP_HEIGHT[posture] + HEAD_Z + HAIR_HALF[2]


def head_point(pose: Pose2D, posture: Posture) -> Vec3:
    """The centre of the head (the face height of `world_model.camera.FACE_HEIGHT`)."""
    z = LYING_HEIGHT if posture is Posture.LYING else HIP_HEIGHT[posture] + HEAD_Z
    return (pose.x, pose.y, z)


def hand_point(pose: Pose2D, posture: Posture, gesture: Gesture | None = None) -> Vec3:
    """Where a person holds what they are given: in front of them, at their hands' height."""
    c, s = math.cos(pose.yaw), math.sin(pose.yaw)
    if posture is Posture.LYING:
        hx, hy, _ = hip_point(pose, posture, gesture)
        mid = HEAD_Z / 2   # in front of the chest
        return (pose.x + (hx - pose.x) * mid / HEAD_Z + 0.35 * c, pose.y + (hy - pose.y) * mid / HEAD_Z + 0.35 * s,
                LYING_HEIGHT + 0.1)
    return (pose.x + 0.35 * c, pose.y + 0.35 * s, 0.9 if posture is Posture.STANDING else 0.7)


def wave_angle(now: float, phase: float) -> float:
    """The waving forearm's swing (radians) ``now`` seconds into the wave."""
    return WAVE_SWING * math.sin(2.0 * math.pi * now / WAVE_PERIOD + phase)


def arm_angles(gesture: Gesture | None, swing: float = 0.0) -> dict[int, float]:
    """Shoulder and elbow angles (about the body's x axis) for a gesture. Positive turns the
    left arm out to the left and up; the right arm turns out with negative angles."""
    left = right = (0.0, 0.0)
    if gesture is Gesture.RAISING_LEFT_ARM:
        left = (math.radians(170), 0.0)
    elif gesture is Gesture.RAISING_RIGHT_ARM:
        right = (-math.radians(170), 0.0)
    elif gesture is Gesture.POINTING_LEFT:
        left = (math.radians(90), 0.0)
    elif gesture is Gesture.POINTING_RIGHT:
        right = (-math.radians(90), 0.0)
    elif gesture is Gesture.WAVING:
        right = (-math.radians(100), -math.radians(80) + swing)
    return {LEFT_UPPER: left[0], LEFT_FORE: left[1], RIGHT_UPPER: right[0], RIGHT_FORE: right[1]}


def arm_segments(pose: Pose2D, posture: Posture, gesture: Gesture | None, swing: float = 0.0
                 ) -> dict[str, tuple[Vec3, Vec3, Vec3]]:
    """Where each arm a gesture moves runs (map frame): its shoulder, elbow and hand end, as
    the body on ``pose`` shows them (`place` and `set_arms`); arms left hanging are not
    listed. So a staging can keep an arm held out clear of walls and furniture."""
    angles = arm_angles(gesture, swing)
    base = hip_point(pose, posture, gesture)
    turn = pb.getMatrixFromQuaternion(base_orientation(pose, posture, gesture))

    def to_map(v: Vec3, at: Vec3 = (0.0, 0.0, 0.0)) -> Vec3:
        return (at[0] + turn[0] * v[0] + turn[1] * v[1] + turn[2] * v[2],
                at[1] + turn[3] * v[0] + turn[4] * v[1] + turn[5] * v[2],
                at[2] + turn[6] * v[0] + turn[7] * v[1] + turn[8] * v[2])

    arms: dict[str, tuple[Vec3, Vec3, Vec3]] = {}
    for side, sign, (upper, fore) in (("left", 1, (LEFT_UPPER, LEFT_FORE)), ("right", -1, (RIGHT_UPPER, RIGHT_FORE))):
        a, b = angles[upper], angles[fore]
        if a == 0.0 and b == 0.0:
            continue
        # a turn of `t` about the body's x axis takes the hanging (0, 0, -1) to (0, sin t, -cos t)
        shoulder = to_map((SHOULDER[0], sign * SHOULDER[1], SHOULDER[2]), base)
        elbow = to_map((0.0, UPPER_ARM * math.sin(a), -UPPER_ARM * math.cos(a)), shoulder)
        hand = to_map((0.0, FOREARM * math.sin(a + b), -FOREARM * math.cos(a + b)), elbow)
        arms[side] = (shoulder, elbow, hand)
    return arms


def leg_angles(posture: Posture) -> dict[int, float]:
    """Hip and knee angles (about the body's y axis): sitting bends both by a right angle."""
    bend = math.pi / 2 if posture is Posture.SITTING else 0.0
    return {LEFT_THIGH: -bend, LEFT_SHIN: bend, RIGHT_THIGH: -bend, RIGHT_SHIN: bend}


class BodyShapes:
    """The visual and collision shapes of one pybullet client, made once and shared by every
    body that uses them (pybullet cannot delete visual shapes: rebuilding a body reuses them)."""

    def __init__(self, client: int):
        self.client = client
        self._shapes: dict[tuple[object, ...], int] = {}

    def box(self, half: Vec3, rgba: RGBA, at: Vec3 = (0.0, 0.0, 0.0)) -> int:
        key = ("box", half, rgba, at)
        if key not in self._shapes:
            self._shapes[key] = pb.createVisualShape(pb.GEOM_BOX, halfExtents=half, rgbaColor=rgba,
                                                     visualFramePosition=at, physicsClientId=self.client)
        return self._shapes[key]

    def boxes(self, parts: tuple[tuple[Vec3, Vec3], ...], rgba: RGBA) -> int:
        """One visual shape of several boxes ((half extents, centre), ...) in one colour."""
        key = ("boxes", parts, rgba)
        if key not in self._shapes:
            self._shapes[key] = pb.createVisualShapeArray(
                shapeTypes=[pb.GEOM_BOX] * len(parts), halfExtents=[list(h) for h, _ in parts],
                visualFramePositions=[list(c) for _, c in parts], rgbaColors=[list(rgba)] * len(parts),
                physicsClientId=self.client)
        return self._shapes[key]

    def torso_collision(self) -> int:
        key = ("collision",)
        if key not in self._shapes:
            self._shapes[key] = pb.createCollisionShape(
                pb.GEOM_BOX, halfExtents=TORSO_HALF, collisionFramePosition=(0, 0, TORSO_CENTRE_Z),
                physicsClientId=self.client)
        return self._shapes[key]


def _darker(rgba: RGBA, f: float = 0.7) -> RGBA:
    return (rgba[0] * f, rgba[1] * f, rgba[2] * f, 1.0)


def build(shapes: BodyShapes, colour: RGBA, garment: Garment) -> int:
    """A new body in the garment (far below the floor until `pose` puts it somewhere)."""
    cut = CUTS[garment]
    box = shapes.box
    none = -1
    sx, sy, sz = SHOULDER
    tx = TORSO_HALF[0]
    # (visual, parent, position in the parent's frame) per link, in link index order
    links: list[tuple[int, int, Vec3]] = [
        (box(FACE_HALF, SKIN, (FACE_X, 0, 0)), 0, (0, 0, HEAD_Z)),
        (box(HAIR_HALF, HAIR_RGBA, (HAIR_X, 0, 0)), 0, (0, 0, HEAD_Z)),
    ]
    for side in (1, -1):
        first = len(links) + 1   # the upper arm's link number as a parent (base is 0)
        links += [
            (box((0.05, 0.05, UPPER_ARM / 2), colour, (0, 0, -UPPER_ARM / 2)), 0, (sx, side * sy, sz)),
            (box((0.04, 0.04, FOREARM / 2), SKIN, (0, 0, -FOREARM / 2)), first, (0, 0, -UPPER_ARM)),
            (box((0.047, 0.047, CUFF / 2), colour, (0, 0, -CUFF / 2)) if cut.long_sleeves else none, first + 1,
             (0, 0, 0)),
        ]
    for side in (1, -1):
        first = len(links) + 1
        links += [
            (box((0.075, 0.08, THIGH / 2), TROUSERS, (0, 0, -THIGH / 2)), 0, (0, side * HIP_Y, 0)),
            (box((0.065, 0.07, SHIN / 2), TROUSERS, (0, 0, -SHIN / 2)), first, (0, 0, -THIGH)),
            (box((0.09, 0.095, 0.21), colour, (0, 0, -0.21)) if cut.tails else none, first, (0, 0, 0)),
        ]
    collar = shapes.boxes((((0.01, 0.1, 0.035), (tx + 0.005, 0, 0.51)), ((0.006, 0.02, 0.24), (tx + 0.003, 0, 0.23))),
                          _darker(colour))
    links += [
        (collar if cut.collar else none, 0, (0, 0, 0)),
        (box((0.006, 0.05, 0.3), INNER_SHIRT, (tx + 0.003, 0, 0.24)) if cut.open_front else none, 0, (0, 0, 0)),
    ]
    n = len(links)
    joint_types = [pb.JOINT_REVOLUTE if i in _REVOLUTE_X or i in _REVOLUTE_Y else pb.JOINT_FIXED for i in range(n)]
    axes = [(1, 0, 0) if i in _REVOLUTE_X else (0, 1, 0) for i in range(n)]
    body = pb.createMultiBody(
        0, shapes.torso_collision(), box(TORSO_HALF, colour, (0, 0, TORSO_CENTRE_Z)), basePosition=(0, 0, -20.0),
        linkMasses=[0.0] * n, linkCollisionShapeIndices=[-1] * n, linkVisualShapeIndices=[v for v, _, _ in links],
        linkPositions=[p for _, _, p in links], linkOrientations=[(0, 0, 0, 1)] * n,
        linkInertialFramePositions=[(0, 0, 0)] * n, linkInertialFrameOrientations=[(0, 0, 0, 1)] * n,
        linkParentIndices=[p for _, p, _ in links], linkJointTypes=joint_types, linkJointAxis=axes,
        physicsClientId=shapes.client)
    # asleep for good: a multibody's links cost every step even with no mass, asleep a quarter
    pb.changeDynamics(body, -1, activationState=pb.ACTIVATION_STATE_ENABLE_SLEEPING | pb.ACTIVATION_STATE_SLEEP
                      | pb.ACTIVATION_STATE_DISABLE_WAKEUP, physicsClientId=shapes.client)
    return body


def place(client: int, body: int, where: Pose2D, posture: Posture, gesture: Gesture | None = None) -> None:
    """Put the body on the person's spot, upright or lying (`set_legs` bends the legs)."""
    pb.resetBasePositionAndOrientation(body, hip_point(where, posture, gesture),
                                       base_orientation(where, posture, gesture), physicsClientId=client)


def set_legs(client: int, body: int, posture: Posture) -> None:
    for j, angle in leg_angles(posture).items():
        pb.resetJointState(body, j, angle, physicsClientId=client)


def set_arms(client: int, body: int, gesture: Gesture | None, swing: float = 0.0) -> None:
    for j, angle in arm_angles(gesture, swing).items():
        pb.resetJointState(body, j, angle, physicsClientId=client)
