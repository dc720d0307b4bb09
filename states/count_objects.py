"""Count objects: how many objects (of a category) stand on a placement."""

from __future__ import annotations

from typing import Any

from states.action_state import ActionState, Lazy
from states.skill_context import SkillContextProtocol


class CountObjectsState(ActionState):
    """Count the objects of ``category`` ("" for any) on ``placement``."""

    def __init__(self, ctx: SkillContextProtocol, placement: Lazy[str], category: Lazy[str] = "",
                 **kwargs: Any) -> None:
        super().__init__(ctx, "count_objects", **kwargs)
        self.placement, self.category = self.reads(placement), self.reads(category)

    def make_goal(self) -> Any:
        return self.action.Goal(placement=str(self.resolve(self.placement) or ""),
                                category=str(self.resolve(self.category) or ""))
