"""Find objects: look for objects with the head camera; what is seen goes into the beliefs.

Seen objects are recorded where they were seen (`WorldModel.seen_at`); a wanted object not
seen at the place searched is recorded as not found there (`WorldModel.not_found_at`), which
gives up the belief that it is there.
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


class FindObjectsState(ActionState):
    """Look for ``names`` (or a ``category``) at ``location`` (a placement or room, "" for any)."""

    def __init__(self, ctx: SkillContextProtocol, names: Lazy[list[str]] = (), category: str = "",  # type: ignore[assignment]
                 location: Lazy[str] = "", **kwargs: Any) -> None:
        super().__init__(ctx, "find_objects", **kwargs)
        self.names = self.reads(names)
        self.category = category
        self.location = self.reads(location)
        self._asked: tuple[list[str], str] = ([], "")

    def make_goal(self) -> Any:
        names = [str(n) for n in (self.resolve(self.names) or [])]
        location = str(self.resolve(self.location) or "")
        self._asked = (names, location)
        return self.action.Goal(names=names, category=self.category, location=location)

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
