"""Guide a person: drive to a place with the person following.

How the person kept up (following, lagging far behind, stopped) and how far behind they were
at the end are written after every attempt to the output keys ``guided_state`` and
``guided_distance`` when the state declares them, so the plan can wait for the person, or
ask them to come along again, before another attempt.
"""

from __future__ import annotations

import logging
from typing import Any

from states.action_state import ActionState, Lazy
from states.skill_context import SkillContextProtocol
from world_model.world import WorldModelError

log = logging.getLogger(__name__)

#: Output keys: how the person kept up ("following", "lagging", "stopped"; "" when the skill
#: did not say), and their distance to the robot at the end (metres).
GUIDED_STATE_KEY, GUIDED_DISTANCE_KEY = "guided_state", "guided_distance"


class GuidePersonState(ActionState):
    """Guide ``person`` to ``place`` (either read when the state runs: the person found, the
    room the operator named); when they arrive, the beliefs put them there."""

    def __init__(self, ctx: SkillContextProtocol, place: Lazy[str], person: Lazy[str] = "", **kwargs: Any) -> None:
        super().__init__(ctx, "guide_person", **kwargs)
        self.place, self.person = self.reads(place), self.reads(person)
        #: How the person kept up in the last attempt, and how far behind they were.
        self.person_state = ""
        self.person_distance = 0.0
        self._who = ""
        self._to = ""

    def make_goal(self) -> Any:
        self._who = str(self.resolve(self.person) or "")
        self._to = str(self.resolve(self.place) or "")
        self.person_state, self.person_distance = "", 0.0
        return self.action.Goal(person=self._who, place=self._to)

    def execute(self, ud: Any) -> str:
        outcome = super().execute(ud)
        result = self.record.result
        if result is not None and not self.record.skipped:
            self.person_state = str(getattr(result, "person_state", "") or "")
            self.person_distance = float(getattr(result, "person_distance", 0.0) or 0.0)
        for key, value in ((GUIDED_STATE_KEY, self.person_state), (GUIDED_DISTANCE_KEY, self.person_distance)):
            if key in self.get_registered_output_keys():
                ud[key] = value
        return outcome

    def on_success(self, result: Any) -> None:
        if self._who and getattr(result, "person_arrived", False):
            world = self.ctx.world
            try:
                world.person_seen(self._who, None, self.ctx.belief_time(),
                                  room=world.arena.room_of(self._to), by_skill="guide_person")
            except WorldModelError as exc:
                log.warning("belief update person_seen(%s, %s) refused: %s", self._who, self._to, exc)
