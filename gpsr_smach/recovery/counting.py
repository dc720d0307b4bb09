"""A count from more than one view, as states: after the first look (from the place's stand
pose) the robot drives to other views of the place and counts again, and what any view saw
counts once (the world model merges the looks by position: `WorldModel.counted`, read back
by `world_model.queries.count_at`).

::

    <COUNT>_ATTEMPTS            the first look
    CHOOSE_VIEW                 another view left?  go -> GO_TO_OTHER_VIEW, done -> COUNTED
    GO_TO_OTHER_VIEW_ATTEMPTS   drive there (a view it cannot reach is left out)
    COUNT_AGAIN_ATTEMPTS        count from there, then CHOOSE_VIEW again

The views: for objects a lateral step along the placement (to the side the map leaves free)
and another side of it (`objects.lateral_steps`, `objects.other_sides`); for people the
drives that see the spots of the room the first look round missed
(`people.look_round_drives`).
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import smach_compat as smach
from gpsr_smach.recovery.objects import lateral_steps, other_sides
from gpsr_smach.recovery.people import look_round_drives, search_start
from states.action_state import PREEMPTED
from states.errors import GoalUnavailable
from states.navigate import NavTarget
from states.skill_context import SkillContextProtocol
from world_model.arena import Arena, Pose2D
from world_model.reasons import Reason

CHOOSE_VIEW, GO_TO_OTHER_VIEW, COUNT_AGAIN = "CHOOSE_VIEW", "GO_TO_OTHER_VIEW", "COUNT_AGAIN"
#: CHOOSE_VIEW's outcomes besides preempted: drive to another view, or the count is done.
GO, DONE = "go", "done"

#: Where the other views of a count are, from where the robot stands after its first look
#: (None: not known) and how many views there may be.
ViewPlan = Callable[[Pose2D | None, int], list[Pose2D]]


def object_count_views(arena: Arena, placement: str, slots: int) -> list[Pose2D]:
    """Up to ``slots`` other views of the objects on ``placement``: a lateral step to the side
    the map leaves free (what stands behind another object, or behind a box, shows from
    there), then another side of the furniture (else the other lateral step)."""
    loc = arena.locations[placement]
    steps, sides = lateral_steps(arena, loc), other_sides(arena, loc)
    return [steps[0], sides[0] if sides else steps[1]][:max(0, slots)]


def people_count_views(arena: Arena, room: str, robot: Pose2D | None, slots: int) -> list[Pose2D]:
    """Up to ``slots`` other views of the people in ``room`` after a look round from where
    the robot is (in the room, else its stand pose)."""
    start = search_start(arena, room, robot)
    if start is None:
        return []
    return [step.view.pose for step in look_round_drives(arena, room, start, slots)]


class CountViews:
    """The other views of one count: planned when the first look is done (from where the
    robot stands then), handed out one at a time by `ChooseView`, driven to by a navigate
    state whose target is `target`."""

    def __init__(self, ctx: SkillContextProtocol, plan: Callable[[Pose2D | None], list[Pose2D]]) -> None:
        self.ctx, self.plan = ctx, plan
        self._left: list[Pose2D] | None = None
        self._now: Pose2D | None = None

    def reset(self) -> None:
        """A new count starts: its views are planned again after its first look."""
        self._left, self._now = None, None

    def next(self) -> Pose2D | None:
        """The next view to count from (None: every view is done)."""
        if self._left is None:
            self._left = list(self.plan(self.ctx.world.robot.pose))
        self._now = self._left.pop(0) if self._left else None
        return self._now

    def target(self) -> NavTarget:
        if self._now is None:
            raise GoalUnavailable(Reason.INTERNAL, "no other view of the count was chosen")
        return NavTarget(pose=self._now, use_yaw=True, description="another view")


class ChooseView(smach.State):
    """CHOOSE_VIEW: another view to count from (``go``), or the count is done (``done``)."""

    def __init__(self, views: CountViews) -> None:
        smach.State.__init__(self, outcomes=[GO, DONE, PREEMPTED])
        self.views = views

    def execute(self, ud: Any) -> str:
        if self.preempt_requested():
            self.service_preempt()
            return PREEMPTED
        return GO if self.views.next() is not None else DONE
