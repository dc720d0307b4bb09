"""Evaluation figures from synthetic command summaries: the exact table 5-14 counts, task and
command rates, failure reasons."""

from gpsr_smach.evaluation.metrics import aggregate, row_of
from gpsr_smach.evaluation.records import (
    Attempt,
    broken_record,
    parse_summary_json,
    record_from_summary,
)
from gpsr_smach.evaluation.thesis import SKILL_ROWS, load_thesis_table


def _a(step, skill, ok, reason=None, **extra):
    return {"step": step, "skill": skill, "success": ok, "reason": reason or ("OK" if ok else "NOT_FOUND"),
            **extra}


def _summaries():
    ok_delivery = {
        "text": "take the coke from the desk and put it on the bar",
        "tasks": [{"plan": "user_speech", "action_type": "get_object", "params": ["coke", "desk"], "step": 1},
                  {"plan": "user_speech", "action_type": "put_object_in_location", "params": ["bar", "coke"], "step": 2}],
        "outcomes": [{"step": 1, "action_type": "get_object", "outcome": "succeeded", "reason": "OK"},
                     {"step": 2, "action_type": "put_object_in_location", "outcome": "succeeded", "reason": "OK"}],
        "outcome": "succeeded",
        "attempts": [_a(1, "navigate", True), _a(1, "find_objects", False), _a(1, "look", True),
                     _a(1, "find_objects", True), _a(1, "grasp", True), _a(2, "navigate", True),
                     _a(2, "release", True, mode="place")],
    }
    failed_handover = {
        "text": "bring the coke to anna in the kitchen",
        "tasks": [{"plan": "user_speech", "action_type": "get_object", "params": ["coke", "desk"], "step": 1},
                  {"plan": "user_speech", "action_type": "find_person_in_room", "params": ["anna", "kitchen"], "step": 2},
                  {"plan": "user_speech", "action_type": "handover_object", "params": ["coke"], "step": 3}],
        "outcomes": [{"step": 1, "action_type": "get_object", "outcome": "failed", "reason": "SLIPPED"},
                     {"step": 2, "action_type": "find_person_in_room", "outcome": "succeeded", "reason": "OK"},
                     {"step": 3, "action_type": "handover_object", "outcome": "skipped", "reason": "NOT_HOLDING"}],
        "outcome": "failed",
        "attempts": [_a(1, "navigate", False, "BLOCKED"), _a(1, "navigate", True),
                     _a(1, "find_objects", True), _a(1, "grasp", False, "SLIPPED"),
                     _a(1, "grasp", False, "SLIPPED"), _a(2, "navigate", True),
                     _a(2, "find_people", True), _a(2, "listen", False, "NO_SPEECH"),
                     _a(3, "release", False, "NOT_HOLDING", mode="handover")],
    }
    return [ok_delivery, failed_handover]


def test_table_5_14_counts_are_exact():
    records = [record_from_summary(i, True, s) for i, s in enumerate(_summaries())]
    m = aggregate(records, recovery=True)
    got = {row: (m.skills[row].success, m.skills[row].failure) for row in SKILL_ROWS}
    assert got == {
        "navigation": (4, 1),
        "object_recognition": (2, 1),
        "face_recognition": (1, 0),
        "grasp_object": (1, 2),
        "place_object": (1, 0),         # the handover release is not a placing
        "speech_recognition": (0, 1),
    }
    assert m.all_skills["look"].total == 1
    assert m.all_skills["release"].total == 2
    assert m.attempt_failure_reasons == {
        "navigation: BLOCKED": 1, "object_recognition: NOT_FOUND": 1,
        "grasp_object: SLIPPED": 2, "speech_recognition: NO_SPEECH": 1}


def test_command_and_task_rates():
    records = [record_from_summary(i, True, s) for i, s in enumerate(_summaries())]
    m = aggregate(records, recovery=True)
    assert m.commands == 2
    assert m.command_success_rate == 0.5
    assert m.task_outcomes == {"succeeded": 3, "failed": 1, "skipped": 1}
    assert m.task_success_rate == 3 / 5
    assert (m.tasks["get_object"].success, m.tasks["get_object"].failure) == (1, 1)
    assert (m.tasks["handover_object"].success, m.tasks["handover_object"].failure) == (0, 1)
    assert m.command_failure_reasons == {"SLIPPED": 1}
    assert m.task_failure_reasons == {"get_object: SLIPPED": 1, "handover_object: NOT_HOLDING": 1}
    assert m.commands_without_attempts == 0


def test_broken_and_not_understood_records():
    broken = broken_record(0, False, "go to the kitchen", [], "INTERNAL", "executor died")
    nu = record_from_summary(1, False, {"text": "blah", "tasks": [], "outcomes": [],
                                        "outcome": "not_understood"})
    no_attempts = record_from_summary(2, False, {"text": "go", "outcome": "succeeded",
                                                 "outcomes": [], "tasks": []})
    m = aggregate([broken, nu, no_attempts], recovery=False)
    assert m.command_outcomes == {"failed": 1, "not_understood": 1, "succeeded": 1}
    assert m.command_failure_reasons == {"INTERNAL": 1, "NOT_UNDERSTOOD": 1}
    assert m.commands_without_attempts == 2   # the broken one has no executor summary
    assert all(t.total == 0 for t in m.skills.values())
    assert m.to_dict()["recovery"] == "off"


def test_row_mapping_and_attempt_parsing():
    assert row_of(Attempt(1, "release", True, "OK")) == "place_object"
    assert row_of(Attempt(1, "release", True, "OK", mode="handover")) is None
    assert row_of(Attempt(1, "say", True, "OK")) is None
    assert row_of(Attempt(1, "find_people", False, "NOT_FOUND")) == "face_recognition"
    assert Attempt.from_dict({"skill": "grasp", "success": False}).reason == "INTERNAL"
    assert parse_summary_json("") is None and parse_summary_json("[1]") is None
    assert parse_summary_json('{"outcome": "failed"}') == {"outcome": "failed"}


def test_thesis_table_is_table_5_14():
    table = load_thesis_table()
    assert list(table) == list(SKILL_ROWS)
    assert (table["grasp_object"].sim_success, table["grasp_object"].real_failure) == (88, 63)
    assert all(r.sim_success + r.sim_failure == 100 for r in table.values())


def test_interpretation_against_ground_truth():
    truth = [{"plan": "user_speech", "action_type": "go_to_location", "params": ["kitchen"], "step": 1}]
    same = record_from_summary(0, True, {"tasks": truth, "outcome": "succeeded", "outcomes": []})
    same.truth_tasks = truth
    other = record_from_summary(1, True, {"tasks": [{**truth[0], "params": ["bar"]}],
                                          "outcome": "failed", "outcomes": []})
    other.truth_tasks = truth
    nu = record_from_summary(2, True, {"tasks": [], "outcome": "not_understood", "outcomes": []})
    nu.truth_tasks = truth
    broken = broken_record(3, True, "t", truth, "INTERNAL", "died")
    assert [r.interpreted_as_truth for r in (same, other, nu, broken)] == [True, False, False, None]
    m = aggregate([same, other, nu, broken], recovery=True)
    assert (m.interpreted_as_truth.success, m.interpreted_as_truth.total) == (1, 3)
