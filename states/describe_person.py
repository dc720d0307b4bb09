"""Describe a person: look at one person for a few frames and judge their name (by face),
posture, gesture and clothes.

What the look judged goes into the beliefs with its evidence (`WorldModel.person_seen`:
which skill, when, from where, and whether the person faced the camera: from behind, the
clothes may be misjudged). The description is kept as `described` and written to the output
key ``described`` (and ``person``, the one described) when the state declares them, so a
later state can say it.
"""

from __future__ import annotations

import logging
from typing import Any

from states.action_state import ActionRecord, ActionState, Lazy
from states.find_people import PERSON_KEY
from states.people import judged, standing_pose
from states.skill_context import SkillContextProtocol
from world_model.queries import person_description
from world_model.reasons import Reason
from world_model.world import WorldModelError

log = logging.getLogger(__name__)

#: Output key: the description of the person described (a dict, see `DescribePersonState`).
DESCRIBED_KEY = "described"


class DescribePersonState(ActionState):
    """Describe ``person`` (a name or a track id: the camera aims where the robot believes
    they are; "" or a person whose place is unknown: the nearest person in view).

    `described` is ``{"person", "posture", "gesture", "colour", "garment", "from_front",
    "text"}``: who was described (their name, the track id given, or a new one), what was
    judged ("" where not), and the description as said ("a person I don't know, sitting,
    wearing a red jacket")."""

    def __init__(self, ctx: SkillContextProtocol, person: Lazy[str] = "", **kwargs: Any) -> None:
        super().__init__(ctx, "describe_person", **kwargs)
        self.person = self.reads(person)
        self.described: dict[str, Any] | None = None
        self._who = ""
        self._aimed = False

    def make_goal(self) -> Any:
        self._who = str(self.resolve(self.person) or "")
        self.described = None
        pose = self.ctx.world.pose_of(self._who) if self._who else None
        self._aimed = pose is not None
        if pose is None:
            return self.action.Goal(use_point=False)
        return self.action.Goal(use_point=True, x=float(pose.x), y=float(pose.y))

    def check_result(self, result: Any) -> tuple[str, str] | None:
        """A named person asked for whose face shows someone else's is not the one described."""
        arena = self.ctx.world.arena
        seen = str(getattr(getattr(result, "person", None), "name", "") or "")
        if self._who in arena.people and seen and seen != self._who:
            return Reason.NOT_FOUND, f"I see {arena.display(seen).title()}, not {arena.display(self._who).title()}"
        return None

    def on_success(self, result: Any) -> None:
        world = self.ctx.world
        det = result.person
        who = det.name or self._who or world.new_track()
        attributes = judged(det)
        try:
            world.person_seen(who, standing_pose(world, det), self.ctx.belief_time(), room=det.room or None,
                              by_skill="describe_person", attributes=attributes,
                              from_front=bool(det.from_front))
        except WorldModelError as exc:
            log.warning("belief update person_seen(%s) refused: %s", who, exc)
            return
        self.described = {"person": who, **{k: attributes.get(k, "") for k in ("posture", "gesture", "colour", "garment")},
                          "from_front": bool(det.from_front), "text": person_description(world, who)}
        self.write(DESCRIBED_KEY, self.described)
        self.write(PERSON_KEY, who)

    def on_failure(self, record: ActionRecord) -> None:
        """Nobody where the robot believed the person was: it has lost sight of them."""
        if not (self._aimed and record.reason == Reason.NOT_FOUND):
            return
        try:
            self.ctx.world.person_lost(self._who, self.ctx.belief_time(), by_skill="describe_person")
        except WorldModelError as exc:
            log.warning("belief update person_lost(%s) refused: %s", self._who, exc)
