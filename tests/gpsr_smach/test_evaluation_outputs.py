"""Evaluation outputs from synthetic records: CSV rows, skills table, markdown report, charts."""

import csv
import json

from gpsr_smach.evaluation.config import EvaluationConfig
from gpsr_smach.evaluation.outputs import OUTPUT_FILES, write_outputs
from gpsr_smach.evaluation.records import broken_record, record_from_summary
from gpsr_smach.evaluation.result import EvaluationResult, ModeResult

SUMMARY = {
    "text": "go to the kitchen",
    "tasks": [{"plan": "user_speech", "action_type": "go_to_location", "params": ["kitchen"], "step": 1}],
    "outcomes": [{"step": 1, "action_type": "go_to_location", "outcome": "succeeded", "reason": "OK"}],
    "outcome": "succeeded",
    "attempts": [{"step": 1, "skill": "navigate", "success": False, "reason": "BLOCKED"},
                 {"step": 1, "skill": "navigate", "success": True, "reason": "OK"}],
}


def _result(tmp_path):
    on = [record_from_summary(0, True, SUMMARY, wall_s=1.5, sim_s=30.0),
          broken_record(1, True, "find anna", [], "TIMEOUT", "cap")]
    off = [record_from_summary(0, False, {**SUMMARY, "outcome": "failed",
                                          "outcomes": [{**SUMMARY["outcomes"][0], "outcome": "failed",
                                                        "reason": "BLOCKED"}],
                                          "attempts": SUMMARY["attempts"][:1]},
                               wall_s=0.5, sim_s=10.0),
           broken_record(1, False, "find anna", [], "INTERNAL", "died")]
    cfg = EvaluationConfig(commands=2, recovery="both", out=tmp_path, runner="fake")
    return EvaluationResult(cfg, [ModeResult(True, on, 2.0), ModeResult(False, off, 1.0)])


def test_every_output_is_written(tmp_path):
    written = write_outputs(_result(tmp_path), tmp_path)
    assert [p.name for p in written] == list(OUTPUT_FILES)
    for path in written:
        assert path.stat().st_size > 0, path
    for png in ("skills.png", "recovery.png"):
        assert (tmp_path / png).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_commands_csv_is_one_row_per_command_and_mode(tmp_path):
    write_outputs(_result(tmp_path), tmp_path)
    with open(tmp_path / "commands.csv", newline="") as fh:
        rows = list(csv.DictReader(fh))
    assert [(r["index"], r["recovery"], r["outcome"], r["reason"]) for r in rows] == [
        ("0", "on", "succeeded", "OK"), ("1", "on", "failed", "TIMEOUT"),
        ("0", "off", "failed", "BLOCKED"), ("1", "off", "failed", "INTERNAL")]
    first = rows[0]
    assert first["text"] == "go to the kitchen"
    assert first["tasks"] == "1:go_to_location(kitchen)"
    assert first["task_outcomes"] == "1:go_to_location:succeeded"
    assert first["attempts"] == "1:navigate:BLOCKED 1:navigate:ok"
    assert (first["n_attempts"], first["n_failed_attempts"]) == ("2", "1")
    assert (first["wall_s"], first["sim_s"]) == ("1.500", "30.000")
    assert json.loads(first["tasks_json"])[0]["action_type"] == "go_to_location"


def test_skills_csv_and_report(tmp_path):
    write_outputs(_result(tmp_path), tmp_path)
    with open(tmp_path / "skills.csv", newline="") as fh:
        rows = {r["skill"]: r for r in csv.DictReader(fh)}
    nav = rows["navigation"]
    assert (nav["recovery_on_success"], nav["recovery_on_failure"], nav["recovery_on_rate"]) == ("1", "1", "0.500")
    assert (nav["recovery_off_success"], nav["recovery_off_failure"]) == ("0", "1")
    assert (nav["thesis_sim_success"], nav["thesis_real_failure"]) == ("80", "25")
    report = (tmp_path / "report.md").read_text()
    assert "| navigation | 1 / 1 (50 %) | 0 / 1 (0 %) | 80 / 20 (80 %) | 75 / 25 (75 %) |" in report
    assert "| on | 2 | 1 | 1 | 0 | 0 | 50 % |" in report
    assert "fake runner" in report
    assert "![skills.png](skills.png)" in report
    metrics = json.loads((tmp_path / "metrics.json").read_text())
    assert metrics["modes"][0]["command_failure_reasons"] == {"TIMEOUT": 1}
    assert metrics["modes"][1]["skills"]["navigation"]["failure"] == 1
