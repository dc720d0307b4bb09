"""A small evaluation end to end through ROS: 3 generated commands, 1 worker, ideal profile,
the real simulator and executor nodes. Its outputs exist and agree with each other (per-skill
counts add up to the attempts the summaries recorded), and the same seed gives the same
figures."""

import csv
import importlib.util
import json

import pytest

from gpsr_smach.evaluation.cli import main

NODES = ("sim_bridge.simulator_node", "gpsr_smach.executor_node")
missing = [m for m in NODES if importlib.util.find_spec(m) is None]
pytestmark = [
    pytest.mark.skipif(bool(missing), reason=f"nodes not built yet: {', '.join(missing)}"),
    pytest.mark.timeout(600),
]


def _run(out):
    argv = ["--commands", "3", "--workers", "1", "--profile", "ideal", "--recovery", "on",
            "--seed", "2", "--timeout", "120", "--out", str(out), "--no-progress"]
    assert main(argv) == 0
    return json.loads((out / "metrics.json").read_text())["modes"][0]


def test_three_commands_end_to_end(tmp_path):
    first = _run(tmp_path / "a")
    folder = tmp_path / "a"
    for name in ("commands.csv", "skills.csv", "report.md", "skills.png", "recovery.png"):
        assert (folder / name).stat().st_size > 0
    with open(folder / "commands.csv", newline="") as fh:
        rows = list(csv.DictReader(fh))
    assert len(rows) == 3
    assert all(r["reason"] not in ("INTERNAL", "TIMEOUT") for r in rows), rows
    assert all(float(r["sim_s"]) > 0 for r in rows), "the robot did not act in sim time"
    summaries = [json.loads(x)["summary"] for x in (folder / "summaries.jsonl").read_text().splitlines()]
    assert all(isinstance(s.get("attempts"), list) for s in summaries)
    attempts = [a for s in summaries for a in s["attempts"]]
    assert sum(t["total"] for t in first["all_skills"].values()) == len(attempts)
    assert first["skills"]["navigation"]["total"] == sum(a["skill"] == "navigate" for a in attempts)
    assert first["skills"]["navigation"]["total"] > 0, "the robot never drove"
    assert first["commands_without_attempts"] == 0

    second = _run(tmp_path / "b")
    for key in ("command_outcomes", "skills", "task_outcomes"):
        assert second[key] == first[key], key
