"""Wait for door: wait until a door (the arena's entrance by default) is open."""

from __future__ import annotations

from typing import Any

from states.action_state import ActionState
from states.skill_context import SkillContextProtocol


class WaitForDoorState(ActionState):
    """Wait until ``door`` ("" for the entrance) is open, up to ``timeout`` sim seconds."""

    def __init__(self, ctx: SkillContextProtocol, door: str = "", timeout: float = 0.0, **kwargs: Any) -> None:
        super().__init__(ctx, "wait_for_door", **kwargs)
        self.door, self.timeout = door, timeout

    def make_goal(self) -> Any:
        return self.action.Goal(door=self.door, timeout=float(self.timeout))
