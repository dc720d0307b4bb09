"""Recovery of a guide whose person stopped or fell behind, as states: go back to them, ask
them to come along again, then guide again (the next attempt of the budget).

::

    GUIDE_PERSON_ATTEMPTS
      GUIDE_PERSON        PERSON_STOPPED / PERSON_LAGGING -> RETRY -> CHOOSE_RECOVERY
      GO_BACK_TO_PERSON   drive back towards them (they walked behind the robot)
      ASK_TO_COME_ALONG   "Please come along with me to the bedroom." -> GUIDE_PERSON

Any other failure (the way blocked, nobody to guide) is not mended by asking again: the
call ends with it.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

from gpsr_smach.recovery.objects import is_free_spot
from states.action_state import ActionRecord, Lazy
from states.attempts import RecoveryStep
from states.errors import GoalUnavailable
from states.guide_person import GuidePersonState
from states.navigate import NavigateState, NavTarget
from states.say import SayState
from states.skill_context import SkillContextProtocol
from world_model.arena import Arena, Pose2D
from world_model.reasons import Reason

GO_BACK_TO_PERSON, ASK_TO_COME_ALONG = "GO_BACK_TO_PERSON", "ASK_TO_COME_ALONG"
#: The failures of a guide after which asking the person again helps.
ASK_AGAIN_REASONS = frozenset({Reason.PERSON_STOPPED, Reason.PERSON_LAGGING})
#: How far short of the person (m) the robot stops when it goes back to them, and the step
#: (m) it comes nearer by when the map says a spot is not free.
COME_BACK_TO = 1.0
BACK_STEP = 0.25


def back_to_person(arena: Arena, robot: Pose2D, behind: float) -> Pose2D:
    """Where the robot stands to ask again: on the way it came (the person walked behind it,
    ``behind`` metres back at the end), `COME_BACK_TO` short of them and facing them; nearer
    along that way when the map says the spot is not free, where it is when none is."""
    yaw = math.atan2(-math.sin(robot.yaw), -math.cos(robot.yaw))
    d = max(0.0, behind - COME_BACK_TO)
    while d > 1e-6:
        point = (robot.x + d * math.cos(yaw), robot.y + d * math.sin(yaw))
        if is_free_spot(arena, point):
            return Pose2D(point[0], point[1], yaw)
        d -= BACK_STEP
    return Pose2D(robot.x, robot.y, yaw)


class ComeAlongAgain:
    """Recovery of a guide (``guide``, its leaf) whose person stopped or lagged: go back to
    them (from the robot's pose and how far behind the skill said they were), say ``ask``
    (the place is read when it runs: a marker names the room the operator said), and guide
    again. A failed drive back still asks: the person may hear it from there."""

    keys: tuple[str, ...] = ()

    def __init__(self, ctx: SkillContextProtocol, guide: GuidePersonState, ask: Lazy[str]) -> None:
        self.ctx, self.guide, self.ask = ctx, guide, ask
        self._back: Pose2D | None = None

    def steps(self) -> list[RecoveryStep]:
        return [RecoveryStep(GO_BACK_TO_PERSON, NavigateState(self.ctx, self._target, label=GO_BACK_TO_PERSON),
                             then=ASK_TO_COME_ALONG),
                RecoveryStep(ASK_TO_COME_ALONG, SayState(self.ctx, self.ask, label=ASK_TO_COME_ALONG))]

    def _target(self) -> NavTarget:
        if self._back is None:
            raise GoalUnavailable(Reason.NOT_FOUND, "I do not know where the person stopped")
        return NavTarget(pose=self._back, use_yaw=True, description="the person I guide")

    def reset(self) -> None:
        self._back = None

    def choose(self, attempt: int, record: ActionRecord, ud: Any) -> str | None:
        robot = self.ctx.world.robot.pose
        if robot is None:
            return ASK_TO_COME_ALONG
        self._back = back_to_person(self.ctx.world.arena, robot, self.guide.person_distance)
        return GO_BACK_TO_PERSON

    def budget(self, attempts: int) -> Callable[[], int]:
        """The guide's budget: ``attempts`` after a stop or a lag, one after anything else."""
        def now() -> int:
            return attempts if self.guide.record.reason in ASK_AGAIN_REASONS else 1
        return now
