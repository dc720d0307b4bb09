"""Recovery of a listen not heard or not understood, as a state: say so and ask again."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from states.action_state import ActionRecord
from states.attempts import RecoveryStep
from states.say import SayState
from states.skill_context import SkillContextProtocol


class AskAgain:
    """Recovery of a listen whose answer was not heard or not understood: say so and ask
    again, so that the person answers anew (listening again in silence would hear nothing).
    When the robot cannot even say it, the call gives up. ``sorry`` words the apology for a
    failure's reason code (the plan's phrases: recoveries do not import the plan core)."""

    keys: tuple[str, ...] = ()

    def __init__(self, ctx: SkillContextProtocol, question: str, sorry: Callable[[str], str]) -> None:
        self.ctx, self.question, self.sorry = ctx, question, sorry
        self._sorry = ""

    def steps(self) -> list[RecoveryStep]:
        say = SayState(self.ctx, lambda: f"{self._sorry} {self.question}", label="ASK_AGAIN")
        return [RecoveryStep("ASK_AGAIN", say, needed=True)]

    def reset(self) -> None:
        self._sorry = ""

    def choose(self, attempt: int, record: ActionRecord, ud: Any) -> str | None:
        self._sorry = self.sorry(record.reason)
        return "ASK_AGAIN"
