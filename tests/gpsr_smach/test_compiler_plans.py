"""The plan compiler without ROS: structure, variants, labels, rendering, explanation, and a
run on fake skill states (every leaf replaced by a scripted stand-in)."""

from __future__ import annotations

from typing import Any

import pytest
import yaml

from gpsr_smach.behaviours import Behaviours
from gpsr_smach.compiler import PlanCompiler, task_label
from gpsr_smach.decomposition import Decomposition
from gpsr_smach.errors import CompileError
from interpretation.tasks import TaskList
from states.skill_context import SKILLS, SkillConfig
from world_model.arena import load_arena
from world_model.world import WorldModel


class FakeContext:
    """Enough of a SkillContext to build states (no ROS)."""

    def __init__(self, world: WorldModel) -> None:
        self.world = world
        self.config = SkillConfig()
        self.observers: list[Any] = []

    def action_type(self, skill: str) -> Any:
        return SKILLS[skill]

    def emit(self, *args: Any) -> None:
        pass

    def sim_now(self) -> float:
        return 0.0

    def belief_time(self) -> float:
        return self.world.now


@pytest.fixture()
def compiler() -> PlanCompiler:
    world = WorldModel(load_arena("leipzig_2016"))
    return PlanCompiler(FakeContext(world))  # type: ignore[arg-type]


def tasks(*pairs: tuple[str, list[str]]) -> TaskList:
    return TaskList.of(pairs)


DELIVERY = tasks(("update_object_location", ["coke", "kitchen_table"]), ("get_object", ["coke", "kitchen_table"]),
                 ("find_person_in_room", ["anna", "kitchen"]), ("handover_object", ["coke"]))


def test_one_container_per_task_labelled_by_step(compiler: PlanCompiler) -> None:
    plan = compiler.compile(DELIVERY)
    assert list(plan.machine.get_children()) == [
        "STEP_1_UPDATE_OBJECT_LOCATION", "STEP_2_GET_OBJECT", "STEP_3_FIND_PERSON_IN_ROOM",
        "STEP_4_HANDOVER_OBJECT", "FINISH"]
    get = plan.machine.get_children()["STEP_2_GET_OBJECT"]
    assert list(get.get_children()) == ["CHECK_PRECONDITIONS", "ASK_FOR", "GO_TO_ATTEMPTS", "ATTEND_ATTEMPTS",
                                        "FIND_OBJECT_ATTEMPTS", "MOVE_ARM_ATTEMPTS", "GRASP_ATTEMPTS",
                                        "ANNOUNCE_FAILURE", "ANNOUNCE_SKIP"]


def test_named_receiver_is_approached(compiler: PlanCompiler) -> None:
    plan = compiler.compile(DELIVERY)
    find = plan.machine.get_children()["STEP_3_FIND_PERSON_IN_ROOM"]
    assert "GO_TO_PERSON_ATTEMPTS" in find.get_children()
    alone = compiler.compile(tasks(("find_person_in_room", ["anna", "kitchen"])))
    assert "GO_TO_PERSON_ATTEMPTS" not in alone.machine.get_children()["STEP_1_FIND_PERSON_IN_ROOM"].get_children()


def test_a_person_who_is_to_be_heard_is_approached(compiler: PlanCompiler) -> None:
    # "find anna in the kitchen and answer a question": she must be within hearing
    plan = compiler.compile(tasks(("find_person_in_room", ["anna", "kitchen"]),
                                  ("wait_for_user_instruction", ["a_question"])))
    assert "GO_TO_PERSON_ATTEMPTS" in plan.machine.get_children()["STEP_1_FIND_PERSON_IN_ROOM"].get_children()


def test_get_object_of_a_person_is_find_and_follow(compiler: PlanCompiler) -> None:
    plan = compiler.compile(tasks(("update_object_location", ["man", "kitchen"]), ("get_object", ["man", "bathroom"])))
    get = plan.machine.get_children()["STEP_2_GET_OBJECT"]
    assert "FIND_AND_FOLLOW" in get.get_children()
    inner = get.get_children()["FIND_AND_FOLLOW"]
    assert list(inner.get_children()) == ["FIND_PERSON_ATTEMPTS", "GO_TO_PERSON_ATTEMPTS", "FOLLOW_PERSON"]
    first = plan.machine.get_children()["STEP_1_UPDATE_OBJECT_LOCATION"]
    assert "UPDATE_BELIEF" not in first.get_children()


def test_every_appendix_d_command_compiles(compiler: PlanCompiler) -> None:
    from pathlib import Path
    data = yaml.safe_load((Path(__file__).parent.parent / "interpretation" / "commands_appendix_d.yaml")
                          .read_text())
    for command in data["commands"]:
        plan = compiler.compile(TaskList.from_compact(command["expected"]))
        assert len(plan.labels) == len(command["expected"])
        assert plan.explanation.endswith(".")


