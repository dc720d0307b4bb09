"""Commands with missing information (RoboCup 2016 GPSR Category III), without ROS: the task
lists compile to the states that find it out (a category searched for, a placement chosen in
a room, the room asked for), every key they hand on is declared, the choices are the
documented ones, and the explanations say what will be found out and how."""

from __future__ import annotations

from dataclasses import replace
from typing import Any

import pytest

import smach_compat as smach
from gpsr_smach.compiler import PlanCompiler
from gpsr_smach.dialogue.open_challenge import explain_plan
from gpsr_smach.recovery import ObjectSearch, placements_to_search
from gpsr_smach.subtasks import PlanKey, initial_userdata
from gpsr_smach.unsaid import category_zone, chosen_object, heard_name, placement_for
from interpretation.actions import Marker, default_catalogue, param_kinds
from interpretation.tasks import TaskList
from states.action_state import FromUserdata, resolve
from states.find_objects import FindObjectsState
from states.grasp import GraspState
from states.guide_person import GuidePersonState
from states.move_arm import MoveArmState
from states.release import ReleaseState
from states.say import SayState
from tests.gpsr_smach.test_compiler_plans import FakeContext, check
from world_model.arena import load_arena
from world_model.world import WorldModel

CATEGORY = [("update_object_location", ["snacks", "kitchen"]), ("get_object", ["snacks", "kitchen"]),
            ("put_object_in_location", ["bookcase", "snacks"])]
CATEGORY_TO_ME = [("update_object_location", ["snacks", "office"]), ("get_object", ["snacks", "office"]),
                  ("save_position", ["current_loc"]), ("deliver_in_position", ["snacks", "current_loc"])]
ROOM_SOURCE = [("update_object_location", ["coke", "kitchen"]), ("get_object", ["coke", "kitchen"]),
               ("save_position", ["current_loc"]), ("deliver_in_position", ["coke", "current_loc"])]
ROOM_DESTINATION = [("get_object", ["coke"]), ("put_object_in_location", ["kitchen", "coke"])]
ANYONE = [("find_person_in_room", ["bed"]), ("wait_for_user_instruction", ["a_question"])]
ASK_ROOM = [("ask_operator", ["room"]), ("find_person_in_room", ["noah", "kitchen"]), ("guide_person", ["noah", "room"])]


@pytest.fixture()
def compiler() -> PlanCompiler:
    return PlanCompiler(FakeContext(WorldModel(load_arena("leipzig_2016"))))  # type: ignore[arg-type]


def tasks(pairs: list[tuple[str, list[str]]]) -> TaskList:
    return TaskList.of(pairs)


def children(plan: Any, label: str) -> list[str]:
    return [c for c in plan.machine.get_children()[label].get_children()
            if c not in ("CHECK_PRECONDITIONS", "ANNOUNCE_FAILURE", "ANNOUNCE_SKIP")]


def leaves(state: Any) -> list[Any]:
    if isinstance(state, smach.StateMachine):
        return [leaf for child in state.get_children().values() for leaf in leaves(child)]
    return [state]


def task_leaves(plan: Any, label: str) -> list[Any]:
    return leaves(plan.machine.get_children()[label])


def labelled(states: list[Any], label: str) -> list[Any]:
    return [s for s in states if getattr(s, "label", "") == label]


def of_type(plan: Any, label: str, kind: type) -> list[Any]:
    return [s for s in task_leaves(plan, label) if isinstance(s, kind)]


def userdata(**values: Any) -> Any:
    ud = smach.UserData()
    for key, value in {**initial_userdata(), **values}.items():
        ud[key] = value
    return ud


# ---------------------------------------------------------------------------- kinds


def test_a_word_has_its_umbrella_kind_and_its_noun_type(compiler: PlanCompiler) -> None:
    kinds = param_kinds(compiler.arena)
    assert kinds("snacks") == {"object", "category"} and kinds("coke") == {"object"}
    assert kinds("kitchen") == {"place", "room"} and kinds("bookcase") == {"place", "placement"}
    assert kinds("bed") == {"place", "beacon"} and kinds("room") == {"marker"} and kinds("man") == {"person"}
    assert Marker("room") is Marker.ROOM


