"""Find objects: look for objects with the head camera; what is seen goes into the beliefs.

Seen objects are recorded where they were seen (`WorldModel.seen_at`); a wanted object not
seen at the place searched is recorded as not found there (`WorldModel.not_found_at`), which
gives up the belief that it is there.

A search for any object of a category ("find a snacks") succeeds only when one of it is seen
at the place searched; the nearest such is the object chosen (`chosen`), written to the
output key ``chosen`` (category -> object) when the state declares it, so the states after
it (reach, grasp, and the release of a later task) act on that object.
"""

from __future__ import annotations

import logging
from typing import Any

from states.action_state import ActionRecord, ActionState, Lazy
from states.skill_context import SkillContextProtocol
from world_model.arena import Pose2D
from world_model.reasons import Reason
from world_model.world import WorldModelError

log = logging.getLogger(__name__)

#: Userdata key: the object chosen for each category searched (category -> object name).
CHOSEN_KEY = "chosen"


class FindObjectsState(ActionState):
    """Look for ``names`` (or any object of ``category``) at ``location`` (a placement or
    room, "" for any)."""

    def __init__(self, ctx: SkillContextProtocol, names: Lazy[list[str]] = (), category: str = "",  # type: ignore[assignment]
                 location: Lazy[str] = "", **kwargs: Any) -> None:
        super().__init__(ctx, "find_objects", **kwargs)
        self.names = self.reads(names)
        self.category = category
        self.location = self.reads(location)
        self._asked: tuple[list[str], str] = ([], "")
        #: The object of ``category`` the last successful search chose (None: none yet).
        self.chosen: str | None = None
        if category and CHOSEN_KEY in self.get_registered_output_keys():
            self.register_input_keys([CHOSEN_KEY])  # the choices of earlier tasks are kept

    def make_goal(self) -> Any:
        names = [str(n) for n in (self.resolve(self.names) or [])]
        location = str(self.resolve(self.location) or "")
        self._asked = (names, location)
        self.chosen = None
        return self.action.Goal(names=names, category=self.category, location=location)

    def _choice(self, result: Any) -> str | None:
        """The nearest object of the category seen at the place searched (detections come
        nearest first); at a placement it must stand on it, in a room be in it."""
        world, (_, location) = self.ctx.world, self._asked
        arena = world.arena
        for det in getattr(result, "detections", []) or []:
            if (det.kind and det.kind != "object") or not det.name or det.name in world.robot.holding:
                continue
            spec = arena.objects.get(det.name)
            if (det.category or (spec.category if spec is not None else "")) != self.category:
                continue
            if location in arena.locations and det.location != location:
                continue
            if location in arena.rooms and det.room and det.room != location:
                continue
            return str(det.name)
        return None

    def check_result(self, result: Any) -> tuple[str, str] | None:
        """A category search that saw one of it elsewhere only (on the next table) did not
        find one where it looked."""
        if not self.category or self._asked[0] or self._choice(result) is not None:
            return None
        where = self._asked[1]
        at = f" on the {where.replace('_', ' ')}" if where else ""
        return Reason.NOT_FOUND, f"I see no {self.category.replace('_', ' ')}{at}"

    def _record_detections(self, result: Any) -> set[str]:
        world, now = self.ctx.world, self.ctx.belief_time()
        held = world.robot.holding
        seen: set[str] = set()
        for det in getattr(result, "detections", []) or []:
            if det.kind and det.kind != "object":
                continue
            if det.name in held and not det.location:
                continue  # the object in the robot's own hand, in view: on no placement
            place = det.location or det.room or self._asked[1]
            if not det.name or not place:
                continue
            try:
                world.seen_at(det.name, place, now, pose=Pose2D(det.x, det.y))
                seen.add(det.name)
            except WorldModelError as exc:
                log.warning("belief update seen_at(%s, %s) refused: %s", det.name, place, exc)
        return seen

    def on_success(self, result: Any) -> None:
        self._record_detections(result)
        if self.category and not self._asked[0]:
            self.chosen = self._choice(result)
            if self.chosen is not None and self._ud is not None and CHOSEN_KEY in self.get_registered_output_keys():
                before = self._ud[CHOSEN_KEY] if CHOSEN_KEY in self.get_registered_input_keys() else None
                self.write(CHOSEN_KEY, {**dict(before or {}), self.category: self.chosen})

    def on_failure(self, record: ActionRecord) -> None:
        seen = self._record_detections(record.result) if record.result is not None else set()
        names, location = self._asked
        if not location or record.reason != Reason.NOT_FOUND:
            return
        for name in names:
            if name not in seen:
                try:
                    self.ctx.world.not_found_at(name, location, self.ctx.belief_time())
                except WorldModelError as exc:
                    log.warning("belief update not_found_at(%s, %s) refused: %s", name, location, exc)
