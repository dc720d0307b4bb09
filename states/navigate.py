"""Navigate: drive the base to a fixed place of the map or to a pose from the beliefs.

The goal is a place name (room, placement, beacon, door, "waiting_pose") or a pose the
executor derived from what the robot believes (a person's or the command position). The
state can skip the drive when the robot believes it is already there (thesis 4.2.2), and
writes the pose it ended at into the world model.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from states.action_state import ActionState, Lazy
from states.errors import GoalUnavailable
from states.skill_context import SkillContextProtocol
from world_model.arena import Pose2D
from world_model.reasons import Reason
from world_model.world import WorldModelError


@dataclass(frozen=True)
class NavTarget:
    """Where to drive: a named place of the map, or a pose (with ``place`` empty)."""

    place: str = ""
    pose: Pose2D | None = None
    use_yaw: bool = False
    description: str = ""

    def __post_init__(self) -> None:
        if not self.place and self.pose is None:
            raise ValueError("a navigation target needs a place or a pose")


class NavigateState(ActionState):
    """Drive to ``target`` (a `NavTarget`, or a callable returning one, raising
    `GoalUnavailable` when the robot does not know where the thing is)."""

    def __init__(self, ctx: SkillContextProtocol, target: Lazy[NavTarget], *,
                 already_there: Callable[[NavTarget], bool] | None = None,
                 tolerance: float = 0.0, **kwargs: Any) -> None:
        super().__init__(ctx, "navigate", **kwargs)
        self.target = self.reads(target)
        self.already_there = already_there
        self.tolerance = tolerance
        self._resolved: NavTarget | None = None

    def _target(self) -> NavTarget:
        target = self.resolve(self.target)
        if target is None:
            raise GoalUnavailable(Reason.NOT_FOUND, "I do not know where to go")
        self._resolved = target
        return target

    def skip(self) -> str | None:
        if self.already_there is None:
            return None
        try:
            target = self._target()
        except GoalUnavailable:
            return None
        if self.already_there(target):
            return f"already at {target.description or target.place or 'the goal'}"
        return None

    def make_goal(self) -> Any:
        target = self._target()
        goal = self.action.Goal()
        goal.place = target.place
        if not target.place and target.pose is not None:
            goal.x, goal.y, goal.yaw = float(target.pose.x), float(target.pose.y), float(target.pose.yaw)
            goal.use_yaw = target.use_yaw
        goal.tolerance = float(self.tolerance)
        return goal

    def on_success(self, result: Any) -> None:
        self._update_pose(result)

    def on_failure(self, record: Any) -> None:
        if record.result is not None:
            self._update_pose(record.result)

    def _update_pose(self, result: Any) -> None:
        try:
            self.ctx.world.set_robot_pose(Pose2D(result.x, result.y, result.yaw), self.ctx.belief_time(),
                                          room=result.room or None)
        except (WorldModelError, ValueError):
            pass