def test_the_plan_keys_start_empty() -> None:
    ud = initial_userdata()
    assert ud[PlanKey.CHOSEN] == {} and ud[PlanKey.TOLD] == {}
    assert initial_userdata()[PlanKey.CHOSEN] is not ud[PlanKey.CHOSEN]  # a fresh dict per plan


# ---------------------------------------------------------------------------- a category


def test_a_category_task_list_compiles_to_a_search_that_chooses(compiler: PlanCompiler) -> None:
    plan = compiler.compile(tasks(CATEGORY))
    assert children(plan, "STEP_2_GET_OBJECT") == ["ASK_FOR", "GO_TO_ATTEMPTS", "ATTEND_ATTEMPTS",
                                                   "FIND_OBJECT_ATTEMPTS", "SAY_FOUND", "MOVE_ARM_ATTEMPTS",
                                                   "GRASP_ATTEMPTS"]
    find, = of_type(plan, "STEP_2_GET_OBJECT", FindObjectsState)
    assert find.category == "snacks"
    assert PlanKey.CHOSEN in find.get_registered_output_keys() and PlanKey.CHOSEN in find.get_registered_input_keys()
    # the key is declared all the way up: task container and plan hand it on
    get = plan.machine.get_children()["STEP_2_GET_OBJECT"]
    assert PlanKey.CHOSEN in get.get_registered_output_keys()
    put = plan.machine.get_children()["STEP_3_PUT_OBJECT_IN_LOCATION"]
    assert PlanKey.CHOSEN in put.get_registered_input_keys()
    assert plan.machine.userdata[PlanKey.CHOSEN] == {}


def test_reach_grasp_and_the_later_release_read_the_object_chosen(compiler: PlanCompiler) -> None:
    plan = compiler.compile(tasks(CATEGORY))
    ud = userdata(chosen={"snacks": "pringles"})
    reach = [m for m in of_type(plan, "STEP_2_GET_OBJECT", MoveArmState) if m.pose == "reach"]
    grasp, = of_type(plan, "STEP_2_GET_OBJECT", GraspState)
    release, = of_type(plan, "STEP_3_PUT_OBJECT_IN_LOCATION", ReleaseState)
    assert [resolve(m.object_name, ud) for m in reach] == ["pringles"]
    assert resolve(grasp.object_name, ud) == "pringles"
    assert resolve(release.object_name, ud) == "pringles" and release.location == "bookcase"
    say, = labelled(of_type(plan, "STEP_2_GET_OBJECT", SayState), "SAY_FOUND")
    assert resolve(say.text, ud) == "I found the pringles. I will take it."


def test_a_handover_and_a_delivery_of_a_category_hand_over_the_object_chosen(compiler: PlanCompiler) -> None:
    plan = compiler.compile(tasks(CATEGORY_TO_ME))
    release, = of_type(plan, "STEP_4_DELIVER_IN_POSITION", ReleaseState)
    assert resolve(release.object_name, userdata(chosen={"snacks": "chips"})) == "chips"
    handover = compiler.compile(TaskList.of([("find_person_in_room", ["anna", "kitchen"]),
                                             ("handover_object", ["snacks"])]))
    release, = of_type(handover, "STEP_2_HANDOVER_OBJECT", ReleaseState)
    assert resolve(release.object_name, userdata(chosen={"snacks": "chips"})) == "chips"


