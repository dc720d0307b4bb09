"""Adding an action type is one record (plus a template): written into a temporary catalogue,
the new type is understood, confirmed, explained, compiled and evaluated by the fake runner
with no change to any module. The run on fake skill servers: tests/states/test_plans_on_fake_skills.py."""

from __future__ import annotations

from pathlib import Path

import pytest

from gpsr_smach.compiler import PlanCompiler
from gpsr_smach.decomposition import Decomposition
from gpsr_smach.dialogue.open_challenge import explain_plan
from gpsr_smach.evaluation.fake import FakeRunner
from gpsr_smach.evaluation.jobs import CommandJob
from interpretation.actions import Catalogue
from interpretation.generate.truth import staging_of
from interpretation.interpreter import Interpreter
from tests.gpsr_smach.new_action_type import NAME, write_catalogue
from tests.gpsr_smach.test_compiler_plans import FakeContext
from world_model.arena import load_arena
from world_model.world import WorldModel

COMMAND = "look for the kitchen table"


@pytest.fixture()
def extended(tmp_path: Path) -> tuple[Catalogue, Path]:
    return write_catalogue(tmp_path)


def test_the_new_action_type_is_understood_and_confirmed(extended: tuple[Catalogue, Path]) -> None:
    catalogue, templates = extended
    assert NAME in catalogue
    result = Interpreter(load_arena("leipzig_2016"), templates=templates, catalogue=catalogue).interpret(COMMAND)
    assert result.ok, result
    assert [t.compact() for t in result.tasks] == [[NAME, ["kitchen_table"]]]
    assert result.paraphrase == "You want me to inspect the kitchen table. Is that right?"
    assert explain_plan(result.tasks, catalogue) == \
        "My plan has 1 step: step 1, I will go to the kitchen table and align with it."
    assert staging_of(result.tasks, load_arena("leipzig_2016"), catalogue).objects == {"coke": "kitchen_table"}


def test_the_new_action_type_compiles_and_explains(extended: tuple[Catalogue, Path]) -> None:
    catalogue, templates = extended
    arena = load_arena("leipzig_2016")
    tasks = Interpreter(arena, templates=templates, catalogue=catalogue).interpret(COMMAND).tasks
    compiler = PlanCompiler(FakeContext(WorldModel(arena)), catalogue=catalogue)  # type: ignore[arg-type]
    plan = compiler.compile(tasks)
    assert plan.labels == ["STEP_1_INSPECT_PLACEMENT"]
    task = plan.machine.get_children()["STEP_1_INSPECT_PLACEMENT"]
    assert list(task.get_children()) == ["CHECK_PRECONDITIONS", "GO_TO_PLACEMENT_ATTEMPTS", "ATTEND_ATTEMPTS",
                                         "ANNOUNCE_FAILURE", "ANNOUNCE_SKIP"]
    assert plan.explanation == "I will go to the kitchen table."
    assert plan.context.runs[1].phrases["ATTEND"] == "get close to the kitchen table"
    # the shipped catalogue does not know it
    with pytest.raises(Exception, match=NAME):
        PlanCompiler(FakeContext(WorldModel(arena))).compile(tasks)  # type: ignore[arg-type]
    assert Decomposition.from_catalogue(catalogue).action_types == catalogue.names


def test_the_fake_runner_calls_the_records_skills(extended: tuple[Catalogue, Path]) -> None:
    catalogue, _ = extended
    job = CommandJob(0, COMMAND, [{"plan": "user_speech", "action_type": NAME, "params": ["kitchen_table"],
                                   "step": 1}])
    record = FakeRunner("ideal", 1, recovery=True, catalogue=catalogue).run(job)
    assert [a.skill for a in record.attempts] == ["navigate", "attend"]
    assert record.outcome == "succeeded"
