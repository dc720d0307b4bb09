"""The 2024 action types compile: each one's plan shape, the described person's find, the
guide and greet builders, what a person search saw told back, counting and comparing told
from what the count saw, getting to know a person, the quiz, and the `skill` precondition
that skips (and announces) a task the robot has no skill for."""

from __future__ import annotations

from types import SimpleNamespace
from typing import Any

import pytest

import smach_compat as smach
from gpsr_smach.behaviours import Behaviours
from gpsr_smach.compiler import PlanCompiler
from gpsr_smach.decomposition import Subtask
from gpsr_smach.evaluation.fake import FakeRunner
from gpsr_smach.evaluation.jobs import CommandJob
from gpsr_smach.plan_context import PlanContext, TaskRun
from gpsr_smach.subtasks import BuildEnv, PlanKey, build, kind_of
from interpretation.tasks import TaskList
from states.action_state import ActionRecord, resolve
from states.find_people import FindPeopleState
from states.guide_person import GuidePersonState
from tests.gpsr_smach.test_compiler_plans import FakeContext, check
from world_model.arena import load_arena
from world_model.world import WorldModel


@pytest.fixture()
def compiler() -> PlanCompiler:
    return PlanCompiler(FakeContext(WorldModel(load_arena("leipzig_2016"))))  # type: ignore[arg-type]


def tasks(*pairs: tuple[str, list[str]]) -> TaskList:
    return TaskList.of(pairs)


def children(plan: Any, label: str) -> list[str]:
    return [c for c in plan.machine.get_children()[label].get_children()
            if c not in ("CHECK_PRECONDITIONS", "ANNOUNCE_FAILURE", "ANNOUNCE_SKIP")]


SKIPPED: list[str] = []  # a task the robot has no skill for has no subtask states
#: A count goes and counts, comes back and tells; a comparison counts first, then compares.
COUNT_OBJECTS = ["GO_TO_PLACEMENT_ATTEMPTS", "COUNT_OBJECTS", "GO_TO_PLACE_ATTEMPTS", "SAY_ANSWER"]
COUNT_PEOPLE = ["GO_TO_PLACE_ATTEMPTS", "COUNT_PEOPLE", "GO_TO_PLACE_2_ATTEMPTS", "SAY_ANSWER"]
COMPARE = ["GO_TO_PLACEMENT_ATTEMPTS", "COUNT_OBJECTS", "COMPARE_OBJECTS", "GO_TO_PLACE_ATTEMPTS", "SAY_ANSWER"]