def test_the_release_precondition_holds_the_object_chosen_not_the_word(compiler: PlanCompiler) -> None:
    world = compiler.ctx.world
    plan = compiler.compile(tasks(CATEGORY))
    run = plan.machine.get_children()["STEP_3_PUT_OBJECT_IN_LOCATION"].get_children()["CHECK_PRECONDITIONS"]
    world.taken("pringles", 1.0)
    assert run.execute(userdata(chosen={"snacks": "pringles"})) == "ok"
    assert run.execute(userdata(chosen={"snacks": "chips"})) == "unmet"  # chose chips, holds pringles
    failure = plan.context.runs[3].failure
    assert failure is not None and failure.message == \
        "I cannot put the snacks on the bookcase because I do not have the chips"
    assert run.execute(userdata()) == "ok"  # nothing chosen in this plan: the snack held counts


def test_a_category_is_searched_where_said_its_usual_place_first(compiler: PlanCompiler) -> None:
    arena = compiler.arena
    assert placements_to_search(arena, "office", "snacks") == ["desk", "drawer"]
    kitchen = placements_to_search(arena, "kitchen", "drinks")
    assert kitchen[0] == "bookcase" and set(kitchen) == {n for n, loc in arena.placements.items()
                                                         if loc.room == "kitchen"}
    assert placements_to_search(arena, "bar", "drinks") == ["bar"]


def test_with_no_place_a_category_is_looked_for_where_it_usually_is(compiler: PlanCompiler) -> None:
    world = compiler.ctx.world
    assert category_zone(world, "drinks") == "bookcase"
    plan = compiler.compile(TaskList.of([("get_object", ["drinks"])]))
    go, = labelled(task_leaves(plan, "STEP_1_GET_OBJECT"), "GO_TO")
    assert resolve(go.target, userdata(search=ObjectSearch())).place == "bookcase"
    ask = plan.machine.get_children()["STEP_1_GET_OBJECT"].get_children()["ASK_FOR"]
    assert ask.get_children()["CHECK_KNOWN"].execute(smach.UserData()) == "known"  # nothing to ask


def test_a_category_nobody_placed_is_asked_for_and_the_answer_searched() -> None:
    arena = load_arena("leipzig_2016")
    drinks = replace(arena.categories["drinks"], default_location=None)
    arena = replace(arena, categories={**arena.categories, "drinks": drinks})
    world = WorldModel(arena)
    assert category_zone(world, "drinks") == "bookcase"  # no usual place: where the beliefs put the tea
    for obj in drinks.objects:
        zone = world.location_of(obj)
        if zone:
            world.not_found_at(obj, zone, 1.0)
    assert category_zone(world, "drinks") is None
    plan = PlanCompiler(FakeContext(world)).compile(TaskList.of([("get_object", ["drinks"])]))  # type: ignore[arg-type]
    assert "ask you where to find any drinks" in plan.explanation
    ask = plan.machine.get_children()["STEP_1_GET_OBJECT"].get_children()["ASK_FOR"]
    assert ask.get_children()["CHECK_KNOWN"].execute(smach.UserData()) == "unknown"
    question, = labelled(leaves(ask), "ASK")
    assert question.text == "Where can I find the drinks?"
    ud = userdata(heard="they are in the office", search=ObjectSearch())
    assert ask.get_children()["UNDERSTAND"].execute(ud) == "succeeded"
    assert ud[PlanKey.SEARCH].candidates == ["desk", "drawer"]


# ---------------------------------------------------------------------------- a room


def test_a_room_as_source_searches_each_of_its_placements(compiler: PlanCompiler) -> None:
    plan = compiler.compile(tasks(ROOM_SOURCE))
    assert children(plan, "STEP_2_GET_OBJECT") == ["ASK_FOR", "GO_TO_ATTEMPTS", "ATTEND_ATTEMPTS",
                                                   "FIND_OBJECT_ATTEMPTS", "MOVE_ARM_ATTEMPTS", "GRASP_ATTEMPTS"]
    arena = compiler.arena
    kitchen = placements_to_search(arena, "kitchen", "coke", hint="kitchen_table")
    assert kitchen[:2] == ["kitchen_table", "bookcase"] and len(kitchen) == 7


