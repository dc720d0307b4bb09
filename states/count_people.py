"""Count people: how many people (matching a description) are in a room."""

from __future__ import annotations

from typing import Any

from states.action_state import ActionState, Lazy
from states.skill_context import SkillContextProtocol


class CountPeopleState(ActionState):
    """Count the people in ``room`` making ``gesture``, in ``posture``, wearing ``colour``
    ``garment`` (each "" for any)."""

    def __init__(self, ctx: SkillContextProtocol, room: Lazy[str] = "", gesture: str = "", posture: str = "",
                 colour: str = "", garment: str = "", **kwargs: Any) -> None:
        super().__init__(ctx, "count_people", **kwargs)
        self.room = self.reads(room)
        self.gesture, self.posture, self.colour, self.garment = gesture, posture, colour, garment

    def make_goal(self) -> Any:
        return self.action.Goal(room=str(self.resolve(self.room) or ""), gesture=self.gesture,
                                posture=self.posture, colour=self.colour, garment=self.garment)
