"""Listen: hear what is said to the robot next; the text is kept as `heard` (and written to the
output key ``heard`` when the state declares it)."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from states.action_state import ActionState
from states.skill_context import SkillContextProtocol
from world_model.reasons import Reason

#: Output key: the words heard.
HEARD_KEY = "heard"


class ListenState(ActionState):
    """Listen for up to ``timeout`` sim seconds (0: the server's default), with ``expected``
    phrases as hints; the text heard is `heard`, and the output key ``heard`` when declared."""

    def __init__(self, ctx: SkillContextProtocol, timeout: float = 0.0, expected: tuple[str, ...] = (),
                 understood: Callable[[str], bool] | None = None, **kwargs: Any) -> None:
        super().__init__(ctx, "listen", **kwargs)
        self.timeout, self.expected = timeout, expected
        self.understood = understood
        self.heard = ""

    def make_goal(self) -> Any:
        self.heard = ""
        return self.action.Goal(timeout=float(self.timeout), expected=list(self.expected))

    def check_result(self, result: Any) -> tuple[str, str] | None:
        """Words that make no sense as the answer awaited (``understood`` says no) count as a
        failed hearing: the attempt is a speech-recognition failure and may be retried."""
        text = str(getattr(result, "text", "") or "")
        if self.understood is not None and not self.understood(text):
            return Reason.NOT_UNDERSTOOD, f"I did not understand '{text}'"
        return None

    def on_success(self, result: Any) -> None:
        self.heard = str(getattr(result, "text", "") or "")
        speaker = str(getattr(result, "speaker", "") or "")
        self.ctx.emit("speech", "listen", self.label, {"speaker": speaker or "operator", "text": self.heard})
        self.write(HEARD_KEY, self.heard)
