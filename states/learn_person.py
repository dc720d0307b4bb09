"""Learn a person: remember the face of the person in front under the name they told, so the
robot recognises them from then on.

The beliefs follow: the person the robot was talking to, when it knew them only by a track
id (``person``, e.g. the person a search found), becomes the named person, the track's
sightings merged into theirs (`WorldModel.person_named`, the name's evidence: told); what
the skill's look judged of them is believed too. The name is written to the output key
``person`` when the state declares it.
"""

from __future__ import annotations

import logging
from typing import Any

from states.action_state import ActionState, Lazy
from states.errors import GoalUnavailable
from states.find_people import PERSON_KEY
from states.people import canonical, judged, standing_pose
from states.skill_context import SkillContextProtocol
from world_model.reasons import Reason
from world_model.world import OPERATOR, WorldModelError

log = logging.getLogger(__name__)


class LearnPersonState(ActionState):
    """Learn the person in front as ``name`` (read when the state runs: the name heard);
    ``person`` is who the robot believes it talks to ("" for nobody in particular)."""

    def __init__(self, ctx: SkillContextProtocol, name: Lazy[str], person: Lazy[str] = "", **kwargs: Any) -> None:
        super().__init__(ctx, "learn_person", **kwargs)
        self.name, self.person = self.reads(name), self.reads(person)
        #: The name the last successful call learnt ("" before).
        self.learnt = ""
        self._name = ""
        self._track = ""

    def make_goal(self) -> Any:
        arena = self.ctx.world.arena
        said = str(self.resolve(self.name) or "")
        name = arena.resolve(said) or canonical(said)
        if not name or name == OPERATOR:
            raise GoalUnavailable(Reason.INVALID_GOAL, "I have no name to remember")
        if arena.kind_of(name) not in (None, "person"):
            raise GoalUnavailable(Reason.INVALID_GOAL, f"{arena.display(name)} is not a person's name")
        self._name = name
        self._track = str(self.resolve(self.person) or "")
        return self.action.Goal(name=name)

    def on_success(self, result: Any) -> None:
        world, now = self.ctx.world, self.ctx.belief_time()
        name, track = self._name, self._track
        # the robot knew them only by a track: that track is now this name
        stranger = track and track != name and track not in world.arena.people and world.item(track) is not None
        try:
            world.person_named(track if stranger else "", name, now)
        except WorldModelError as exc:
            log.warning("belief update person_named(%s, %s) refused: %s", track, name, exc)
        det = getattr(result, "person", None)
        if det is not None and (det.x or det.y):
            attributes = judged(det)
            try:
                world.person_seen(name, standing_pose(world, det), now, room=det.room or None, by_skill="learn_person",
                                  attributes=attributes or None, from_front=bool(det.from_front) if attributes else None)
            except WorldModelError as exc:
                log.warning("belief update person_seen(%s) refused: %s", name, exc)
        self.learnt = name
        self.write(PERSON_KEY, name)
