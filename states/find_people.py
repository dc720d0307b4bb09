"""Find people: look for a person (anyone but the operator, a named one, or one of a
description: gesture, posture, clothes).

People seen go into the beliefs with their pose and what the look judged of them (posture,
gesture, colour, garment, each with its evidence and whether it was judged from the front:
`WorldModel.person_seen`); the person the search was for is kept as `found` (a name, or a
track id for someone not recognised) and written to the output keys ``person`` /
``person_found`` when the state declares them, so later states of the plan (approach, hand
over) know whom to deal with.
"""

from __future__ import annotations

import logging
from typing import Any

from states.action_state import ActionState, Lazy
from states.people import canonical, judged, matches, standing_pose
from states.skill_context import SkillContextProtocol
from world_model.beliefs import SEEN
from world_model.reasons import Reason
from world_model.world import OPERATOR, WorldModelError

log = logging.getLogger(__name__)

#: Output keys: the person found (a name or a track id), and that one was.
PERSON_KEY, PERSON_FOUND_KEY = "person", "person_found"
#: A named person the robot saw this close (metres), this recently (sim seconds), is not
#: searched for again: the robot is with them (it just handed them something, or talked to
#: them), and at that distance their face is above the camera's view.
WITH_PERSON_M, WITH_PERSON_S = 1.3, 60.0


class FindPeopleState(ActionState):
    """Look for ``name`` ("" for anyone) making ``gesture``, in ``posture``, wearing ``colour``
    ``garment`` (each "" for any) in ``room``."""

    def __init__(self, ctx: SkillContextProtocol, name: Lazy[str] = "", gesture: str = "",
                 room: Lazy[str] = "", posture: str = "", colour: str = "", garment: str = "",
                 stranger_too: bool = False, **kwargs: Any) -> None:
        super().__init__(ctx, "find_people", **kwargs)
        #: Also take someone whose face is in view but not recognised (who may be ``name``: a
        #: person to get to know), the named one first when both are seen.
        self.stranger_too = stranger_too
        self.name, self.gesture, self.room = self.reads(name), gesture, self.reads(room)
        self.posture, self.colour, self.garment = posture, colour, garment
        #: What the person searched for looks like (canonical values; only those asked for).
        self.description = {key: canonical(value) for key, value in
                            (("gesture", gesture), ("posture", posture), ("colour", colour), ("garment", garment))
                            if value}
        self.found: str | None = None
        self._room = ""

    def make_goal(self) -> Any:
        self._room = str(self.resolve(self.room) or "")
        goal = self.action.Goal(name="" if self.stranger_too else str(self.resolve(self.name) or ""),
                                gesture=self.gesture,
                                posture=self.posture, colour=self.colour, garment=self.garment, room=self._room)
        # "him" or "her" after this search stands for the one it looks for: until an attempt
        # finds them nobody is found, not the person an earlier search found
        self.write(PERSON_FOUND_KEY, False)
        return goal

    def skip(self) -> str | None:
        """Succeed without looking when the named person was just seen within reach (the
        robot stands with them) in the room searched, as described."""
        who = str(self.resolve(self.name) or "")
        world = self.ctx.world
        item = world.item(who) if who and who != OPERATOR else None
        robot = world.robot.pose
        if (item is None or robot is None or item.pose is None or not item.known
                or item.provenance.source != SEEN or item.provenance.time is None):
            return None
        room = str(self.resolve(self.room) or "")
        if (robot.distance_to(item.pose) > WITH_PERSON_M
                or self.ctx.belief_time() - item.provenance.time > WITH_PERSON_S
                or (room and item.room and item.room != room)
                or any(item.attributes.get(key) != value for key, value in self.description.items())):
            return None
        self._found(item.name)
        return f"I am with {world.arena.display(item.name).title()}"

    def _wanted(self, det: Any) -> bool:
        # "a person" is someone other than the operator who asked: the operator, who stands
        # by the robot at the start, would otherwise be found at once, and the one the
        # command means never looked for
        wanted = str(self.resolve(self.name) or "")
        # a stranger: a face in view that the robot does not recognise (not just a back)
        stranger = self.stranger_too and not det.name and bool(getattr(det, "face_visible", False))
        who = (det.name == wanted or stranger) if wanted else det.name != OPERATOR
        return who and matches(det, self.description) and (not self._room or not det.room or det.room == self._room)

    def check_result(self, result: Any) -> tuple[str, str] | None:
        people = [d for d in getattr(result, "detections", []) or [] if not d.kind or d.kind == "person"]
        if any(self._wanted(d) for d in people):
            return None
        where = f" in the {self._room.replace('_', ' ')}" if self._room else ""
        return Reason.NOT_FOUND, f"I see nobody I am looking for{where}"

    def on_success(self, result: Any) -> None:
        world, now = self.ctx.world, self.ctx.belief_time()
        self.found = None
        found_by_name = False
        for det in getattr(result, "detections", []) or []:
            if det.kind and det.kind != "person":
                continue
            who = det.name or world.new_track()
            attributes = judged(det)
            try:
                world.person_seen(who, standing_pose(world, det), now, room=det.room or None,
                                  attributes=attributes or None,
                                  from_front=bool(det.from_front) if attributes else None)
            except WorldModelError as exc:
                log.warning("belief update person_seen(%s) refused: %s", who, exc)
                continue
            # the first one wanted, a named one before a stranger (not the last named one seen)
            if self._wanted(det) and (self.found is None or (det.name and not found_by_name)):
                self.found, found_by_name = who, bool(det.name)
        if self.found is not None:
            self._found(self.found)

    def _found(self, who: str) -> None:
        """``who`` is the person this search was for: the plan's person found."""
        self.found = who
        self.write(PERSON_KEY, who)
        self.write(PERSON_FOUND_KEY, True)
