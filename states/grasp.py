"""Grasp: close the gripper on an object within reach; the robot then believes it holds it."""

from __future__ import annotations

import logging
from typing import Any

from states.action_state import ActionState
from states.skill_context import SkillContextProtocol
from world_model.world import WorldModelError

log = logging.getLogger(__name__)


class GraspState(ActionState):
    """Grasp ``object_name``; on success the world model records it as taken."""

    def __init__(self, ctx: SkillContextProtocol, object_name: str, **kwargs: Any) -> None:
        super().__init__(ctx, "grasp", **kwargs)
        self.object_name = object_name

    def make_goal(self) -> Any:
        return self.action.Goal(object_name=self.object_name)

    def on_success(self, result: Any) -> None:
        held = getattr(result, "held_object", "") or self.object_name
        try:
            self.ctx.world.taken(held, self.ctx.belief_time())
        except WorldModelError as exc:
            log.warning("belief update taken(%s) refused: %s", held, exc)
