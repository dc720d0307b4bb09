"""What a person detection tells the beliefs, shared by the states that look at people: the
attributes it judged (canonical values, "" dropped) and where the person stands."""

from __future__ import annotations

import math
from typing import Any

from world_model.arena import Pose2D
from world_model.beliefs import PERSON_ATTRIBUTES
from world_model.world import WorldModel


def canonical(value: Any) -> str:
    """A value as beliefs and goals hold it: perception says a gesture with spaces ("raising
    left arm"), `world_model.attributes` spells it raising_left_arm."""
    return "_".join(str(value or "").strip().lower().split())


def judged(det: Any) -> dict[str, str]:
    """The posture, gesture, colour and garment a detection judged (those not judged left out)."""
    out = {key: canonical(getattr(det, key, "")) for key in PERSON_ATTRIBUTES}
    return {key: value for key, value in out.items() if value}


def matches(det: Any, wanted: dict[str, str]) -> bool:
    """Whether a detection judged every attribute ``wanted`` as wanted."""
    seen = judged(det)
    return all(seen.get(key) == canonical(value) for key, value in wanted.items() if value)


def standing_pose(world: WorldModel, det: Any) -> Pose2D:
    """Where a detected person stands, facing the robot that saw them (people face it)."""
    yaw = 0.0
    robot = world.robot.pose
    if robot is not None:
        yaw = math.atan2(robot.y - det.y, robot.x - det.x)
    return Pose2D(det.x, det.y, yaw)
