"""Say: speak a sentence (the simulator publishes it on /gpsr/speech/robot)."""

from __future__ import annotations

from typing import Any

from states.action_state import ActionState, Lazy
from states.skill_context import SkillContextProtocol


class SayState(ActionState):
    """Say ``text`` (a callable is evaluated when the state runs); a "speech" event is emitted.
    With ``skip_empty`` an empty sentence is not said: the state succeeds without a goal (a
    sentence that only some runs need, such as naming the hand when two objects were held)."""

    def __init__(self, ctx: SkillContextProtocol, text: Lazy[str], skip_empty: bool = False, **kwargs: Any) -> None:
        super().__init__(ctx, "say", **kwargs)
        self.text = self.reads(text)
        self.skip_empty = skip_empty

    def skip(self) -> str | None:
        if self.skip_empty and not str(self.resolve(self.text) or "").strip():
            return "nothing to say"
        return None

    def make_goal(self) -> Any:
        text = str(self.resolve(self.text) or "")
        self.ctx.emit("speech", "say", self.label, {"speaker": "robot", "text": text})
        return self.action.Goal(text=text)