# one task list per 2024 structure that brings a new action type (or a changed one), and the
# subtask states of each task
PLANS = [
    ([("find_person_in_room", ["man", "kitchen", "waving"]), ("follow_person", ["man"])],
     [["GO_TO_PLACE_ATTEMPTS", "FIND_PERSON_ATTEMPTS"], ["FIND_AND_FOLLOW"]]),
    ([("find_person_in_room", ["emma", "bar"]), ("follow_person", ["emma", "kitchen"])],
     [["GO_TO_PLACE_ATTEMPTS", "FIND_PERSON_ATTEMPTS"], ["FIND_AND_FOLLOW"]]),
    ([("find_person_in_room", ["anna", "bar"]), ("guide_person", ["anna", "bedroom"])],
     [["GO_TO_PLACE_ATTEMPTS", "FIND_PERSON_ATTEMPTS"], ["GO_TO_PERSON_ATTEMPTS", "GUIDE"]]),
    ([("find_person_in_room", ["anna", "kitchen"]), ("greet_person", ["anna"])],
     [["GO_TO_PLACE_ATTEMPTS", "FIND_PERSON_ATTEMPTS"], ["GO_TO_PERSON_ATTEMPTS", "GREET"]]),
    ([("meet_person", ["anna", "kitchen"]), ("find_person_in_room", ["anna", "bedroom"])],
     [["GO_TO_PLACE_ATTEMPTS", "FIND_PERSON_ATTEMPTS", "GO_TO_PERSON_ATTEMPTS", "GET_TO_KNOW"],
      ["GO_TO_PLACE_ATTEMPTS", "FIND_PERSON_ATTEMPTS"]]),
    ([("count_objects", ["drinks", "bookcase"])], [COUNT_OBJECTS]),
    ([("count_objects", ["bookcase"])], [COUNT_OBJECTS]),
    ([("count_people", ["kitchen"])], [COUNT_PEOPLE]),
    ([("count_people", ["kitchen", "sitting"])], [COUNT_PEOPLE]),
    ([("count_people", ["kitchen", "red", "t_shirt"])], [COUNT_PEOPLE]),
    ([("tell_person_info", ["name", "desk"])],
     [["GO_TO_PLACE_ATTEMPTS", "FIND_PERSON_ATTEMPTS", "GO_TO_PERSON_ATTEMPTS", "ASK_NAME",
       "GO_TO_PLACE_2_ATTEMPTS", "SAY_ANSWER"]]),
    ([("tell_person_info", ["gesture", "desk", "bar"])],
     [["GO_TO_PLACE_ATTEMPTS", "FIND_PERSON_ATTEMPTS", "LEARN_PERSON_INFO", "GO_TO_PLACE_2_ATTEMPTS",
       "FIND_PERSON_2_ATTEMPTS", "GO_TO_PERSON_ATTEMPTS", "SAY_ANSWER"]]),
    ([("tell_person_info", ["pose", "desk"])],
     [["GO_TO_PLACE_ATTEMPTS", "FIND_PERSON_ATTEMPTS", "LEARN_PERSON_INFO", "GO_TO_PLACE_2_ATTEMPTS",
       "SAY_ANSWER"]]),
    ([("tell_extreme_object", ["heaviest", "desk"])], [COMPARE]),
    ([("tell_extreme_object", ["biggest", "bookcase", "drinks"])], [COMPARE]),
    ([("find_person_in_room", ["man", "office", "lying"]), ("greet_person", ["man"])],
     [["GO_TO_PLACE_ATTEMPTS", "FIND_PERSON_ATTEMPTS"], ["GO_TO_PERSON_ATTEMPTS", "GREET"]]),
    ([("find_person_in_room", ["man", "kitchen", "red", "jacket"]), ("guide_person", ["man", "bedroom"])],
     [["GO_TO_PLACE_ATTEMPTS", "FIND_PERSON_ATTEMPTS"], ["GO_TO_PERSON_ATTEMPTS", "GUIDE"]]),
    ([("find_person_in_room", ["man", "kitchen", "waving"]), ("wait_for_user_instruction", ["quiz"])],
     [["GO_TO_PLACE_ATTEMPTS", "FIND_PERSON_ATTEMPTS", "GO_TO_PERSON_ATTEMPTS"], ["USER_INSTRUCTION"]]),
    ([("update_object_location", ["drinks", "bookcase"]), ("get_object", ["drinks", "bookcase"])],
     [["UPDATE_BELIEF", "GO_TO_PLACE_ATTEMPTS"],
      ["ASK_FOR", "GO_TO_ATTEMPTS", "ATTEND_ATTEMPTS", "FIND_OBJECT_ATTEMPTS", "SAY_FOUND", "MOVE_ARM_ATTEMPTS",
       "GRASP_ATTEMPTS"]]),
    # 2016 Category III: the room is asked before anything else (tests/gpsr_smach/test_unsaid.py)
    ([("ask_operator", ["room"]), ("find_person_in_room", ["noah", "kitchen"]), ("guide_person", ["noah", "room"])],
     [["ASK_WHICH"], ["GO_TO_PLACE_ATTEMPTS", "FIND_PERSON_ATTEMPTS"], ["GO_TO_PERSON_ATTEMPTS", "GUIDE"]]),
]


@pytest.mark.parametrize(("task_list", "shapes"), PLANS, ids=[" + ".join(t[0] for t in p[0]) for p in PLANS])
def test_each_2024_task_list_compiles(compiler: PlanCompiler, task_list: list[tuple[str, list[str]]],
                                      shapes: list[list[str]]) -> None:
    plan = compiler.compile(tasks(*task_list))
    assert [children(plan, label) for label in plan.labels] == shapes
    assert plan.explanation.endswith(".")


def test_every_new_action_type_is_in_a_plan_above() -> None:
    from interpretation.actions import default_catalogue
    new = {r.name for r in default_catalogue() if r.origin == "new"} - {"go_to_location"}
    assert new <= {name for task_list, _ in PLANS for name, _ in task_list}


