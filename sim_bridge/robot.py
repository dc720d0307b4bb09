"""The simulated mobile manipulator: a round base, a mast with a pan-tilt head and camera, and a
lifting, extending arm with a gripper. All kinematic: the base and joints move by small steps
in sim time (never jump), driven by `Motion`s that the simulation thread advances each step.

Joint layout (all links massless, the base is moved with resetBasePositionAndOrientation):
  0 head pan   (revolute z, on the mast top)
  1 head tilt  (revolute y; positive looks down) — the camera looks along this link's +x
  2 arm lift   (prismatic z, along the mast)
  3 arm extend (prismatic x, forward)
  4 gripper    (fixed; its origin is the middle between the two hands)

Two hands, left and right, sit on the gripper link `HAND_OFFSET_Y` to either side of its
origin; each holds one object (a fixed constraint to the gripper link, `Grip`), as the
thesis robot Justina carries one object in each of its two hands. Lift and extension are
shared, so both hands move together.

The arm's analytic "IK": turn the base so that the hand's point faces the target, lift to its
height, extend to its distance. Reach limits are the joint limits below.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import pybullet as pb

from sim_bridge.scene import quat_yaw
from world_model.geometry import Point
from world_model.hands import GRASP_ORDER, Hand

BASE_RADIUS = 0.25
BASE_HEIGHT = 0.3
MAST_HEIGHT = 1.25
HEAD_PAN, HEAD_TILT, ARM_LIFT, ARM_EXTEND, GRIPPER = 0, 1, 2, 3, 4
CAMERA_LINK = HEAD_TILT
#: Where the gripper's origin is, in the base frame, with the arm joints at zero.
GRIPPER_OFFSET_X = BASE_RADIUS + 0.06
#: How far each hand's grasp point is beside the gripper's origin (left +y, right -y).
HAND_OFFSET_Y = 0.1
#: Each hand's side in the base frame (+1 left, -1 right).
HAND_SIDE: dict[Hand, float] = {Hand.LEFT: 1.0, Hand.RIGHT: -1.0}
LIFT_LIMITS = (0.2, 1.3)
EXTEND_LIMITS = (0.0, 0.75)
PAN_LIMITS = (-2.6, 2.6)
TILT_LIMITS = (-0.6, 1.2)
LINEAR_SPEED = 0.8  # m/s
ANGULAR_SPEED = 1.6  # rad/s
JOINT_SPEEDS = {HEAD_PAN: 2.0, HEAD_TILT: 2.0, ARM_LIFT: 0.4, ARM_EXTEND: 0.4}
NAMED_ARM_POSES = {"home": (0.6, 0.0), "carry": (0.9, 0.05)}
#: Bullet's collision group and mask of a dynamic body (what an object has when not held).
OBJECT_GROUP, OBJECT_MASK = 1, -1


def wrap(angle: float) -> float:
    return (angle + math.pi) % (2.0 * math.pi) - math.pi


@dataclass
class Motion:
    """Something the robot does over sim time; `advance` returns True when finished.
    `status` ends as "done", "blocked" or "stopped"."""

    status: str = "running"

    def advance(self, robot: Robot, dt: float) -> bool:  # pragma: no cover - interface
        raise NotImplementedError


@dataclass
class JointMotion(Motion):
    """Move some joints to targets at their speeds, all arriving together."""

    targets: dict[int, float] = field(default_factory=dict)

    def advance(self, robot: Robot, dt: float) -> bool:
        done = True
        for joint, target in self.targets.items():
            cur = robot.joint(joint)
            step = JOINT_SPEEDS.get(joint, 1.0) * dt
            delta = target - cur
            if abs(delta) <= step:
                robot.set_joint(joint, target)
            else:
                robot.set_joint(joint, cur + math.copysign(step, delta))
                done = False
        if done:
            self.status = "done"
        return done


@dataclass
class BaseMotion(Motion):
    """Drive the base along waypoints (truth frame): turn to face each, then drive straight;
    optionally turn to a final yaw. Stops as "blocked" when the next step would collide
    (`robot.collides` decides), leaving the base where it was."""

    waypoints: list[Point] = field(default_factory=list)
    final_yaw: float | None = None
    travelled: float = 0.0
    speed: float = LINEAR_SPEED
    reverse_ok: bool = False

    def advance(self, robot: Robot, dt: float) -> bool:
        x, y, yaw = robot.base_pose()
        budget = dt
        while budget > 1e-9:
            if not self.waypoints:
                if self.final_yaw is None:
                    self.status = "done"
                    return True
                err = wrap(self.final_yaw - yaw)
                turn = ANGULAR_SPEED * budget
                if abs(err) <= turn:
                    yaw = self.final_yaw
                    robot.set_base_pose(x, y, yaw)
                    self.final_yaw = None
                    budget -= abs(err) / ANGULAR_SPEED
                    continue
                robot.set_base_pose(x, y, yaw + math.copysign(turn, err))
                return False
            tx, ty = self.waypoints[0]
            dist = math.hypot(tx - x, ty - y)
            if dist < 1e-4:
                self.waypoints.pop(0)
                continue
            heading = math.atan2(ty - y, tx - x)
            backwards = self.reverse_ok and abs(wrap(heading - yaw)) > math.pi / 2 and dist < 0.6
            face = wrap(heading + math.pi) if backwards else heading
            err = wrap(face - yaw)
            if abs(err) > 1e-3:
                turn = ANGULAR_SPEED * budget
                if abs(err) <= turn:
                    yaw = face
                    budget -= abs(err) / ANGULAR_SPEED
                    robot.set_base_pose(x, y, yaw)
                    continue
                robot.set_base_pose(x, y, yaw + math.copysign(turn, err))
                return False
            move = min(dist, self.speed * budget)
            nx, ny = x + move * (tx - x) / dist, y + move * (ty - y) / dist
            if robot.collides((nx, ny)):
                self.status = "blocked"
                return True
            robot.set_base_pose(nx, ny, yaw)
            self.travelled += move
            budget -= move / self.speed
            x, y = nx, ny
            if move >= dist - 1e-9:
                self.waypoints.pop(0)
        return False


@dataclass
class Grip:
    """What one hand holds: the object and its body, the constraint that fixes it to the
    gripper link, and the sim time it has been held since (a slip's timer; inf while the
    grasp still runs)."""

    obj: str
    body: int
    constraint: int
    since: float = math.inf


class Robot:
    """The robot's bodies and joint state in one pybullet client."""

    def __init__(self, client: int):
        self.client = client
        self.collides = lambda point: False  # set by the simulation: truth collision check
        self.grips: dict[Hand, Grip] = {}
        # the person the arm was last held out to (move_arm handover), "" when it was not
        self.presented_to = ""
        c = client
        base_col = pb.createCollisionShape(pb.GEOM_CYLINDER, radius=BASE_RADIUS, height=BASE_HEIGHT, physicsClientId=c)
        base_vis = pb.createVisualShapeArray(
            shapeTypes=[pb.GEOM_CYLINDER, pb.GEOM_BOX], radii=[BASE_RADIUS, 0.0], lengths=[BASE_HEIGHT, 0.0],
            halfExtents=[[0, 0, 0], [0.04, 0.04, MAST_HEIGHT / 2]],
            visualFramePositions=[[0, 0, 0], [-0.1, 0, MAST_HEIGHT / 2 - BASE_HEIGHT / 2]],
            rgbaColors=[[0.25, 0.25, 0.3, 1], [0.3, 0.3, 0.35, 1]], physicsClientId=c)
        pan_vis = pb.createVisualShape(pb.GEOM_CYLINDER, radius=0.05, length=0.06,
                                       rgbaColor=(0.3, 0.3, 0.35, 1), physicsClientId=c)
        head_vis = pb.createVisualShape(pb.GEOM_BOX, halfExtents=(0.05, 0.1, 0.05), visualFramePosition=(-0.06, 0, 0),
                                        rgbaColor=(0.9, 0.9, 0.95, 1), physicsClientId=c)
        lift_vis = pb.createVisualShape(pb.GEOM_BOX, halfExtents=(0.06, 0.06, 0.03), rgbaColor=(0.4, 0.4, 0.45, 1),
                                        physicsClientId=c)
        arm_vis = pb.createVisualShape(pb.GEOM_BOX, halfExtents=(0.2, 0.025, 0.02), visualFramePosition=(-0.2, 0, 0),
                                       rgbaColor=(0.5, 0.5, 0.55, 1), physicsClientId=c)
        grip_col = pb.createCollisionShape(pb.GEOM_BOX, halfExtents=(0.03, 0.05, 0.02), physicsClientId=c)
        # the gripper bar and one finger block per hand, at the hands' grasp points
        grip_vis = pb.createVisualShapeArray(
            shapeTypes=[pb.GEOM_BOX] * 3,
            halfExtents=[[0.02, HAND_OFFSET_Y, 0.01], [0.03, 0.025, 0.02], [0.03, 0.025, 0.02]],
            visualFramePositions=[[0, 0, 0], [0, HAND_OFFSET_Y, 0], [0, -HAND_OFFSET_Y, 0]],
            rgbaColors=[[0.5, 0.5, 0.55, 1], [0.8, 0.3, 0.2, 1], [0.8, 0.3, 0.2, 1]], physicsClientId=c)
        mast_top = MAST_HEIGHT - BASE_HEIGHT / 2
        self.body = pb.createMultiBody(
            0, base_col, base_vis, basePosition=(0, 0, BASE_HEIGHT / 2),
            linkMasses=[0.0] * 5,
            linkCollisionShapeIndices=[-1, -1, -1, -1, grip_col],
            linkVisualShapeIndices=[pan_vis, head_vis, lift_vis, arm_vis, grip_vis],
            linkPositions=[(-0.1, 0, mast_top + 0.03), (0, 0, 0.06), (0.0, 0, -BASE_HEIGHT / 2),
                           (GRIPPER_OFFSET_X - 0.03, 0, 0), (0.03, 0, 0)],
            linkOrientations=[(0, 0, 0, 1)] * 5,
            linkInertialFramePositions=[(0, 0, 0)] * 5, linkInertialFrameOrientations=[(0, 0, 0, 1)] * 5,
            linkParentIndices=[0, 1, 0, 3, 4],
            linkJointTypes=[pb.JOINT_REVOLUTE, pb.JOINT_REVOLUTE, pb.JOINT_PRISMATIC, pb.JOINT_PRISMATIC,
                            pb.JOINT_FIXED],
            linkJointAxis=[(0, 0, 1), (0, 1, 0), (0, 0, 1), (1, 0, 0), (0, 0, 1)],
            physicsClientId=c)
        self._joints = {HEAD_PAN: 0.0, HEAD_TILT: 0.0, ARM_LIFT: 0.0, ARM_EXTEND: 0.0}
        self._pose = (0.0, 0.0, 0.0)
        self.motion: Motion | None = None
        self.head_motion: Motion | None = None
        self.set_joint(ARM_LIFT, NAMED_ARM_POSES["home"][0])

    # ------------------------------------------------------------------ state
    def base_pose(self) -> tuple[float, float, float]:
        return self._pose

    def set_base_pose(self, x: float, y: float, yaw: float) -> None:
        self._pose = (x, y, wrap(yaw))
        pb.resetBasePositionAndOrientation(self.body, (x, y, BASE_HEIGHT / 2), quat_yaw(yaw), physicsClientId=self.client)

    def joint(self, j: int) -> float:
        return self._joints[j]

    def set_joint(self, j: int, value: float) -> None:
        limits = {HEAD_PAN: PAN_LIMITS, HEAD_TILT: TILT_LIMITS, ARM_LIFT: LIFT_LIMITS, ARM_EXTEND: EXTEND_LIMITS}[j]
        value = max(limits[0], min(limits[1], value))
        self._joints[j] = value
        # the lift joint's zero is at floor height, so its value is the gripper's height
        pb.resetJointState(self.body, j, value, physicsClientId=self.client)

    def gripper_point(self) -> tuple[float, float, float]:
        """The gripper's origin, between the two hands (map frame)."""
        x, y, yaw = self._pose
        reach = GRIPPER_OFFSET_X + self._joints[ARM_EXTEND]
        return (x + reach * math.cos(yaw), y + reach * math.sin(yaw), self._joints[ARM_LIFT])

    def hand_point(self, hand: Hand) -> tuple[float, float, float]:
        """Where a hand grasps (map frame): the gripper's origin moved sideways to that hand."""
        gx, gy, gz = self.gripper_point()
        side = HAND_SIDE[hand] * HAND_OFFSET_Y
        yaw = self._pose[2]
        return (gx - side * math.sin(yaw), gy + side * math.cos(yaw), gz)

    def camera_pose(self) -> tuple[tuple[float, float, float], tuple[float, float, float], tuple[float, float, float]]:
        """Camera eye, a point it looks at, and its up vector (map frame)."""
        state = pb.getLinkState(self.body, CAMERA_LINK, computeForwardKinematics=True, physicsClientId=self.client)
        pos, orn = state[4], state[5]
        m = pb.getMatrixFromQuaternion(orn)
        fwd = (m[0], m[3], m[6])
        up = (m[2], m[5], m[8])
        target = (pos[0] + fwd[0], pos[1] + fwd[1], pos[2] + fwd[2])
        return (pos[0], pos[1], pos[2]), target, up

    def head_height(self) -> float:
        return MAST_HEIGHT + 0.09

    # ------------------------------------------------------------------ arm geometry
    def arm_solution(self, target: tuple[float, float, float], hand: Hand) -> tuple[float, float, float] | None:
        """(base yaw, lift, extension) that put the hand's grasp point on `target` without
        moving the base's position; None when it is out of reach."""
        x, y, _ = self._pose
        dist = math.hypot(target[0] - x, target[1] - y)
        side = HAND_SIDE[hand] * HAND_OFFSET_Y
        if dist <= abs(side):
            return None
        forward = math.sqrt(dist * dist - side * side)  # the hand's point is `side` off the arm's line
        ext = forward - GRIPPER_OFFSET_X
        if not (EXTEND_LIMITS[0] - 0.02 <= ext <= EXTEND_LIMITS[1]):
            return None
        if not (LIFT_LIMITS[0] <= target[2] <= LIFT_LIMITS[1]):
            return None
        yaw = math.atan2(target[1] - y, target[0] - x) - math.atan2(side, forward)
        return (wrap(yaw), target[2], max(0.0, ext))

    def look_angles(self, target: tuple[float, float, float]) -> tuple[float, float]:
        """Pan and tilt that point the camera at a map point."""
        x, y, yaw = self._pose
        hx = x - 0.1 * math.cos(yaw)
        hy = y - 0.1 * math.sin(yaw)
        pan = wrap(math.atan2(target[1] - hy, target[0] - hx) - yaw)
        horiz = math.hypot(target[0] - hx, target[1] - hy)
        tilt = math.atan2(self.head_height() - target[2], max(horiz, 1e-6))
        return pan, tilt

    def disable_collisions_with(self, body: int) -> None:
        for link in range(-1, 5):
            pb.setCollisionFilterPair(self.body, body, link, -1, 0, physicsClientId=self.client)

    # ------------------------------------------------------------------ hands
    def held_in(self, hand: Hand) -> str | None:
        """The object a hand holds, None when it is free."""
        grip = self.grips.get(hand)
        return None if grip is None else grip.obj

    def holding(self) -> dict[Hand, str]:
        """Hand -> the object it holds, for the hands that hold one (right hand first)."""
        return {hand: self.grips[hand].obj for hand in GRASP_ORDER if hand in self.grips}

    def hand_of(self, obj: str) -> Hand | None:
        """The hand that holds `obj`, None when no hand does."""
        return next((hand for hand, grip in self.grips.items() if grip.obj == obj), None)

    def free_hand(self) -> Hand | None:
        """The hand a grasp that names none uses: the first free one of `GRASP_ORDER`."""
        return next((hand for hand in GRASP_ORDER if hand not in self.grips), None)

    def attach(self, hand: Hand, name: str, body: int, since: float = math.inf) -> None:
        """Fix an object to a (free) hand where it is now. While held it collides with nothing:
        the arm is shared, so the other hand's object goes wherever this hand reaches (down to
        a table top), and carrying must not push furniture or the other object."""
        state = pb.getLinkState(self.body, GRIPPER, computeForwardKinematics=True, physicsClientId=self.client)
        link_pos, link_orn = state[4], state[5]
        obj_pos, obj_orn = pb.getBasePositionAndOrientation(body, physicsClientId=self.client)
        inv_pos, inv_orn = pb.invertTransform(link_pos, link_orn)
        local_pos, local_orn = pb.multiplyTransforms(inv_pos, inv_orn, obj_pos, obj_orn)
        cid = pb.createConstraint(self.body, GRIPPER, body, -1, pb.JOINT_FIXED, (0, 0, 0), local_pos, (0, 0, 0),
                                  parentFrameOrientation=local_orn, physicsClientId=self.client)
        pb.changeConstraint(cid, maxForce=500.0, physicsClientId=self.client)
        pb.setCollisionFilterGroupMask(body, -1, 0, 0, physicsClientId=self.client)
        self.grips[hand] = Grip(name, body, cid, since)

    def detach(self, hand: Hand) -> str | None:
        """Open one hand: the object it held (None if it held nothing) is free again."""
        grip = self.grips.pop(hand, None)
        if grip is None:
            return None
        pb.removeConstraint(grip.constraint, physicsClientId=self.client)
        pb.setCollisionFilterGroupMask(grip.body, -1, OBJECT_GROUP, OBJECT_MASK, physicsClientId=self.client)
        return grip.obj

    def detach_object(self, obj: str) -> Hand | None:
        """Open the hand that holds `obj`, if one does; that hand."""
        hand = self.hand_of(obj)
        if hand is not None:
            self.detach(hand)
        return hand

    def detach_all(self) -> None:
        for hand in list(self.grips):
            self.detach(hand)

    def update(self, dt: float) -> None:
        """Advance the active motions by dt seconds."""
        if self.motion is not None and self.motion.status == "running":
            self.motion.advance(self, dt)
        if self.head_motion is not None and self.head_motion.status == "running":
            self.head_motion.advance(self, dt)

    def yaw(self) -> float:
        return self._pose[2]
