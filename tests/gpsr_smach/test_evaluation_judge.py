"""The evaluation's staging from the truth (`presumed`), its judge and the score sheet's
points, without ROS: synthetic truths and words."""

from __future__ import annotations

from pathlib import Path
from types import SimpleNamespace
from typing import Any

import pytest

from gpsr_smach.evaluation.config import parse_config
from gpsr_smach.evaluation.jobs import CommandJob, jobs_from_file
from gpsr_smach.evaluation.judge import CHECKS, Scene, judge
from gpsr_smach.evaluation.points import COMMAND_MAX, command_points, rounds, summarise
from gpsr_smach.evaluation.presumed import PRESUMES, presume
from gpsr_smach.evaluation.records import Judged, record_from_summary
from interpretation.actions import default_catalogue
from world_model.arena import Arena, load_arena


@pytest.fixture(scope="module")
def arena() -> Arena:
    return load_arena("leipzig_2016")


def task(step: int, action: str, *params: str) -> dict[str, Any]:
    return {"plan": "user_speech", "action_type": action, "params": list(params), "step": step}


def entity(name: str, kind: str = "object", **fields: Any) -> SimpleNamespace:
    base = {"x": 0.0, "y": 0.0, "room": "", "location": "", "held_by": "", "posture": "",
            "gesture": "", "clothes": ""}
    return SimpleNamespace(name=name, kind=kind, **{**base, **fields})


def test_every_record_names_a_known_presumption_and_check() -> None:
    for record in default_catalogue().records.values():
        assert record.evaluation.presumes in ("", *PRESUMES), record.name
        assert record.evaluation.judge in ("", *CHECKS), record.name


def test_a_described_person_is_staged_with_their_looks(arena: Arena) -> None:
    job = CommandJob(2, "t", [task(1, "find_person_in_room", "man", "kitchen", "red", "jacket"),
                              task(2, "guide_person", "man", "bedroom")], people={"man": "kitchen"})
    presumed = presume(job, arena)
    actor = presumed.actors[1]
    assert presumed.actors[2] == actor                      # the guide is about the one found
    staged = presumed.people[actor]
    assert staged.at == "kitchen" and staged.clothes is not None
    assert (staged.clothes.colour, staged.clothes.garment) == ("red", "jacket")
    assert presume(job, arena) == presumed                  # the same on every run


def test_a_count_stages_what_it_counts_and_a_category_one_of_it(arena: Arena) -> None:
    job = CommandJob(4, "t", [task(1, "count_people", "kitchen", "sitting"),
                              task(2, "count_objects", "drinks", "desk"),
                              task(3, "get_object", "snacks", "bookcase")])
    presumed = presume(job, arena)
    sitting = [n for n, s in presumed.people.items() if s.at == "kitchen" and s.posture == "sitting"]
    assert 1 <= len(sitting) <= 3
    drinks = [o for o, p in presumed.objects.items() if p == "desk"]
    assert drinks and all(arena.objects[o].category == "drinks" for o in drinks)
    assert [o for o, p in presumed.objects.items() if p == "bookcase" and arena.objects[o].category == "snacks"]


def test_a_person_to_meet_is_unknown_and_one_told_is_someone_else(arena: Arena) -> None:
    job = CommandJob(0, "t", [task(1, "meet_person", "anna", "kitchen"),
                              task(2, "tell_person_info", "name", "desk", "sink")], people={"anna": "kitchen"})
    presumed = presume(job, arena)
    assert presumed.people["anna"].known is False
    asked, told = presumed.actors[2], presumed.told[2]
    assert asked != told and {presumed.people[asked].at, presumed.people[told].at} == {"desk", "sink"}


def _judge(arena: Arena, tasks: list[dict[str, Any]], before: list[Any], after: list[Any],
           speech: tuple[str, ...] = (), job_people: dict[str, str] | None = None) -> tuple[str, ...]:
    presumed = presume(CommandJob(0, "t", tasks, people=job_people or {}), arena)
    scene = Scene({e.name: e for e in before}, {e.name: e for e in after}, speech)
    return judge(tasks, True, arena, presumed, scene).problems


def test_a_count_is_judged_by_the_number_said(arena: Arena) -> None:
    tasks = [task(1, "count_objects", "drinks", "desk")]
    before = [entity("coke", location="desk"), entity("beer", location="desk"), entity("chips", location="desk")]
    assert _judge(arena, tasks, before, before, ("I counted 2 drinks on the desk.",)) == ()
    wrong = _judge(arena, tasks, before, before, ("I counted 3 drinks on the desk.",))
    assert wrong and "said 3" in wrong[0] and "truth is 2" in wrong[0]
    assert _judge(arena, tasks, before, before, ("Hello.",))             # never told
    assert _judge(arena, tasks, [entity("chips", location="desk")], [], ("I did not see any drinks on the desk.",)) == ()


