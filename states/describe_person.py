"""Describe a person: look at one person and judge their name, posture, gesture and clothes."""

from __future__ import annotations

from typing import Any

from states.action_state import ActionState, Lazy
from states.skill_context import SkillContextProtocol


class DescribePersonState(ActionState):
    """Describe ``person`` (a name or track id whose believed pose the camera aims at; "" for
    the nearest person in view)."""

    def __init__(self, ctx: SkillContextProtocol, person: Lazy[str] = "", **kwargs: Any) -> None:
        super().__init__(ctx, "describe_person", **kwargs)
        self.person = self.reads(person)

    def make_goal(self) -> Any:
        return self.action.Goal(use_point=False)
