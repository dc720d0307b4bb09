"""Find people: look for a person (anyone but the operator, a named one, or one making a
gesture).

People seen go into the beliefs with their pose (`WorldModel.person_seen`); the person the
search was for is kept as `found` (a name, or a track id for someone not recognised) and
written to the output keys ``person`` / ``person_found`` when the state declares them, so
later states of the plan (approach, hand over) know whom to deal with.
"""

from __future__ import annotations

import logging
from typing import Any

from states.action_state import ActionState, Lazy
from states.skill_context import SkillContextProtocol
from world_model.arena import Pose2D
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
    """Look for ``name`` ("" for anyone) making ``gesture`` ("" for any) in ``room``."""

    def __init__(self, ctx: SkillContextProtocol, name: Lazy[str] = "", gesture: str = "",
                 room: Lazy[str] = "", **kwargs: Any) -> None:
        super().__init__(ctx, "find_people", **kwargs)
        self.name, self.gesture, self.room = self.reads(name), gesture, self.reads(room)
        self.found: str | None = None
        self._count = 0
        self._room = ""

    def make_goal(self) -> Any:
        self._room = str(self.resolve(self.room) or "")
        goal = self.action.Goal(name=str(self.resolve(self.name) or ""), gesture=self.gesture, room=self._room)
        # "him" or "her" after this search stands for the one it looks for: until an attempt
        # finds them nobody is found, not the person an earlier search found
        self.write(PERSON_FOUND_KEY, False)
        return goal

    def skip(self) -> str | None:
        """Succeed without looking when the named person was just seen within reach (the
        robot stands with them) in the room searched, making the gesture searched for."""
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
                or (self.gesture and item.attributes.get("gesture") != self.gesture)):
            return None
        self._found(item.name)
        return f"I am with {world.arena.display(item.name).title()}"

    def _wanted(self, det: Any) -> bool:
        # "a person" is someone other than the operator who asked: the operator, who stands
        # by the robot at the start, would otherwise be found at once, and the one the
        # command means never looked for
        wanted = str(self.resolve(self.name) or "")
        return (det.name == wanted if wanted else det.name != OPERATOR) and \
            (not self.gesture or det.gesture.replace(" ", "_") == self.gesture.replace(" ", "_")) and \
            (not self._room or not det.room or det.room == self._room)

    def check_result(self, result: Any) -> tuple[str, str] | None:
        people = [d for d in getattr(result, "detections", []) or [] if not d.kind or d.kind == "person"]
        if any(self._wanted(d) for d in people):
            return None
        where = f" in the {self._room.replace('_', ' ')}" if self._room else ""
        return Reason.NOT_FOUND, f"I see nobody I am looking for{where}"

    def on_success(self, result: Any) -> None:
        world, now = self.ctx.world, self.ctx.belief_time()
        self.found = None
        for det in getattr(result, "detections", []) or []:
            if det.kind and det.kind != "person":
                continue
            who = det.name
            if not who:
                self._count += 1
                who = f"person_{self._count}"
            yaw = 0.0
            robot = world.robot.pose
            if robot is not None:  # people face the robot that found them
                import math
                yaw = math.atan2(robot.y - det.y, robot.x - det.x)
            # perception says the gesture with spaces ("raising left arm"); beliefs hold the
            # canonical value (`world_model.attributes.Gesture`: raising_left_arm)
            attributes = {"gesture": "_".join(det.gesture.split())} if det.gesture.strip() else None
            try:
                world.person_seen(who, Pose2D(det.x, det.y, yaw), now, room=det.room or None,
                                  attributes=attributes)
            except WorldModelError as exc:
                log.warning("belief update person_seen(%s) refused: %s", who, exc)
                continue
            if self.found is None and self._wanted(det):
                self.found = who
        if self.found is not None:
            self._found(self.found)

    def _found(self, who: str) -> None:
        """``who`` is the person this search was for: the plan's person found."""
        self.found = who
        self.write(PERSON_KEY, who)
        self.write(PERSON_FOUND_KEY, True)
