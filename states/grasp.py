"""Grasp: close a hand on an object within reach; the robot then believes that hand holds it."""

from __future__ import annotations

import logging
from typing import Any

from states.action_state import ActionState, Lazy
from states.skill_context import SkillContextProtocol
from world_model.hands import Hand
from world_model.world import WorldModelError

log = logging.getLogger(__name__)


def result_hand(result: Any) -> Hand | None:
    """The hand a Grasp or Release result names (None: it names none, or an older server)."""
    word = str(getattr(result, "hand", "") or "")
    return Hand(word) if word in tuple(Hand) else None


class GraspState(ActionState):
    """Grasp ``object_name`` (read when the state runs when lazy: the object a category
    search chose) with ``hand`` (None: any free hand, the server's choice); on success the
    world model records it as taken, in the hand the result names."""

    def __init__(self, ctx: SkillContextProtocol, object_name: Lazy[str], hand: Hand | None = None,
                 **kwargs: Any) -> None:
        super().__init__(ctx, "grasp", **kwargs)
        self.object_name = self.reads(object_name)
        self.hand = hand
        self._asked = ""

    def make_goal(self) -> Any:
        self._asked = str(self.resolve(self.object_name) or "")
        return self.action.Goal(object_name=self._asked, hand=str(self.hand or ""))

    def on_success(self, result: Any) -> None:
        held = getattr(result, "held_object", "") or self._asked
        try:
            self.ctx.world.taken(held, self.ctx.belief_time(), hand=result_hand(result))
        except WorldModelError as exc:
            log.warning("belief update taken(%s) refused: %s", held, exc)
