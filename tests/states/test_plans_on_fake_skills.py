"""Compiled plans run on the fake in-process skill servers: a new action type added as one
record (tests/gpsr_smach/new_action_type.py), and a task whose goal already holds."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import pytest

pytest.importorskip("rclpy")

from gpsr_smach.behaviours import Behaviours  # noqa: E402
from gpsr_smach.compiler import PlanCompiler  # noqa: E402
from interpretation.interpreter import Interpreter  # noqa: E402
from interpretation.tasks import TaskList  # noqa: E402
from tests.gpsr_smach.new_action_type import NAME, write_catalogue  # noqa: E402
from world_model.arena import Pose2D  # noqa: E402

from .conftest import Rig, abort  # noqa: E402

pytestmark = pytest.mark.timeout(120)


def run(compiler: PlanCompiler, tasks: TaskList) -> tuple[str, list[dict[str, Any]]]:
    plan = compiler.compile(tasks)
    return plan.execute(compiler.ctx.world.robot.command_pose), plan.outcomes()


def said(rig: Rig) -> list[str]:
    return [goal.text for goal in rig.fake.goals.get("say", [])]


def test_a_new_action_type_runs_on_fake_skills(rig: Rig, tmp_path: Path) -> None:
    catalogue, _ = write_catalogue(tmp_path)
    tasks = TaskList.of([(NAME, ["kitchen_table"])])
    outcome, outcomes = run(PlanCompiler(rig.ctx, catalogue=catalogue), tasks)
    assert outcome == "succeeded", outcomes
    assert outcomes[0]["outcome"] == "succeeded"
    assert rig.fake.goals["navigate"][0].place == "kitchen_table"
    assert rig.fake.goals["attend"][0].location == "kitchen_table"


def test_a_new_action_types_failure_is_announced(rig: Rig, tmp_path: Path) -> None:
    catalogue, _ = write_catalogue(tmp_path)
    rig.fake.script["attend"] = [abort("OUT_OF_REACH", "too far")]
    compiler = PlanCompiler(rig.ctx, Behaviours(retries=False), catalogue=catalogue)
    outcome, outcomes = run(compiler, TaskList.of([(NAME, ["kitchen_table"])]))
    assert outcome == "failed"
    assert (outcomes[0]["outcome"], outcomes[0]["reason"]) == ("failed", "OUT_OF_REACH")
    assert said(rig) == ["I could not get close to the kitchen table because it was out of my reach. "
                         "I will go on with the next task."]


def test_give_me_the_coke_while_holding_it(rig: Rig) -> None:
    world = rig.world
    world.set_robot_pose(Pose2D(1.0, 1.0, 0.0), 1.0)
    world.remember_command_position(1.0)
    world.taken("coke", 2.0)
    tasks = Interpreter(world.arena).interpret("give me the coke").tasks
    outcome, outcomes = run(PlanCompiler(rig.ctx), tasks)
    assert outcome == "succeeded", outcomes
    assert outcomes[0] == {"step": 1, "action_type": tasks[0].action_type, "outcome": "succeeded", "reason": "OK",
                           "message": "I already have the coke"}
    assert [o["outcome"] for o in outcomes] == ["succeeded"] * 3
    assert not rig.fake.goals.get("find_objects") and not rig.fake.goals.get("grasp")
    assert rig.fake.goals["release"][0].person == "operator"


def test_without_preconditions_holding_it_fails_as_before(rig: Rig) -> None:
    rig.world.taken("coke", 1.0)
    first = Interpreter(rig.world.arena).interpret("give me the coke").tasks[0]
    outcome, outcomes = run(PlanCompiler(rig.ctx, Behaviours.from_params({"recovery": False})), TaskList([first]))
    assert outcome == "failed"
    assert (outcomes[0]["reason"], outcomes[0]["message"]) == ("INVALID_GOAL",
                                                               "I could not get to the coke: I already hold the coke")