def test_a_placed_or_delivered_object_is_judged_where_it_is(arena: Arena) -> None:
    put = [task(1, "update_object_location", "coke", "desk"), task(2, "get_object", "coke", "desk"),
           task(3, "put_object_in_location", "trash_bin", "coke")]
    before = [entity("coke", location="desk")]
    assert _judge(arena, put, before, [entity("coke", location="trash_bin")]) == ()
    assert _judge(arena, put, before, [entity("coke", held_by="robot")])
    bring = [task(1, "get_object", "coke", "desk"), task(2, "save_position", "current_loc"),
             task(3, "deliver_in_position", "coke", "current_loc")]
    assert _judge(arena, bring, before, [entity("coke", held_by="operator")]) == ()
    assert _judge(arena, bring, before, [entity("coke", location="desk")])


def test_a_guided_person_is_judged_by_the_room_they_are_in(arena: Arena) -> None:
    tasks = [task(1, "find_person_in_room", "anna", "kitchen"), task(2, "guide_person", "anna", "bedroom")]
    robot = entity("robot", "robot", room="bedroom")
    ok = [robot, entity("anna", "person", room="bedroom")]
    assert _judge(arena, tasks, ok, ok, job_people={"anna": "kitchen"}) == ()
    left = [robot, entity("anna", "person", room="corridor")]
    assert "not at the bedroom" in _judge(arena, tasks, left, left, job_people={"anna": "kitchen"})[0]


def test_the_info_told_must_be_the_persons(arena: Arena) -> None:
    tasks = [task(1, "tell_person_info", "pose", "desk")]
    actor = presume(CommandJob(0, "t", tasks), arena).actors[1]
    truth = [entity(actor, "person", posture="sitting")]
    assert _judge(arena, tasks, truth, truth, ("The person at the desk is sitting.",)) == ()
    assert _judge(arena, tasks, truth, truth, ("The person at the desk is standing.",))


def test_the_extreme_object_must_be_the_truths(arena: Arena) -> None:
    on_desk = [n for n, o in arena.objects.items() if o.start == "desk"][:3]
    heaviest = max(on_desk, key=lambda n: arena.objects[n].mass)
    lightest = min(on_desk, key=lambda n: arena.objects[n].mass)
    truth = [entity(n, location="desk") for n in on_desk]
    tasks = [task(1, "tell_extreme_object", "heaviest", "desk")]
    said = f"The heaviest object on the desk is the {arena.display(heaviest)}."
    assert _judge(arena, tasks, truth, truth, (said,)) == ()
    if lightest != heaviest:
        assert _judge(arena, tasks, truth, truth, (f"The heaviest object on the desk is the {arena.display(lightest)}.",))


def _record(index: int, truth: bool = True, solved: bool = True, sim_s: float = 60.0) -> Any:
    tasks = [task(1, "go_to_location", "kitchen")]
    summary = {"text": "t", "tasks": tasks, "outcomes": [], "explanation": "go to the kitchen",
               "outcome": "succeeded" if solved else "failed"}
    rec = record_from_summary(index, True, summary, sim_s=sim_s)
    rec.truth_tasks = tasks if truth else [task(1, "go_to_location", "bedroom")]
    rec.judged = ()
    return rec


def test_points_follow_the_score_sheet() -> None:
    assert command_points(_record(0)).total == COMMAND_MAX == 430
    misread = _record(1, truth=False)
    assert command_points(misread).total == 0 and not misread.solved
    assert misread.verdict_reason == Judged.MISREAD
    assert command_points(_record(2, solved=False)).total == 180          # understood and shown
    # a round of three over the time limit: the third command ends late and earns nothing
    played = rounds([_record(0, sim_s=200), _record(1, sim_s=200), _record(2, sim_s=200)])
    assert [c.total for c in played[0].commands] == [430, 430, 0] and played[0].late == 1
    summary = summarise([_record(i) for i in range(4)])
    assert summary.rounds == 2 and summary.total == 4 * 430 and summary.late == 0


def test_commands_file_lines_get_the_readers_truth(tmp_path: Path, arena: Arena) -> None:
    path = tmp_path / "commands.txt"
    path.write_text("# official generator\ntell me how many drinks there are on the desk\n"
                    "\nplease dance a little\n", encoding="utf-8")
    jobs = jobs_from_file(path, "gpsr2024", "leipzig_2016")
    assert [j.text for j in jobs] == ["tell me how many drinks there are on the desk", "please dance a little"]
    assert jobs[0].structure == "countObjOnPlcmt" and jobs[0].tasks[0]["params"] == ["drinks", "desk"]
    assert jobs[1].unmatched and not jobs[1].tasks
    config = parse_config(["--commands-file", str(path)])
    assert config.grammar == "gpsr2024" and f"--commands-file {path}" in config.command_line()


