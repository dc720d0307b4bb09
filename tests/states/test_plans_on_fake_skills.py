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
from world_model.hands import Hand  # noqa: E402

from .conftest import Rig, abort, succeed  # noqa: E402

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


# ---------------------------------------------------------------------------- two hands

def _grasps(rig: Rig) -> None:
    """The fake grasp fills the right hand, then the left (as the simulator does)."""
    rig.fake.script["grasp"] = [succeed(held_object="soap", hand="right", held_right="soap"),
                                succeed(held_object="tray", hand="left", held_left="tray", held_right="soap"),
                                abort("INVALID_GOAL", "my hands are full: I hold the soap and the tray")]


def test_two_objects_one_in_each_hand_and_the_release_names_the_hand(rig: Rig) -> None:
    _grasps(rig)
    rig.fake.script["release"] = [succeed(landed_on="dining_table", hand="left", held_right="soap")]
    tasks = TaskList.of([("get_object", ["soap", "desk"]), ("get_object", ["tray", "tv_stand"]),
                         ("put_object_in_location", ["dining_table", "tray"])])
    outcome, outcomes = run(PlanCompiler(rig.ctx), tasks)
    assert outcome == "succeeded", outcomes
    assert [g.hand for g in rig.fake.goals["grasp"]] == ["", ""]  # any free hand: the server picks
    assert rig.fake.goals["release"][0].object_name == "tray"
    assert "I put the tray down with my left hand." in said(rig)
    assert rig.world.robot.holding == ("soap",) and dict(rig.world.robot.hands) == {Hand.RIGHT: "soap"}


def test_a_third_take_is_refused_before_it_tries(rig: Rig) -> None:
    _grasps(rig)
    tasks = TaskList.of([("get_object", ["soap", "desk"]), ("get_object", ["tray", "tv_stand"]),
                         ("get_object", ["coke", "kitchen_table"])])
    outcome, outcomes = run(PlanCompiler(rig.ctx), tasks)
    assert outcome == "failed"
    assert [o["outcome"] for o in outcomes] == ["succeeded", "succeeded", "skipped"]
    assert outcomes[2]["reason"] == "INVALID_GOAL"
    assert len(rig.fake.goals["grasp"]) == 2 and len(rig.fake.goals["navigate"]) == 2
    assert said(rig)[-1] == ("I cannot get the coke from the kitchen table because my hands are full: "
                             "I hold the soap and the tray. I will skip it.")


def test_a_handover_whose_object_lands_on_the_floor_fails(rig: Rig) -> None:
    """Handing the coke to the person found (a face the robot does not know: no name goes to
    the skill) while nobody takes it: the release says it landed on the floor, and the task
    fails instead of believing the coke handed over."""
    rig.world.taken("coke", 1.0)
    rig.fake.script["release"] = [succeed(landed_on="floor", hand="right")] * 4
    compiler = PlanCompiler(rig.ctx, Behaviours.from_params({"preconditions": False}))
    outcome, outcomes = run(compiler, TaskList.of([("handover_object", ["coke"])]))
    assert outcome == "failed", outcomes
    assert (outcomes[0]["outcome"], outcomes[0]["reason"]) == ("failed", "SLIPPED")
    assert rig.fake.goals["release"][0].person == "" and rig.fake.goals["release"][0].location == ""