def test_a_room_as_destination_chooses_a_placement_and_says_it(compiler: PlanCompiler) -> None:
    plan = compiler.compile(tasks(ROOM_DESTINATION))
    assert children(plan, "STEP_2_PUT_OBJECT_IN_LOCATION") == [
        "CHOOSE_PLACEMENT", "GO_TO_PLACEMENT_ATTEMPTS", "ATTEND_ATTEMPTS", "MOVE_ARM_ATTEMPTS", "RELEASE_ATTEMPTS",
        "SAY_PLACED"]
    put = plan.machine.get_children()["STEP_2_PUT_OBJECT_IN_LOCATION"]
    ud = userdata()
    assert put.get_children()["CHOOSE_PLACEMENT"].execute(ud) == "succeeded"
    assert ud[PlanKey.CHOSEN] == {"kitchen": "bookcase"}  # drinks usually stand on the bookcase
    go, = labelled(task_leaves(plan, "STEP_2_PUT_OBJECT_IN_LOCATION"), "GO_TO_PLACEMENT")
    release, = of_type(plan, "STEP_2_PUT_OBJECT_IN_LOCATION", ReleaseState)
    place, = [m for m in of_type(plan, "STEP_2_PUT_OBJECT_IN_LOCATION", MoveArmState) if m.pose == "place"]
    assert resolve(go.target, ud).place == "bookcase"
    assert resolve(release.location, ud) == "bookcase" and resolve(place.location, ud) == "bookcase"
    said, = labelled(of_type(plan, "STEP_2_PUT_OBJECT_IN_LOCATION", SayState), "SAY_PLACED")
    assert resolve(said.text, ud) == "I put the coke on the bookcase."


def test_the_placement_chosen_in_a_room(compiler: PlanCompiler) -> None:
    arena = compiler.arena
    assert placement_for(arena, "kitchen", "coke") == "bookcase"       # its category's usual place
    assert placement_for(arena, "kitchen", "drinks") == "bookcase"     # a category word: the same
    assert placement_for(arena, "office", "soap") == "desk"            # else the first by name
    assert placement_for(arena, "living_room", "coke") == "living_shelf"  # never the trash bin
    assert placement_for(arena, "living_room", "soap") == "living_shelf"
    assert placement_for(arena, "bedroom", "apple") == "bedside"


def test_a_room_destination_of_a_category_word_uses_the_object_chosen(compiler: PlanCompiler) -> None:
    plan = compiler.compile(TaskList.of(CATEGORY[:2] + [("put_object_in_location", ["office", "snacks"])]))
    choose = plan.machine.get_children()["STEP_3_PUT_OBJECT_IN_LOCATION"].get_children()["CHOOSE_PLACEMENT"]
    ud = userdata(chosen={"snacks": "pringles"})
    assert choose.execute(ud) == "succeeded"
    assert ud[PlanKey.CHOSEN] == {"snacks": "pringles", "office": "desk"}


# ---------------------------------------------------------------------------- a person


def test_an_unnamed_person_at_a_beacon_is_anyone_there(compiler: PlanCompiler) -> None:
    plan = compiler.compile(tasks(ANYONE))
    assert children(plan, "STEP_1_FIND_PERSON_IN_ROOM") == ["GO_TO_PLACE_ATTEMPTS", "FIND_PERSON_ATTEMPTS",
                                                            "GO_TO_PERSON_ATTEMPTS"]
    find, = labelled(task_leaves(plan, "STEP_1_FIND_PERSON_IN_ROOM"), "FIND_PERSON")
    assert resolve(find.name) == "" and resolve(find.room) == "bedroom"


# ---------------------------------------------------------------------------- the room asked for


