"""Follow a person: keep close to them until they stop or enter a room."""

from __future__ import annotations

import logging
from typing import Any

from states.action_state import ActionRecord, ActionState, Lazy
from states.skill_context import SkillContextProtocol
from world_model.arena import Pose2D
from world_model.reasons import Reason
from world_model.world import WorldModelError

log = logging.getLogger(__name__)


class FollowPersonState(ActionState):
    """Follow ``person`` ("" for the one in front) until they enter ``until_room`` ("" until
    they stop). Where the person was last seen goes into the beliefs; a person lost is so
    recorded."""

    def __init__(self, ctx: SkillContextProtocol, person: Lazy[str] = "", until_room: Lazy[str] = "",
                 **kwargs: Any) -> None:
        super().__init__(ctx, "follow_person", **kwargs)
        self.person, self.until_room = self.reads(person), self.reads(until_room)
        self._who = ""

    def make_goal(self) -> Any:
        self._who = str(self.resolve(self.person) or "")
        return self.action.Goal(person=self._who if self.ctx.world.arena.resolve(self._who) else "",
                                 until_room=str(self.resolve(self.until_room) or ""))

    def on_success(self, result: Any) -> None:
        if not self._who:
            return
        try:
            self.ctx.world.person_seen(self._who, Pose2D(result.person_x, result.person_y),
                                       self.ctx.belief_time(), room=result.final_room or None,
                                       by_skill="follow_person")
        except WorldModelError as exc:
            log.warning("belief update person_seen(%s) refused: %s", self._who, exc)

    def on_failure(self, record: ActionRecord) -> None:
        if self._who and record.reason in (Reason.NOT_FOUND, Reason.TIMEOUT):
            try:
                self.ctx.world.person_lost(self._who, self.ctx.belief_time())
            except WorldModelError as exc:
                log.warning("belief update person_lost(%s) refused: %s", self._who, exc)
