"""Learn a person: remember the face of the person in front under the name they told."""

from __future__ import annotations

from typing import Any

from states.action_state import ActionState, Lazy
from states.skill_context import SkillContextProtocol


class LearnPersonState(ActionState):
    """Learn the person in front as ``name`` (read when the state runs: the name heard)."""

    def __init__(self, ctx: SkillContextProtocol, name: Lazy[str], person: Lazy[str] = "", **kwargs: Any) -> None:
        super().__init__(ctx, "learn_person", **kwargs)
        self.name, self.person = self.reads(name), self.reads(person)

    def make_goal(self) -> Any:
        return self.action.Goal(name=str(self.resolve(self.name) or ""))