def test_the_room_is_asked_first_and_the_guide_reads_it(compiler: PlanCompiler) -> None:
    plan = compiler.compile(tasks(ASK_ROOM))
    ask = plan.machine.get_children()["STEP_1_ASK_OPERATOR"].get_children()["ASK_WHICH"]
    assert list(ask.get_children()) == ["ASK", "LISTEN_ATTEMPTS", "UNDERSTAND", "SAY_TOLD"]
    question, = labelled(leaves(ask), "ASK")
    assert question.text == "You asked me to guide Noah to the room. Which room do you mean?"
    assert PlanKey.TOLD in plan.machine.get_children()["STEP_1_ASK_OPERATOR"].get_registered_output_keys()
    ud = userdata(heard="the living room please")
    assert ask.get_children()["UNDERSTAND"].execute(ud) == "succeeded"
    assert ud[PlanKey.TOLD] == {"room": "living_room"}
    guide, = of_type(plan, "STEP_3_GUIDE_PERSON", GuidePersonState)
    assert isinstance(guide.place, FromUserdata) and resolve(guide.place, ud) == "living_room"
    follow_me, = labelled(of_type(plan, "STEP_3_GUIDE_PERSON", SayState), "SAY_FOLLOW_ME")
    assert resolve(follow_me.text, ud) == "Please follow me to the living room."


def test_an_answer_without_a_room_is_not_understood(compiler: PlanCompiler) -> None:
    plan = compiler.compile(tasks(ASK_ROOM))
    ask = plan.machine.get_children()["STEP_1_ASK_OPERATOR"].get_children()["ASK_WHICH"]
    ud = userdata(heard="the bookcase")
    assert ask.get_children()["UNDERSTAND"].execute(ud) == "failed" and ud[PlanKey.TOLD] == {}
    failure = plan.context.runs[1].failure
    assert failure is not None and (failure.reason, failure.message) == (
        "NOT_UNDERSTOOD", "I did not understand which room you mean")
    assert heard_name(compiler.arena, "take him to the bedroom", "room") == "bedroom"


def test_a_task_needing_a_room_nobody_named_is_skipped(compiler: PlanCompiler) -> None:
    plan = compiler.compile(tasks(ASK_ROOM))
    guide = plan.machine.get_children()["STEP_3_GUIDE_PERSON"].get_children()["CHECK_PRECONDITIONS"]
    assert guide.execute(userdata(person_found=True)) == "unmet"
    failure = plan.context.runs[3].failure
    assert failure is not None and (failure.reason, failure.message) == (
        "NOT_FOUND", "I cannot guide Noah to the room because I do not know which room you mean")
    assert guide.execute(userdata(person_found=True, told={"room": "bedroom"})) == "ok"
    # the ask itself needs nothing, and a task naming no marker is not held up
    asking = plan.machine.get_children()["STEP_1_ASK_OPERATOR"].get_children()["CHECK_PRECONDITIONS"]
    assert asking.execute(userdata()) == "ok"
    assert check(plan, "STEP_2_FIND_PERSON_IN_ROOM") == "ok"


def test_go_find_and_follow_read_the_room_named_too(compiler: PlanCompiler) -> None:
    plan = compiler.compile(TaskList.of([("ask_operator", ["room"]), ("go_to_location", ["room"]),
                                         ("find_person_in_room", ["anna", "room"]), ("follow_person", ["anna", "room"])]))
    ud = userdata(told={"room": "bedroom"})
    go, = labelled(task_leaves(plan, "STEP_2_GO_TO_LOCATION"), "GO_TO_PLACE")
    assert resolve(go.target, ud).place == "bedroom"
    find, = labelled(task_leaves(plan, "STEP_3_FIND_PERSON_IN_ROOM"), "FIND_PERSON")
    assert resolve(find.room, ud) == "bedroom"
    follow, = labelled(task_leaves(plan, "STEP_4_FOLLOW_PERSON"), "FOLLOW_PERSON")
    assert resolve(follow.until_room, ud) == "bedroom"


def test_chosen_object_of_a_word(compiler: PlanCompiler) -> None:
    world = compiler.ctx.world
    assert chosen_object(world, {}, "coke") == "coke"
    assert chosen_object(world, {"snacks": "chips"}, "snacks") == "chips"
    assert chosen_object(world, {}, "snacks") is None
    world.taken("pretzels", 1.0)
    assert chosen_object(world, {}, "snacks") == "pretzels"


# ---------------------------------------------------------------------------- what the robot says