# ---------------------------------------------------------------------------- requires: {skill}


class NoCountingContext(FakeContext):
    """A skill context whose robot cannot count (its skills lack count_objects and count_people)."""

    def action_type(self, skill: str) -> Any:
        if skill in ("count_objects", "count_people"):
            raise KeyError(skill)
        return super().action_type(skill)


def test_a_task_without_its_skill_is_skipped_and_says_why() -> None:
    compiler = PlanCompiler(NoCountingContext(WorldModel(load_arena("leipzig_2016"))))  # type: ignore[arg-type]
    plan = compiler.compile(tasks(("count_objects", ["drinks", "bookcase"])))
    assert check(plan, "STEP_1_COUNT_OBJECTS") == "unmet"
    assert children(plan, "STEP_1_COUNT_OBJECTS") == []
    failure = plan.context.runs[1].failure
    assert failure is not None and (failure.label, failure.reason, failure.message) == (
        "CHECK_PRECONDITIONS", "INVALID_GOAL",
        "I cannot count the drinks on the bookcase yet: I have no skill to count objects")
    quiet = PlanCompiler(compiler.ctx, Behaviours(announce_failures=False))  # no say on the fake context
    plan = quiet.compile(tasks(("count_people", ["kitchen", "sitting"])))
    assert plan.machine.execute() == "failed"  # no skill runs: the task is skipped
    assert plan.outcomes() == [
        {"step": 1, "action_type": "count_people", "outcome": "skipped", "reason": "INVALID_GOAL",
         "message": "I cannot count the people who are sitting in the kitchen yet: I have no skill to count people"}]


def test_a_missing_skill_is_not_a_behaviour() -> None:
    # recovery:=false switches the preconditions off; without the skill there is still nothing to do
    ctx = NoCountingContext(WorldModel(load_arena("leipzig_2016")))
    off = PlanCompiler(ctx, Behaviours(preconditions=False))  # type: ignore[arg-type]
    plan = off.compile(tasks(("tell_extreme_object", ["heaviest", "desk"])))
    assert children(plan, "STEP_1_TELL_EXTREME_OBJECT") == []
    assert check(plan, "STEP_1_TELL_EXTREME_OBJECT") == "unmet"
    failure = plan.context.runs[1].failure
    assert failure is not None and failure.message == \
        "I cannot tell which is the heaviest object on the desk yet: I have no skill to count objects"


def test_with_the_skill_the_task_does_its_subtasks(compiler: PlanCompiler) -> None:
    plan = compiler.compile(tasks(("count_objects", ["drinks", "bookcase"])))
    assert children(plan, "STEP_1_COUNT_OBJECTS") == COUNT_OBJECTS
    assert check(plan, "STEP_1_COUNT_OBJECTS") == "ok"
    assert plan.explanation == ("First I will go to the bookcase, then count the drinks on the bookcase, then go "
                                "back to where you gave me the command, and finally tell you how many.")


def test_a_skill_precondition_names_a_skill(tmp_path: Any) -> None:
    from interpretation.actions import CatalogueError, load_catalogue
    (tmp_path / "broken.yaml").write_text(
        "name: broken\nforms:\n  - {params: '[place]', meaning: go}\ndecomposition:\n"
        "  - requires: {skill: $1}\n    subtasks:\n      - [go_to_place, $1]\n", encoding="utf-8")
    with pytest.raises(CatalogueError, match="`requires.skill` is the name of a skill"):
        load_catalogue(tmp_path)


def test_the_fake_runner_counts_with_the_count_skill() -> None:
    job = CommandJob(0, "count the drinks on the bookcase",
                     [{"plan": "user_speech", "action_type": "count_objects", "params": ["drinks", "bookcase"],
                       "step": 1}])
    record = FakeRunner("ideal", 1, recovery=True).run(job)
    assert [a.skill for a in record.attempts] == ["navigate", "count_objects", "navigate", "say"]
    assert record.outcome == "succeeded"


# ---------------------------------------------------------------------------- the builders


def env_of(compiler: PlanCompiler) -> BuildEnv:
    task = SimpleNamespace(step=1, action_type="t", params=[])
    return BuildEnv(compiler.ctx, compiler.behaviours, PlanContext([task]), TaskRun(task, "STEP_1_T"))


