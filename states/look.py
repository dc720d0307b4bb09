"""Look: point the head at given pan/tilt angles or at a point of the map."""

from __future__ import annotations

from typing import Any

from states.action_state import ActionState, Lazy
from states.skill_context import SkillContextProtocol


class LookState(ActionState):
    """Point the head: at ``(pan, tilt)`` radians (``pan`` may be computed when the state
    runs), or at ``target`` (x, y, z) when given."""

    def __init__(self, ctx: SkillContextProtocol, pan: Lazy[float] = 0.0, tilt: float = 0.0,
                 target: tuple[float, float, float] | None = None, **kwargs: Any) -> None:
        super().__init__(ctx, "look", **kwargs)
        self.pan, self.tilt, self.target = self.reads(pan), tilt, target

    def make_goal(self) -> Any:
        goal = self.action.Goal(pan=float(self.resolve(self.pan)), tilt=float(self.tilt))
        if self.target is not None:
            goal.use_target = True
            goal.target_x, goal.target_y, goal.target_z = (float(v) for v in self.target)
        return goal
