"""Where the robot's localisation believes it is, as against where it is.

Separate from the robot's true pose because the executor only ever sees the belief (the
`/gpsr/robot/pose` topic): the localisation-drift fault shifts it by an offset, or pins it to
one room's stand pose, once the robot reaches the fault's room; staging clears it again.
"""

from __future__ import annotations

from dataclasses import dataclass

from sim_bridge.faults import Drift
from world_model.arena import Arena, Pose2D
from world_model.geometry import Point


@dataclass
class Localisation:
    """The belief's error: an offset, or a spot the belief is frozen at; `drift_active` once
    the fault's drift has begun (it begins once per staging)."""

    belief_offset: Point = (0.0, 0.0)
    belief_frozen: Point | None = None
    drift_active: bool = False

    def clear(self) -> None:
        """The belief is the truth again, and a drift fault may begin anew."""
        self.belief_offset = (0.0, 0.0)
        self.belief_frozen = None
        self.drift_active = False

    def believed_pose(self, true_pose: tuple[float, float, float]) -> Pose2D:
        """The truth, shifted under an offset drift, or stuck at one spot under a "believes it
        is still in that room" drift (the heading is always the true one)."""
        x, y, yaw = true_pose
        if self.belief_frozen is not None:
            return Pose2D(self.belief_frozen[0], self.belief_frozen[1], yaw)
        return Pose2D(x + self.belief_offset[0], y + self.belief_offset[1], yaw)

    def update(self, drift: Drift | None, arena: Arena, true_point: Point) -> None:
        """Begin the fault's drift if the robot is where it begins."""
        if drift is None or self.drift_active:
            return
        if drift.in_room is not None and (arena.room_at(true_point) or "") != drift.in_room:
            return
        if drift.offset is not None:
            self.belief_offset = drift.offset
        elif drift.believes_room in arena.rooms:
            self.belief_frozen = arena.rooms[drift.believes_room].stand_pose.point
        self.drift_active = True