def test_unknown_action_type_is_a_compile_error(compiler: PlanCompiler) -> None:
    with pytest.raises(CompileError, match="fly"):
        compiler.compile(tasks(("fly", ["kitchen"])))
    with pytest.raises(CompileError):
        compiler.compile(TaskList())


def test_explanation_in_plain_sentences(compiler: PlanCompiler) -> None:
    plan = compiler.compile(DELIVERY)
    assert plan.explanation.startswith("First I will go to the kitchen table, then ")
    assert "look for the coke there" in plan.explanation
    assert plan.explanation.endswith("look for Anna in the kitchen, then go to Anna, and finally hand it to Anna.")
    assert "where the coke is" not in plan.explanation


def test_ask_for_is_only_explained_when_the_place_is_unknown(compiler: PlanCompiler) -> None:
    world = compiler.ctx.world
    world.not_found_at("soup", world.location_of("soup") or "kitchen", 1.0)
    plan = compiler.compile(tasks(("get_object", ["soup"])))
    assert "ask you where the soup is" in plan.explanation


def test_rendering_text_and_dot(compiler: PlanCompiler) -> None:
    plan = compiler.compile(DELIVERY)
    text = plan.to_text()
    assert "STEP_2_GET_OBJECT" in text and "FIND_OBJECT" in text
    assert plan.to_dot().lstrip().startswith("digraph")


def test_decomposition_covers_the_interpreters_action_types() -> None:
    from pathlib import Path
    doc = (Path(__file__).parents[2] / "interpretation" / "ACTION_TYPES.md").read_text()
    named = {line.split("`")[1] for line in doc.splitlines() if line.startswith("| `")}
    assert named <= set(Decomposition.load().action_types)


def test_behaviours_from_params() -> None:
    off = Behaviours.from_params({"recovery": False})
    assert off.budget == 1 and not off.ask_for and not off.go_on
    some = Behaviours.from_params({"recovery": False, "attempts": 3, "retries": True})
    assert some.budget == 3
    assert task_label(DELIVERY[1]) == "STEP_2_GET_OBJECT"


# ---------------------------------------------------------------------------- already done


def check(plan: Any, label: str) -> str:
    """Run one task's CHECK_PRECONDITIONS state (no skill is called)."""
    import smach_compat as smach
    return str(plan.machine.get_children()[label].get_children()["CHECK_PRECONDITIONS"].execute(smach.UserData()))


def test_fetching_what_the_robot_holds_is_already_done(compiler: PlanCompiler) -> None:
    compiler.ctx.world.taken("coke", 1.0)
    plan = compiler.compile(tasks(("update_object_location", ["coke", "kitchen_table"]),
                                  ("get_object", ["coke", "kitchen_table"])))
    assert plan.machine.execute() == "succeeded"  # no skill runs: both goals hold already
    assert plan.outcomes() == [
        {"step": 1, "action_type": "update_object_location", "outcome": "succeeded", "reason": "OK",
         "message": "I already have the coke"},
        {"step": 2, "action_type": "get_object", "outcome": "succeeded", "reason": "OK",
         "message": "I already have the coke"}]


def test_going_where_the_robot_is_is_already_done(compiler: PlanCompiler) -> None:
    from world_model.arena import Pose2D
    world = compiler.ctx.world
    world.set_robot_pose(Pose2D(0.0, 0.0, 0.0), 1.0, room="kitchen")
    plan = compiler.compile(tasks(("go_to_location", ["kitchen"])))
    assert plan.machine.execute() == "succeeded"
    assert plan.outcomes()[0]["message"] == "I am already in the kitchen"
    world.set_robot_pose(world.arena.locations["kitchen_table"].stand_pose, 2.0, room="kitchen")
    plan = compiler.compile(tasks(("go_to_location", ["kitchen_table"])))
    assert plan.machine.execute() == "succeeded"
    assert plan.outcomes()[0] == {"step": 1, "action_type": "go_to_location", "outcome": "succeeded",
                                  "reason": "OK", "message": "I am already at the kitchen table"}


def test_a_goal_not_yet_held_is_done_by_the_skills(compiler: PlanCompiler) -> None:
    plan = compiler.compile(tasks(("get_object", ["coke"]), ("go_to_location", ["bedroom"])))
    assert check(plan, "STEP_1_GET_OBJECT") == "ok"
    assert check(plan, "STEP_2_GO_TO_LOCATION") == "ok"
    compiler.ctx.world.taken("coke", 1.0)
    off = PlanCompiler(compiler.ctx, Behaviours(preconditions=False)).compile(tasks(("get_object", ["coke"])))
    assert check(off, "STEP_1_GET_OBJECT") == "ok"   # the behaviour is switchable (recovery:=false)
    # a task without a done condition keeps its outcomes
    plan = compiler.compile(tasks(("find_person_in_room", ["kitchen"])))
    outcomes = plan.machine.get_children()["STEP_1_FIND_PERSON_IN_ROOM"].get_children()["CHECK_PRECONDITIONS"]
    assert set(outcomes.get_registered_outcomes()) == {"ok", "unmet"}