def leaves(state: Any) -> list[Any]:
    if isinstance(state, smach.StateMachine):
        return [leaf for child in state.get_children().values() for leaf in leaves(child)]
    return [state]


def test_a_described_persons_gesture_is_looked_for(compiler: PlanCompiler) -> None:
    _, state = build(env_of(compiler), Subtask("find-object", ("man", "kitchen", "pointing_left")))
    find = [s for s in leaves(state) if isinstance(s, FindPeopleState)]
    assert [f.gesture for f in find] == ["pointing_left"]
    _, calling = build(env_of(compiler), Subtask("find-object", ("man_call", "kitchen")))
    assert [s.gesture for s in leaves(calling) if isinstance(s, FindPeopleState)] == ["waving"]
    assert kind_of(compiler.arena, "lying") == "posture" and kind_of(compiler.arena, "waving") == "other"


def test_a_described_persons_posture_and_clothes_are_looked_for(compiler: PlanCompiler) -> None:
    from gpsr_smach.errors import CompileError
    _, sitting = build(env_of(compiler), Subtask("find-object", ("man", "kitchen", "sitting")))
    find = [s for s in leaves(sitting) if isinstance(s, FindPeopleState)]
    assert [(f.posture, f.gesture, f.colour, f.garment) for f in find] == [("sitting", "", "", "")]
    _, jacket = build(env_of(compiler), Subtask("find-object", ("man", "kitchen", "red", "jacket")))
    find = [s for s in leaves(jacket) if isinstance(s, FindPeopleState)]
    assert [(f.posture, f.gesture, f.colour, f.garment) for f in find] == [("", "", "red", "jacket")]
    with pytest.raises(CompileError, match="by tall"):
        build(env_of(compiler), Subtask("find-object", ("man", "kitchen", "tall")))


def test_the_guide_asks_to_be_followed_then_guides(compiler: PlanCompiler) -> None:
    label, state = build(env_of(compiler), Subtask("guide", ("anna", "bedroom")))
    assert label == "GUIDE"
    # with recovery on the guide is an attempts budget that asks the person along again
    assert list(state.get_children()) == ["SAY_FOLLOW_ME", "GUIDE_PERSON_ATTEMPTS"]
    guide = state.get_children()["GUIDE_PERSON_ATTEMPTS"].leaf
    assert isinstance(guide, GuidePersonState) and guide.place == "bedroom"
    assert guide.resolve(guide.person) == "anna"
    assert state.get_children()["SAY_FOLLOW_ME"].resolve(state.get_children()["SAY_FOLLOW_ME"].text) == \
        "Please follow me to the bedroom."


def userdata(**values: Any) -> Any:
    ud = smach.UserData()
    for key, value in values.items():
        ud[key] = value
    return ud


def test_the_greeting_names_a_person_the_robot_recognised(compiler: PlanCompiler) -> None:
    facts = compiler.arena.robot_facts
    _, greet = build(env_of(compiler), Subtask("greet", ("man",)))
    said = resolve(greet.text, userdata(**{PlanKey.PERSON: "anna"}))
    assert said.startswith("Hello Anna! My name is ") and facts.get("name", "a service robot") in said
    assert resolve(greet.text, userdata(**{PlanKey.PERSON: "person_1"})).startswith("Hello! My name is ")


def seen(*people: tuple[str, str, str]) -> ActionRecord:
    detections = [SimpleNamespace(name=n, kind="person", gesture=g, room=r) for n, g, r in people]
    return ActionRecord("find_people", "FIND_PERSON", outcome="succeeded", result=SimpleNamespace(detections=detections))


def learn(compiler: PlanCompiler, info: str, person: str, *people: tuple[str, str, str]) -> tuple[str, Any, TaskRun]:
    env = env_of(compiler)
    env.run.records.append(seen(*people))
    _, state = build(env, Subtask("learn_person_info", (info, "desk")))
    ud = userdata(**{PlanKey.PERSON: person, PlanKey.ANSWER: ""})
    return str(state.execute(ud)), ud[PlanKey.ANSWER], env.run


