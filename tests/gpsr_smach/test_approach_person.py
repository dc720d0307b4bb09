"""The approach to a person (go_to_person): the spot the world model chooses (free, reachable,
nearer them than anyone else around, facing them), and after a failed attempt the next of
their approach spots, so that a spot the robot could not reach is not tried again. Built on
the fake context, no ROS."""

from __future__ import annotations

import math
from types import SimpleNamespace
from typing import Any

from gpsr_smach.behaviours import Behaviours
from gpsr_smach.decomposition import Subtask
from gpsr_smach.plan_context import PlanContext, TaskRun
from gpsr_smach.subtasks import BuildEnv, PlanKey, build
from states.action_state import ATTEMPT_KEY, FromUserdata
from states.navigate import NavigateState
from tests.gpsr_smach.test_compiler_plans import FakeContext
from world_model.arena import Pose2D, load_arena
from world_model.world import WorldModel


def _approach(world: WorldModel, who: str) -> NavigateState:
    task = SimpleNamespace(step=1, action_type="meet_person", params=[])
    env = BuildEnv(FakeContext(world), Behaviours(), PlanContext([task]), TaskRun(task, "STEP_1_MEET_PERSON"))
    _label, state = build(env, Subtask("go_to_person", (who,)))
    return next(c for c in state.get_children().values() if isinstance(c, NavigateState))  # type: ignore[attr-defined]


def _target(leaf: NavigateState, attempt: int) -> Any:
    assert isinstance(leaf.target, FromUserdata)
    return leaf.target.read({PlanKey.PERSON: None, ATTEMPT_KEY: attempt})


def test_each_attempt_after_a_failed_one_goes_to_the_next_spot_round_the_person() -> None:
    arena = load_arena("leipzig_2016")
    world = WorldModel(arena)
    anna = arena.people["anna"].pose.point  # between the kitchen table and the walls
    world.person_seen("anna", Pose2D(anna[0], anna[1], math.atan2(5.3 - anna[1], 3.0 - anna[0])), 10.0)
    leaf = _approach(world, "anna")
    assert ATTEMPT_KEY in leaf.get_registered_input_keys()
    # the stand pose first, then every other approach spot in turn
    stand = world.stand_pose_of("anna")
    spots = [stand] + [p for p in world.approach_poses_of("anna") if p != stand]
    assert len(spots) >= 2
    first, second = _target(leaf, 1), _target(leaf, 2)
    assert first.pose == stand and first.use_yaw
    assert second.pose == spots[1] and second.pose != first.pose
    assert _target(leaf, len(spots) + 1).pose == spots[0]  # round again
