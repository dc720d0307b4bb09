"""Asking a guided person to come along again: with a budget of attempts, a guide whose
person stopped or fell behind goes back to them (GO_BACK_TO_PERSON), asks them along
(ASK_TO_COME_ALONG) and guides again; any other failure, or recovery off, ends the guide
with its reason. The machines run on the fake in-process skill servers
(tests/states/conftest.py)."""

from __future__ import annotations

import math
from types import SimpleNamespace
from typing import Any

import pytest

import smach_compat as smach
from gpsr_smach.behaviours import Behaviours
from gpsr_smach.compiler import PlanCompiler
from gpsr_smach.decomposition import Subtask
from gpsr_smach.plan_context import PlanContext, TaskRun
from gpsr_smach.recovery.guiding import COME_BACK_TO, back_to_person
from gpsr_smach.subtasks import BuildEnv, PlanKey, build
from interpretation.tasks import TaskList
from states.action_state import STEP_KEY
from states.guide_person import GuidePersonState
from tests.gpsr_smach.test_compiler_plans import FakeContext
from world_model.arena import Pose2D, load_arena
from world_model.world import WorldModel

OFF = Behaviours.from_params({"recovery": False})
RECOVERY = ["GUIDE_PERSON", "RETRY", "CHOOSE_RECOVERY", "GO_BACK_TO_PERSON", "ASK_TO_COME_ALONG"]


def env_with(ctx: Any, behaviours: Behaviours) -> BuildEnv:
    task = SimpleNamespace(step=1, action_type="guide_person", params=[])
    return BuildEnv(ctx, behaviours, PlanContext([task]), TaskRun(task, "STEP_1_GUIDE_PERSON"))


def fake_ctx() -> Any:
    return FakeContext(WorldModel(load_arena("leipzig_2016")))


# ---------------------------------------------------------------------------- the machines


def test_with_recovery_the_guide_can_ask_again() -> None:
    _, guide = build(env_with(fake_ctx(), Behaviours()), Subtask("guide", ("anna", "bedroom")))
    assert list(guide.get_children()) == ["SAY_FOLLOW_ME", "GUIDE_PERSON_ATTEMPTS"]
    call = guide.get_children()["GUIDE_PERSON_ATTEMPTS"]
    assert list(call.get_children()) == RECOVERY
    ask = call.get_children()["ASK_TO_COME_ALONG"]
    assert ask.resolve(ask.text) == "Please come along with me to the bedroom."


@pytest.mark.parametrize("behaviours", [OFF, Behaviours(retries=False)])
def test_without_recovery_the_guide_is_one_call(behaviours: Behaviours) -> None:
    _, guide = build(env_with(fake_ctx(), behaviours), Subtask("guide", ("anna", "bedroom")))
    assert list(guide.get_children()) == ["SAY_FOLLOW_ME", "GUIDE_PERSON"]
    assert isinstance(guide.get_children()["GUIDE_PERSON"], GuidePersonState)


def test_going_back_stops_short_of_the_person_facing_them() -> None:
    arena = load_arena("leipzig_2016")
    robot = Pose2D(4.0, 3.8, 0.0)   # in the corridor, heading +x; the person 2.2 m behind
    back = back_to_person(arena, robot, 2.2)
    assert (back.x, back.y) == pytest.approx((robot.x - (2.2 - COME_BACK_TO), robot.y))
    assert math.cos(back.yaw) == pytest.approx(-1.0)
    near = back_to_person(arena, robot, 0.5)   # already close: turn round where it is
    assert (near.x, near.y) == pytest.approx((robot.x, robot.y)) and math.cos(near.yaw) == pytest.approx(-1.0)


# ---------------------------------------------------------------------------- on fake skills

pytest.importorskip("rclpy")
from tests.states.conftest import Rig, abort, succeed  # noqa: E402
from tests.states.conftest import rig as rig  # noqa: E402,F401  (the fixture)


def stopped(reason: str, distance: float) -> Any:
    """A guide that ends because the person stopped (or lagged) ``distance`` m behind."""
    def run(handle: Any, action: Any) -> Any:
        handle.abort()
        return action.Result(success=False, reason=reason, message="they stopped", person_arrived=False,
                             person_state="stopped" if reason == "PERSON_STOPPED" else "lagging",
                             person_distance=distance)
    return run


