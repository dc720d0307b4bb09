"""Guide a person: drive to a place with the person following."""

from __future__ import annotations

import logging
from typing import Any

from states.action_state import ActionState, Lazy
from states.skill_context import SkillContextProtocol
from world_model.world import WorldModelError

log = logging.getLogger(__name__)


class GuidePersonState(ActionState):
    """Guide ``person`` to ``place`` (either read when the state runs: the person found, the
    room the operator named); when they arrive, the beliefs put them there."""

    def __init__(self, ctx: SkillContextProtocol, place: Lazy[str], person: Lazy[str] = "", **kwargs: Any) -> None:
        super().__init__(ctx, "guide_person", **kwargs)
        self.place, self.person = self.reads(place), self.reads(person)
        self._who = ""
        self._to = ""

    def make_goal(self) -> Any:
        self._who = str(self.resolve(self.person) or "")
        self._to = str(self.resolve(self.place) or "")
        return self.action.Goal(person=self._who, place=self._to)

    def on_success(self, result: Any) -> None:
        if self._who and getattr(result, "person_arrived", False):
            world = self.ctx.world
            try:
                world.person_seen(self._who, None, self.ctx.belief_time(),
                                  room=world.arena.room_of(self._to), by_skill="guide_person")
            except WorldModelError as exc:
                log.warning("belief update person_seen(%s, %s) refused: %s", self._who, self._to, exc)