@pytest.mark.parametrize(("task", "said"), [
    (("handover_object", ["coke"]), "I cannot hand over the coke because I do not have the coke"),
    (("deliver_in_position", ["coke", "current_loc"]), "I cannot deliver the coke because I do not have the coke"),
    (("put_object_in_location", ["desk", "coke"]), "I cannot put the coke on the desk because I do not have the coke"),
])
def test_a_skipped_task_is_announced_with_its_records_words(compiler: PlanCompiler, task: tuple[str, list[str]],
                                                            said: str) -> None:
    plan = compiler.compile(tasks(task))
    assert check(plan, plan.labels[0]) == "unmet"
    failure = plan.context.runs[1].failure
    assert failure is not None and (failure.reason, failure.message) == ("NOT_HOLDING", said)


# ---------------------------------------------------------------------------- two hands

TWO_TAKES = (("get_object", ["soap", "desk"]), ("get_object", ["tray", "tv_stand"]))


def test_a_third_take_with_both_hands_full_is_refused_before_it_starts(compiler: PlanCompiler) -> None:
    from world_model.hands import Hand
    world = compiler.ctx.world
    plan = compiler.compile(tasks(*TWO_TAKES, ("get_object", ["coke", "kitchen_table"])))
    world.taken("soap", 1.0, hand=Hand.RIGHT)
    assert check(plan, "STEP_3_GET_OBJECT") == "ok"  # one hand is still free
    world.taken("tray", 2.0, hand=Hand.LEFT)
    assert check(plan, "STEP_3_GET_OBJECT") == "unmet"
    failure = plan.context.runs[3].failure
    assert failure is not None and (failure.label, failure.reason, failure.message) == (
        "CHECK_PRECONDITIONS", "INVALID_GOAL",
        "I cannot get the coke from the kitchen table because my hands are full: I hold the soap and the tray")
    # taking what it already holds is done, not refused
    assert check(plan, "STEP_1_GET_OBJECT") == "done"
    # an earlier task put one down: a hand is free again
    world.placed_on("tray", "dining_table", 3.0)
    assert check(plan, "STEP_3_GET_OBJECT") == "ok"
    # without preconditions (recovery:=false) the take is tried, as before
    world.taken("tray", 4.0, hand=Hand.LEFT)
    off = PlanCompiler(compiler.ctx, Behaviours(preconditions=False)).compile(
        tasks(("get_object", ["coke", "kitchen_table"])))
    assert check(off, "STEP_1_GET_OBJECT") == "ok"


def test_a_refused_take_is_skipped_and_announced(compiler: PlanCompiler) -> None:
    world = compiler.ctx.world
    world.taken("soap", 1.0)
    world.taken("tray", 2.0)
    quiet = PlanCompiler(compiler.ctx, Behaviours(announce_failures=False))  # no say on the fake context
    plan = quiet.compile(tasks(("get_object", ["coke"])))
    assert plan.machine.execute() == "failed"  # no skill runs: the task is skipped
    assert plan.outcomes()[0] == {"step": 1, "action_type": "get_object", "outcome": "skipped",
                                  "reason": "INVALID_GOAL",
                                  "message": "I cannot get the coke because my hands are full: "
                                             "I hold the soap and the tray"}


def test_only_a_release_while_two_are_held_names_the_hand(compiler: PlanCompiler) -> None:
    def drop_children(plan: Any, label: str) -> list[str]:
        return list(plan.machine.get_children()[label].get_children())

    one = compiler.compile(tasks(("get_object", ["tray", "tv_stand"]), ("put_object_in_location", ["desk", "tray"])))
    assert "RELEASE_ATTEMPTS" in drop_children(one, "STEP_2_PUT_OBJECT_IN_LOCATION")
    two = compiler.compile(tasks(*TWO_TAKES, ("put_object_in_location", ["dining_table", "tray"]),
                                 ("deliver_in_position", ["soap", "current_loc"])))
    put = two.machine.get_children()["STEP_3_PUT_OBJECT_IN_LOCATION"]
    assert "RELEASE" in put.get_children() and "RELEASE_ATTEMPTS" not in put.get_children()
    assert list(put.get_children()["RELEASE"].get_children()) == ["RELEASE_ATTEMPTS", "SAY_HAND"]
    # the tray is down by then: the soap is the only object left, its release says nothing more
    assert "RELEASE_ATTEMPTS" in drop_children(two, "STEP_4_DELIVER_IN_POSITION")


def test_what_the_robot_says_names_the_hand() -> None:
    from gpsr_smach import phrases
    from world_model.hands import Hand
    assert phrases.released_with("soap", Hand.LEFT) == "I put the soap down with my left hand."
    assert phrases.released_with("soap", Hand.RIGHT, "you") == "I gave you the soap with my right hand."
    assert phrases.released_with("tray", Hand.LEFT, "Anna") == "I handed the tray to Anna with my left hand."
    assert phrases.released_with("tray", Hand.LEFT, "") == "I handed the tray over with my left hand."