@pytest.mark.parametrize(("task_list", "said"), [
    (CATEGORY, "step 1, I will go to the kitchen, where I expect to find some snacks; step 2, I will look for a "
               "snacks in the kitchen and take the first I find; step 3, I will put the snacks I took on the bookcase."),
    ([("get_object", ["drinks", "bar"])], "step 1, I will look for a drinks on the bar and take the first I find."),
    ([("get_object", ["drinks"])],
     "step 1, I will look for a drinks where they usually are (asking you if I do not know) and take the first I find."),
    (ROOM_DESTINATION, "step 2, I will put the coke on a placement of the kitchen."),
    (ROOM_SOURCE, "step 2, I will look for the coke on each placement of the kitchen until I find it, and grasp it;"),
    (ASK_ROOM, "step 1, I will ask you which room you mean before I start; step 2, I will look for Noah in the "
               "kitchen and approach; step 3, I will ask Noah to follow me to the room you name."),
    (ANYONE, "step 1, I will look for anyone at the bed and approach them; step 2, I will listen to a question"),
])
def test_the_explanation_says_what_will_be_found_out_and_how(compiler: PlanCompiler,
                                                            task_list: list[tuple[str, list[str]]], said: str) -> None:
    assert said in explain_plan(tasks(task_list), arena=compiler.arena)


def test_without_the_arena_the_explanation_keeps_its_plain_phrases() -> None:
    assert explain_plan(tasks([("get_object", ["coke", "kitchen_table"])])) == \
        "My plan has 1 step: step 1, I will find the coke on the kitchen table, align with it and grasp it."
    assert "ask you which room you mean before I start" in explain_plan(tasks(ASK_ROOM))


def test_the_compiled_plans_explanation_and_announcements(compiler: PlanCompiler) -> None:
    assert compiler.compile(tasks(CATEGORY)).explanation == (
        "First I will go to the kitchen, then look for any snacks there, then pick up the first one I see, then go to "
        "the bookcase, and finally put it on the bookcase.")
    assert compiler.compile(tasks(ASK_ROOM)).explanation.startswith("First I will ask you which room you mean, ")
    assert "put it on a placement of the kitchen, and finally tell you where I put it" in \
        compiler.compile(tasks(ROOM_DESTINATION)).explanation
    plan = compiler.compile(tasks(ROOM_DESTINATION[1:]))
    assert check(plan, "STEP_1_PUT_OBJECT_IN_LOCATION") == "unmet"
    failure = plan.context.runs[1].failure
    assert failure is not None and failure.message == "I cannot put the coke in the kitchen because I do not have the coke"


def test_ask_operator_is_confirmed_by_its_record() -> None:
    from interpretation.paraphrase import paraphrase
    assert paraphrase(tasks(ASK_ROOM)).startswith("You want me to ask you which room you mean, ")
    record = default_catalogue()["ask_operator"]
    assert record.evaluation.skills == ("say", "listen", "say") and not record.staging


def test_the_fake_runner_asks_then_finds_then_guides() -> None:
    from gpsr_smach.evaluation.fake import FakeRunner
    from gpsr_smach.evaluation.jobs import CommandJob
    job = CommandJob(0, "guide noah from the kitchen to the room", tasks(ASK_ROOM).to_list())
    record = FakeRunner("ideal", 1, recovery=True).run(job)
    assert [a.skill for a in record.attempts if a.step == 1] == ["say", "listen", "say"]
    assert record.outcome == "succeeded"


def test_the_exit_is_the_arenas_entrance_door(compiler: PlanCompiler) -> None:
    plan = compiler.compile(tasks([("find_person_in_room", ["noah", "sink"]), ("guide_person", ["noah", "exit"])]))
    guide, = of_type(plan, "STEP_2_GUIDE_PERSON", GuidePersonState)
    assert guide.place == compiler.ctx.world.arena.entrance_door == "entrance"
    assert param_kinds(compiler.ctx.world.arena)("exit") == {"place", "door"}