def said(rig: Rig) -> list[str]:
    return [goal.text for goal in rig.fake.goals.get("say", [])]


def run_guide(rig: Rig, behaviours: Behaviours) -> tuple[str, TaskRun]:
    env = env_with(rig.ctx, behaviours)
    _, state = build(env, Subtask("guide", ("anna", "bedroom")))
    ud = smach.UserData()
    ud[PlanKey.PERSON], ud[STEP_KEY] = "anna", 1
    return str(state.execute(ud)), env.run


def test_a_person_who_stopped_is_asked_along_again(rig: Rig) -> None:
    rig.world.set_robot_pose(Pose2D(4.0, 3.8, 0.0), 1.0)
    rig.fake.script["guide_person"] = [stopped("PERSON_STOPPED", 2.2),
                                       succeed(person_arrived=True, person_state="following", person_distance=1.0)]
    outcome, _ = run_guide(rig, Behaviours())
    assert outcome == "succeeded"
    assert said(rig) == ["Please follow me to the bedroom.", "Please come along with me to the bedroom."]
    assert len(rig.fake.goals["guide_person"]) == 2
    back = rig.fake.goals["navigate"][0]
    assert (back.x, back.y, back.use_yaw) == (pytest.approx(4.0 - (2.2 - COME_BACK_TO)), pytest.approx(3.8), True)


def test_a_lagging_person_is_asked_along_within_the_budget(rig: Rig) -> None:
    rig.world.set_robot_pose(Pose2D(4.0, 3.8, 0.0), 1.0)
    rig.fake.script["guide_person"] = [stopped("PERSON_LAGGING", 3.5)]
    outcome, run = run_guide(rig, Behaviours(attempts=3))
    assert outcome == "failed" and run.failure is not None and run.failure.reason == "PERSON_LAGGING"
    assert len(rig.fake.goals["guide_person"]) == 3
    assert said(rig).count("Please come along with me to the bedroom.") == 2


def test_another_failure_is_not_mended_by_asking_again(rig: Rig) -> None:
    rig.fake.script["guide_person"] = [abort("BLOCKED", "the way is blocked")]
    outcome, run = run_guide(rig, Behaviours())
    assert outcome == "failed" and run.failure is not None and run.failure.reason == "BLOCKED"
    assert len(rig.fake.goals["guide_person"]) == 1 and said(rig) == ["Please follow me to the bedroom."]


def test_without_recovery_the_stop_fails_the_guide(rig: Rig) -> None:
    rig.fake.script["guide_person"] = [stopped("PERSON_STOPPED", 2.2), succeed(person_arrived=True)]
    outcome, run = run_guide(rig, OFF)
    assert outcome == "failed" and run.failure is not None and run.failure.reason == "PERSON_STOPPED"
    assert len(rig.fake.goals["guide_person"]) == 1 and not rig.fake.goals.get("navigate")


def test_one_attempt_a_stop_is_announced_and_the_plan_goes_on(rig: Rig) -> None:
    rig.world.set_robot_pose(Pose2D(4.0, 3.8, 0.0), 1.0)
    rig.world.person_seen("anna", Pose2D(5.0, 3.8, math.pi), 1.0, room="corridor", by_skill="find_people")
    rig.fake.script["guide_person"] = [stopped("PERSON_STOPPED", 2.2)]
    compiler = PlanCompiler(rig.ctx, Behaviours(retries=False, preconditions=False))
    plan = compiler.compile(TaskList.of([("guide_person", ["anna", "bedroom"]), ("go_to_location", ["kitchen"])]))
    assert plan.execute(rig.world.robot.command_pose) == "failed"
    outcomes = plan.outcomes()
    assert [(o["outcome"], o["reason"]) for o in outcomes] == [("failed", "PERSON_STOPPED"), ("succeeded", "")]
    announced = said(rig)[-1]
    assert announced.startswith("I could not guide ") and announced.endswith("I will go on with the next task.")
