"""Move arm: to a named pose, to reach an object, to present for a handover or to place."""

from __future__ import annotations

from typing import Any

from states.action_state import ActionState, Lazy
from states.skill_context import SkillContextProtocol


class MoveArmState(ActionState):
    """Move the arm to ``pose`` ("home" | "reach" | "handover" | "place") for an object,
    a placement or a person."""

    def __init__(self, ctx: SkillContextProtocol, pose: str, object_name: Lazy[str] = "",
                 location: Lazy[str] = "", person: Lazy[str] = "", **kwargs: Any) -> None:
        super().__init__(ctx, "move_arm", **kwargs)
        self.pose = pose
        self.object_name, self.location = self.reads(object_name), self.reads(location)
        self.person = self.reads(person)

    def make_goal(self) -> Any:
        return self.action.Goal(pose=self.pose, object_name=str(self.resolve(self.object_name) or ""),
                            location=str(self.resolve(self.location) or ""),
                            person=str(self.resolve(self.person) or ""))
