"""Count objects: how many objects (of a category) stand on a placement.

The objects recognised go into the beliefs where they stand (`WorldModel.seen_at`), and the
look's count merges with the robot's earlier counts of the same there
(`WorldModel.counted`: by position, each object once over every viewpoint). The total is
kept as `count` and written to the output key ``count`` when the state declares it.
"""

from __future__ import annotations

import logging
from typing import Any

from states.action_state import ActionState, Lazy
from states.errors import GoalUnavailable
from states.skill_context import SkillContextProtocol
from world_model.arena import Pose2D
from world_model.beliefs import Counted, Counting, Item
from world_model.reasons import Reason
from world_model.world import WorldModelError

log = logging.getLogger(__name__)

#: Output key: how many the robot counted (over every look at the place).
COUNT_KEY = "count"


class CountObjectsState(ActionState):
    """Count the objects of ``category`` ("" for any) on ``placement``."""

    def __init__(self, ctx: SkillContextProtocol, placement: Lazy[str], category: Lazy[str] = "",
                 **kwargs: Any) -> None:
        super().__init__(ctx, "count_objects", **kwargs)
        self.placement, self.category = self.reads(placement), self.reads(category)
        #: The total counted by the last successful call (None before).
        self.count: int | None = None
        #: The belief time of the last successful call's look, and the count record it merged
        #: into (None when the beliefs refused it).
        self.looked_at: float | None = None
        self.merged: Item | None = None
        self._asked = ("", "")

    def make_goal(self) -> Any:
        arena = self.ctx.world.arena
        word, what = str(self.resolve(self.placement) or ""), str(self.resolve(self.category) or "")
        placement = arena.resolve(word)
        if placement not in arena.locations:
            raise GoalUnavailable(Reason.INVALID_GOAL, f"I can only count what stands on a placement, "
                                                       f"not on the {arena.display(word or 'nothing')}")
        category = arena.resolve(what) if what else ""
        if what and category not in arena.categories:
            raise GoalUnavailable(Reason.INVALID_GOAL, f"I know no kind of objects called {arena.display(what)}")
        assert placement is not None and category is not None
        self._asked = (placement, category)
        self.count, self.looked_at, self.merged = None, None, None
        return self.action.Goal(placement=placement, category=category)

    def on_success(self, result: Any) -> None:
        world, now = self.ctx.world, self.ctx.belief_time()
        placement, category = self._asked
        counted: list[Counted] = []
        for det in getattr(result, "detections", []) or []:
            if (det.kind and det.kind != "object") or (det.location and det.location != placement):
                continue
            counted.append(Counted(str(det.name or ""), float(det.x), float(det.y)))
            if det.name:
                try:
                    world.seen_at(det.name, placement, now, pose=Pose2D(det.x, det.y), by_skill="count_objects")
                except WorldModelError as exc:
                    log.warning("belief update seen_at(%s, %s) refused: %s", det.name, placement, exc)
        self.looked_at, self.merged = now, None
        try:
            self.merged = world.counted(placement, Counting.objects(category), counted, now, by_skill="count_objects")
            total = self.merged.num
        except WorldModelError as exc:
            log.warning("belief update counted(%s) refused: %s", placement, exc)
            total = len(counted)
        self.count = total
        self.write(COUNT_KEY, total)