def test_a_line_without_truth_fails_in_the_fake_run(tmp_path: Path) -> None:
    from gpsr_smach.evaluation.cli import run

    path = tmp_path / "commands.txt"
    path.write_text("tell me how many drinks there are on the desk\nplease dance a little\n", encoding="utf-8")
    config = parse_config(["--commands-file", str(path), "--runner", "fake", "--recovery", "on",
                           "--profile", "ideal", "--out", str(tmp_path / "out"), "--no-progress"])
    result = run(config)
    records = sorted(result.modes[0].records, key=lambda r: r.index)
    assert result.config.commands == 2
    assert records[1].reason == Judged.NO_TRUTH and not records[1].solved


def test_anyone_who_fits_the_description_will_do(arena: Arena) -> None:
    """"Give it to the standing person in the office": another standing person there who got
    it is as good as the stand-in; a sitting one is not."""
    tasks = [task(1, "get_object", "coke", "desk"), task(2, "find_person_in_room", "man", "office", "standing"),
             task(3, "handover_object", "coke")]
    presumed = presume(CommandJob(0, "t", tasks, people={"man": "office"}), arena)
    actor = presumed.actors[2]
    before = [entity("coke", location="desk"), entity(actor, "person", room="office", posture="standing"),
              entity("bystander", "person", room="office", posture="standing"),
              entity("seated", "person", room="office", posture="sitting")]
    after = lambda holder: [*before[1:], entity("coke", held_by=holder)]  # noqa: E731
    scene = lambda holder: Scene({e.name: e for e in before}, {e.name: e for e in after(holder)})  # noqa: E731
    assert judge(tasks, True, arena, presumed, scene("bystander")).solved
    assert not judge(tasks, True, arena, presumed, scene("seated")).solved


def test_a_person_lying_in_bed_stands_where_they_are_met(arena: Arena) -> None:
    lying = next(n for n, p in arena.people.items() if p.posture == "lying")
    presumed = presume(CommandJob(0, "t", [task(1, "meet_person", lying, "office")], people={lying: "office"}), arena)
    assert presumed.people[lying].posture == "standing"
    counted = presume(CommandJob(0, "t", [task(1, "count_people", "office", "lying")]), arena)
    assert all(s.posture == "lying" for s in counted.people.values())


def test_a_person_guided_to_a_door_ends_near_it(arena: Arena) -> None:
    door = arena.doors[arena.entrance_door]
    tasks = [task(1, "find_person_in_room", "anna", "kitchen"), task(2, "guide_person", "anna", "exit")]
    x, y = door.center
    near = [entity("anna", "person", room="corridor", x=x + 1.0, y=y)]
    far = [entity("anna", "person", room="corridor", x=x + 4.0, y=y)]
    assert _judge(arena, tasks, far, near, job_people={"anna": "kitchen"}) == ()
    assert _judge(arena, tasks, far, far, job_people={"anna": "kitchen"})


def test_the_room_left_unsaid_is_the_one_the_operator_named(arena: Arena) -> None:
    """Category III "guide him to the room": the judge reads "room" as the operator's answer;
    a follow with more tasks after it is not judged by where the robot ends."""
    tasks = [task(1, "ask_operator", "room"), task(2, "find_person_in_room", "anna", "kitchen"),
             task(3, "guide_person", "anna", "room"), task(4, "follow_person", "anna"),
             task(5, "go_to_location", "bedroom")]
    job = CommandJob(0, "t", tasks, people={"anna": "kitchen"}, answers={"room": "office"})
    presumed = presume(job, arena)
    before = [entity("robot", "robot", room="kitchen"), entity("anna", "person", room="kitchen", x=9.0)]
    after = [entity("robot", "robot", room="bedroom"), entity("anna", "person", room="office", x=9.0)]
    scene = Scene({e.name: e for e in before}, {e.name: e for e in after})
    assert judge(tasks, True, arena, presumed, scene).solved
    after[1] = entity("anna", "person", room="kitchen")
    scene = Scene({e.name: e for e in before}, {e.name: e for e in after})
    assert "not at the office" in judge(tasks, True, arena, presumed, scene).problems[0]


def test_a_person_met_then_found_elsewhere_walks_there_once_met(arena: Arena) -> None:
    tasks = [task(1, "meet_person", "anna", "dining_table"), task(2, "find_person_in_room", "anna", "living_room")]
    presumed = presume(CommandJob(0, "t", tasks, people={"anna": "dining_table"}), arena)
    staged = presumed.people["anna"]
    assert (staged.at, staged.known, staged.after_met) == ("dining_table", False, "living_room")
