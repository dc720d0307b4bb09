"""Recovery of a people search, as states: turn the head one way, the other, then walk
further into the room and look ahead.
"""

from __future__ import annotations

import math
from typing import Any

from states.action_state import ActionRecord
from states.attempts import RecoveryStep
from states.look import LookState
from states.navigate import NavigateState, NavTarget
from states.skill_context import SkillContextProtocol
from world_model.arena import Pose2D

PERSON_HEAD_SIDES = (1.6, -1.6)  # radians: one look scans three pans around where the head points
PERSON_TILT = 0.15     # radians down, at people


class PersonViewpoints:
    """Recovery of a people search: turn the head to one side, to the other, then walk
    further into the room (when the robot knows where it is) and look ahead; then the same
    from there."""

    keys: tuple[str, ...] = ()

    def __init__(self, ctx: SkillContextProtocol, use_viewpoints: bool) -> None:
        self.ctx, self.use_viewpoints = ctx, use_viewpoints
        self._changes = 0
        self._target: Pose2D | None = None

    def steps(self) -> list[RecoveryStep]:
        ctx = self.ctx
        def walk_in() -> NavTarget:
            assert self._target is not None
            return NavTarget(pose=self._target, use_yaw=True)
        left, right = PERSON_HEAD_SIDES
        return [
            RecoveryStep("TURN_HEAD_LEFT", LookState(ctx, pan=left, tilt=PERSON_TILT, label="TURN_HEAD_LEFT")),
            RecoveryStep("TURN_HEAD_RIGHT", LookState(ctx, pan=right, tilt=PERSON_TILT, label="TURN_HEAD_RIGHT")),
            RecoveryStep("WALK_IN", NavigateState(ctx, walk_in, label="WALK_IN"), then="LOOK_AHEAD"),
            RecoveryStep("LOOK_AHEAD", LookState(ctx, pan=0.0, tilt=PERSON_TILT, label="LOOK_AHEAD")),
        ]

    def reset(self) -> None:
        self._changes = 0

    def choose(self, attempt: int, record: ActionRecord, ud: Any) -> str | None:
        if not self.use_viewpoints:
            return None
        change = self._changes % 3
        self._changes += 1
        if change == 0:
            return "TURN_HEAD_LEFT"
        if change == 1:
            return "TURN_HEAD_RIGHT"
        world = self.ctx.world
        pose, room = world.robot.pose, world.robot.room
        arena = world.arena
        if pose is None or room not in arena.rooms:
            return "LOOK_AHEAD"
        outline = arena.rooms[room].outline
        cx = sum(p[0] for p in outline) / len(outline)
        cy = sum(p[1] for p in outline) / len(outline)
        self._target = Pose2D((pose.x + cx) / 2, (pose.y + cy) / 2, math.atan2(cy - pose.y, cx - pose.x))
        return "WALK_IN"
