"""Count people: how many people (matching a description) are in a room.

The people recognised by face go into the beliefs with what the look judged of them
(`WorldModel.person_seen`), and the look's count merges with the robot's earlier counts of
the same description there (`WorldModel.counted`: by position, each person once over every
viewpoint). The total is kept as `count` and written to the output key ``count`` when the
state declares it.
"""

from __future__ import annotations

import logging
from typing import Any

from states.action_state import ActionState, Lazy
from states.count_objects import COUNT_KEY
from states.errors import GoalUnavailable
from states.people import canonical, judged, standing_pose
from states.skill_context import SkillContextProtocol
from world_model.beliefs import Counted, Counting, Item
from world_model.reasons import Reason
from world_model.world import OPERATOR, WorldModelError

log = logging.getLogger(__name__)


class CountPeopleState(ActionState):
    """Count the people in ``room`` ("" for the room the robot is in) making ``gesture``, in
    ``posture``, wearing ``colour`` ``garment`` (each "" for any)."""

    def __init__(self, ctx: SkillContextProtocol, room: Lazy[str] = "", gesture: str = "", posture: str = "",
                 colour: str = "", garment: str = "", **kwargs: Any) -> None:
        super().__init__(ctx, "count_people", **kwargs)
        self.room = self.reads(room)
        self.gesture, self.posture, self.colour, self.garment = (canonical(v) for v in (gesture, posture, colour,
                                                                                          garment))
        #: The total counted by the last successful call (None before).
        self.count: int | None = None
        #: The belief time of the last successful call's look, and the count record it merged
        #: into (None when the beliefs refused it).
        self.looked_at: float | None = None
        self.merged: Item | None = None
        self._room = ""

    def make_goal(self) -> Any:
        world = self.ctx.world
        word = str(self.resolve(self.room) or "")
        room = world.arena.resolve(word) if word else (world.robot.room or "")
        if word and room not in world.arena.rooms:
            raise GoalUnavailable(Reason.INVALID_GOAL, f"I can only count the people in a room, "
                                                       f"not at the {world.arena.display(word)}")
        self._room = str(room or "")
        self.count, self.looked_at, self.merged = None, None, None
        return self.action.Goal(room=self._room, gesture=self.gesture, posture=self.posture, colour=self.colour,
                                garment=self.garment)

    def on_success(self, result: Any) -> None:
        world, now = self.ctx.world, self.ctx.belief_time()
        counted: list[Counted] = []
        for det in getattr(result, "detections", []) or []:
            if (det.kind and det.kind != "person") or det.name == OPERATOR:
                continue
            counted.append(Counted(str(det.name or ""), float(det.x), float(det.y)))
            if det.name:  # a stranger seen again would be a new track each look: only the count has them
                attributes = judged(det)
                try:
                    world.person_seen(det.name, standing_pose(world, det), now, room=det.room or None,
                                      by_skill="count_people", attributes=attributes or None,
                                      from_front=bool(det.from_front) if attributes else None)
                except WorldModelError as exc:
                    log.warning("belief update person_seen(%s) refused: %s", det.name, exc)
        total = len(counted)
        self.looked_at, self.merged = now, None
        if self._room:
            what = Counting.people(posture=self.posture, gesture=self.gesture, colour=self.colour, garment=self.garment)
            try:
                self.merged = world.counted(self._room, what, counted, now, by_skill="count_people")
                total = self.merged.num
            except WorldModelError as exc:
                log.warning("belief update counted(%s) refused: %s", self._room, exc)
        self.count = total
        self.write(COUNT_KEY, total)
