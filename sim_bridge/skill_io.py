"""What a skill gets from its caller and what it gives back, apart from the simulation that
runs it: the action servers, the skill functions and the clock's waits all speak these two
types, and none of them needs the rest of the simulation to do so."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

from world_model.reasons import Reason


@dataclass
class SkillResult:
    """What a skill returns: success, a Reason code, a message for people, and result fields."""

    success: bool
    reason: str
    message: str
    data: dict[str, Any] = field(default_factory=dict)

    @staticmethod
    def ok(message: str, **data: Any) -> SkillResult:
        return SkillResult(True, Reason.OK, message, data)

    @staticmethod
    def fail(reason: str, message: str, **data: Any) -> SkillResult:
        return SkillResult(False, reason, message, data)


@dataclass
class SkillContext:
    """What a skill gets from its caller: whether the goal was cancelled, where feedback goes,
    and a wall-clock cap for any wait (a guard, never the normal way a skill ends)."""

    cancelled: Callable[[], bool] = lambda: False
    feedback: Callable[[dict[str, Any]], None] = lambda fb: None
    wall_cap: float = 120.0
