"""Release: open the hand that holds an object, placing it on a placement or handing it over."""

from __future__ import annotations

import logging
from typing import Any

from states.action_state import ActionState, Lazy
from states.grasp import result_hand
from states.skill_context import SkillContextProtocol
from world_model.hands import Hand
from world_model.reasons import Reason
from world_model.world import WorldModelError

log = logging.getLogger(__name__)


class ReleaseState(ActionState):
    """Release ``object_name`` (from whichever hand holds it) onto ``location`` or to
    ``person`` ("operator" for the one who gave the command); the world model records where it
    went. Each field may be read when the state runs (the object a category search chose, the
    placement chosen in a room). After a success, `released` is the object let go, `placed_on`
    where it landed, `hand` the hand that let go and `held_with` what the robot believed it held
    just before (so a sentence can name the hand when it held two)."""

    def __init__(self, ctx: SkillContextProtocol, object_name: Lazy[str], location: Lazy[str] = "",
                 person: Lazy[str] = "", **kwargs: Any) -> None:
        super().__init__(ctx, "release", **kwargs)
        self.object_name = self.reads(object_name)
        self.location, self.person = self.reads(location), self.reads(person)
        self._target: tuple[str, str] = ("", "")
        self.released = ""
        self.placed_on = ""
        self.hand: Hand | None = None
        self.held_with: tuple[str, ...] = ()

    def make_goal(self) -> Any:
        self.released = str(self.resolve(self.object_name) or "")
        location, person = str(self.resolve(self.location) or ""), str(self.resolve(self.person) or "")
        self._target = (location, person)
        self.hand, self.held_with, self.placed_on = None, self.ctx.world.robot.holding, ""
        return self.action.Goal(object_name=self.released, location=location, person=person)

    def check_result(self, result: Any) -> tuple[str, str] | None:
        """A handover (no placement given) whose object landed on the floor did not hand it
        over: nobody took it."""
        location, _ = self._target
        if not location and str(getattr(result, "landed_on", "") or "") == "floor":
            thing = self.released.replace("_", " ") or "object"
            return Reason.SLIPPED, f"nobody took the {thing}: it fell on the floor"
        return None

    def on_success(self, result: Any) -> None:
        world, now = self.ctx.world, self.ctx.belief_time()
        obj = self.released
        self.hand = result_hand(result) or world.robot.hand_of(obj)
        location, person = self._target
        landed = str(getattr(result, "landed_on", "") or "")
        update, where = "", ""
        self.placed_on = landed or location
        try:
            if location:
                if landed and landed != "floor":
                    update, where = "placed_on", landed
                    world.placed_on(obj, landed, now)
            else:
                update, where = "handed_to", landed or person or "operator"
                world.handed_to(obj, where, now)
        except WorldModelError as exc:
            log.warning("belief update %s(%s, %s) refused: %s", update, obj, where, exc)
