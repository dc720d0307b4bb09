"""The fixed places of the arena map as poses: navigation goals and staging places.

Plain functions of the arena alone, because a goal names a place of the map the robot knows
(never anything of the simulation's truth): rooms, placements, beacons, doors and the
waiting pose; staging may also give a pose as numbers.
"""

from __future__ import annotations

import math

from world_model.arena import Arena, Pose2D
from world_model.reasons import Reason


def resolve_place(arena: Arena, place: str) -> tuple[Pose2D | None, str]:
    """A fixed place of the map as a goal pose: (pose, "") or (None, reason) with reason
    NOT_FOUND (unknown name) or INVALID_GOAL (a name of the wrong kind). A door's pose has a
    NaN yaw: any heading will do there."""
    if place in ("waiting_pose", "robot_waiting_pose"):
        return arena.waiting_pose, ""
    name = arena.resolve(place)
    if name is None:
        return None, Reason.NOT_FOUND
    if name in arena.rooms:
        return arena.rooms[name].stand_pose, ""
    if name in arena.locations:
        return arena.locations[name].stand_pose, ""
    if name in arena.doors:
        d = arena.doors[name]
        return Pose2D(d.center[0], d.center[1], math.nan), ""
    return None, Reason.INVALID_GOAL


def place_pose(arena: Arena, text: str) -> Pose2D | None:
    """A staging place: a place name or "x,y[,yaw]"."""
    parts = text.split(",")
    if len(parts) in (2, 3):
        try:
            nums = [float(p) for p in parts]
            return Pose2D(nums[0], nums[1], nums[2] if len(nums) == 3 else 0.0)
        except ValueError:
            pass
    pose, _ = resolve_place(arena, text)
    if pose is not None and math.isnan(pose.yaw):
        pose = Pose2D(pose.x, pose.y, 0.0)
    return pose
