"""Attend: align the base with a piece of furniture so the arm can work on it."""

from __future__ import annotations

from typing import Any

from states.action_state import ActionState, Lazy
from states.errors import GoalUnavailable
from states.skill_context import SkillContextProtocol
from world_model.reasons import Reason


class AttendState(ActionState):
    """Align with ``location`` (a placement; a callable is resolved from the beliefs)."""

    def __init__(self, ctx: SkillContextProtocol, location: Lazy[str], **kwargs: Any) -> None:
        super().__init__(ctx, "attend", **kwargs)
        self.location = self.reads(location)

    def make_goal(self) -> Any:
        location = self.resolve(self.location)
        if not location:
            raise GoalUnavailable(Reason.NOT_FOUND, "I do not know which furniture to align with")
        return self.action.Goal(location=str(location))