def test_what_a_person_search_saw_is_told_and_nothing_else(compiler: PlanCompiler) -> None:
    assert learn(compiler, "name", "anna", ("anna", "", "office"))[:2] == \
        ("succeeded", "The person at the desk is Anna.")
    assert learn(compiler, "gesture", "person_1", ("", "raising left arm", "office"))[:2] == \
        ("succeeded", "The person at the desk is raising their left arm.")
    assert learn(compiler, "gesture", "anna", ("anna", "", "office"))[:2] == \
        ("succeeded", "I did not see the person at the desk make any gesture.")
    # a face not recognised: no name is made up
    outcome, _, run = learn(compiler, "name", "person_1", ("", "waving", "office"))
    assert outcome == "failed" and run.failure is not None and run.failure.reason == "NOT_FOUND"
    assert "do not know their name" in run.failure.message


def test_a_quiz_is_answered_as_a_question(compiler: PlanCompiler) -> None:
    _, quiz = build(env_of(compiler), Subtask("user_instruction", ("quiz",)))
    _, question = build(env_of(compiler), Subtask("user_instruction", ("a_question",)))
    assert list(quiz.get_children()) == list(question.get_children()) == \
        ["SAY_READY", "LISTEN_ATTEMPTS", "THINK", "ANSWER"]


def counted(skill: str, *names: str) -> ActionRecord:
    detections = [SimpleNamespace(name=n, kind="object" if skill == "count_objects" else "person") for n in names]
    return ActionRecord(skill, "COUNT", outcome="succeeded", result=SimpleNamespace(count=len(names),
                                                                                    detections=detections))


def run_subtask(compiler: PlanCompiler, sub: Subtask, *records: ActionRecord) -> tuple[str, Any, TaskRun]:
    """Build one subtask and run its last state (the one that reads the records)."""
    env = env_of(compiler)
    env.run.records.extend(records)
    _, state = build(env, sub)
    if isinstance(state, smach.StateMachine):  # the count: its skill call, then COUNTED
        state = state.get_children()["COUNTED"]
    ud = userdata(**{PlanKey.ANSWER: ""})
    return str(state.execute(ud)), ud[PlanKey.ANSWER], env.run


def test_a_count_is_told_from_what_the_count_saw(compiler: PlanCompiler) -> None:
    assert run_subtask(compiler, Subtask("count-objects", ("bookcase", "drinks")),
                       counted("count_objects", "coke", "beer", "milk"))[:2] == \
        ("succeeded", "I counted 3 drinks on the bookcase.")
    assert run_subtask(compiler, Subtask("count-objects", ("bookcase",)), counted("count_objects", "coke"))[:2] == \
        ("succeeded", "I counted one object on the bookcase.")
    assert run_subtask(compiler, Subtask("count-people", ("kitchen", "red", "jacket")),
                       counted("count_people", "", ""))[:2] == \
        ("succeeded", "I counted 2 people wearing red jackets in the kitchen.")
    assert run_subtask(compiler, Subtask("count-people", ("kitchen", "sitting")), counted("count_people", ""))[:2] == \
        ("succeeded", "I counted one person who is sitting in the kitchen.")
    assert run_subtask(compiler, Subtask("count-people", ("kitchen",)), counted("count_people"))[:2] == \
        ("succeeded", "I did not see any people in the kitchen.")
    # no count ran to success: no number is made up
    outcome, answer, run = run_subtask(compiler, Subtask("count-objects", ("bookcase",)))
    assert (outcome, answer) == ("failed", "") and run.failure is not None and run.failure.reason == "NOT_FOUND"


def test_the_comparison_is_over_the_objects_the_robot_saw_there(compiler: PlanCompiler) -> None:
    from world_model.attributes import extreme_object
    arena, world = compiler.arena, compiler.ctx.world
    outcome, _, run = run_subtask(compiler, Subtask("compare-objects", ("heaviest", "bookcase", "drinks")))
    assert outcome == "failed" and run.failure is not None and "not looked at the bookcase" in run.failure.message
    drinks = [n for n in arena.categories["drinks"].objects][:3]
    world.perceived("bookcase", 1.0, objects=drinks)
    heaviest = extreme_object("heaviest", [arena.objects[n] for n in drinks])
    assert heaviest is not None
    outcome, answer, _ = run_subtask(compiler, Subtask("compare-objects", ("heaviest", "bookcase", "drinks")))
    assert outcome == "succeeded" and answer.endswith(f"on the bookcase is the {arena.display(heaviest.name)}.")
    assert answer.startswith("The heaviest drink I saw")


def test_a_pose_is_told_from_what_the_find_judged(compiler: PlanCompiler) -> None:
    env = env_of(compiler)
    env.run.records.append(ActionRecord("find_people", "FIND_PERSON", outcome="succeeded", result=SimpleNamespace(
        detections=[SimpleNamespace(name="", kind="person", gesture="", posture="lying", room="office")])))
    _, state = build(env, Subtask("learn_person_info", ("pose", "desk")))
    ud = userdata(**{PlanKey.PERSON: "person_1", PlanKey.ANSWER: ""})
    assert state.execute(ud) == "succeeded" and ud[PlanKey.ANSWER] == "The person at the desk is lying."


def test_getting_to_know_asks_listens_learns_and_checks_the_name(compiler: PlanCompiler) -> None:
    label, state = build(env_of(compiler), Subtask("get_to_know", ("anna",)))
    assert label == "GET_TO_KNOW"
    assert list(state.get_children()) == ["ASK_NAME", "LISTEN_ATTEMPTS", "UNDERSTAND", "LEARN_PERSON_ATTEMPTS",
                                          "IS_THE_ONE", "SAY_MET"]
    understand, is_the_one = state.get_children()["UNDERSTAND"], state.get_children()["IS_THE_ONE"]
    ud = userdata(**{PlanKey.HEARD: "my name is anna", PlanKey.PERSON: "person_1"})
    assert understand.execute(ud) == "succeeded" and ud[PlanKey.PERSON] == "anna"
    assert is_the_one.execute(ud) == "succeeded"
    # someone else answered: remembered as who they are, but the task was to meet anna
    env = env_of(compiler)
    _, other = build(env, Subtask("get_to_know", ("anna",)))
    ud = userdata(**{PlanKey.HEARD: "i am robin", PlanKey.PERSON: "person_1"})
    assert other.get_children()["UNDERSTAND"].execute(ud) == "succeeded" and ud[PlanKey.PERSON] == "robin"
    assert other.get_children()["IS_THE_ONE"].execute(ud) == "failed"
    assert env.run.failure is not None and "not Anna" in env.run.failure.message
    # the one to meet is looked for by face, or as someone the robot does not recognise
    _, find = build(env_of(compiler), Subtask("find-to-meet", ("anna", "kitchen")))
    finds = [f for f in leaves(find) if isinstance(f, FindPeopleState)]
    assert [(resolve(f.name, userdata()), f.stranger_too) for f in finds] == [("anna", True)]
    stranger, back, robin, anna = (SimpleNamespace(name=n, kind="person", room="kitchen", gesture="", posture="",
                                                   colour="", garment="", face_visible=face)
                                   for n, face in (("", True), ("", False), ("robin", True), ("anna", True)))
    finds[0]._room = "kitchen"
    assert finds[0]._wanted(stranger) and finds[0]._wanted(anna)
    assert not finds[0]._wanted(robin) and not finds[0]._wanted(back)  # someone else; nobody's face


def test_a_name_is_told_from_the_face_or_asked(compiler: PlanCompiler) -> None:
    label, state = build(env_of(compiler), Subtask("ask_name", ("desk",)))
    assert label == "ASK_NAME"
    assert list(state.get_children()) == ["KNOWN", "ASK_NAME", "LISTEN_ATTEMPTS", "UNDERSTAND",
                                          "LEARN_PERSON_ATTEMPTS", "TOLD"]
    known, told = state.get_children()["KNOWN"], state.get_children()["TOLD"]
    ud = userdata(**{PlanKey.PERSON: "anna", PlanKey.ANSWER: ""})
    assert known.execute(ud) == "succeeded" and ud[PlanKey.ANSWER] == "The person at the desk is Anna."
    ud = userdata(**{PlanKey.PERSON: "person_1", PlanKey.ANSWER: "", PlanKey.HEARD: "i am robin"})
    assert known.execute(ud) == "unknown"   # a face not recognised: asked
    assert state.get_children()["UNDERSTAND"].execute(ud) == "succeeded" and ud[PlanKey.PERSON] == "robin"
    assert told.execute(ud) == "succeeded" and ud[PlanKey.ANSWER] == "The person at the desk is Robin."
