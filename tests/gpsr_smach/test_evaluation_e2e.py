"""A small evaluation end to end through ROS: 3 generated commands under the thesis_sim fault
profile, 2 workers, recovery on and off, the real simulator and executor nodes, traced. Its
outputs exist and agree with each other and with the traces (per-skill counts add up to the
action results the executors recorded), and the same seed gives the same figures."""

import csv
import importlib.util
import json
from collections import Counter
from pathlib import Path

import pytest

from gpsr_smach.evaluation.cli import main
from gpsr_smach.evaluation.metrics import SKILL_TO_ROW
from gpsr_smach.tracing.reader import read_trace

NODES = ("sim_bridge.simulator_node", "gpsr_smach.node.executor_node")
missing = [m for m in NODES if importlib.util.find_spec(m) is None]
pytestmark = [
    pytest.mark.skipif(bool(missing), reason=f"nodes not built yet: {', '.join(missing)}"),
    pytest.mark.timeout(900),
]
COMMANDS = 3


def _run(out: Path) -> dict:
    argv = ["--commands", str(COMMANDS), "--workers", "2", "--profile", "thesis_sim", "--recovery", "both",
            "--seed", "2", "--timeout", "120", "--out", str(out), "--no-progress", "--traces"]
    assert main(argv) == 0
    return {m["recovery"]: m for m in json.loads((out / "metrics.json").read_text())["modes"]}


def _traced_results(out: Path, mode: str) -> Counter:
    """Action results per skill in the traces of one recovery mode."""
    counts: Counter = Counter()
    files = sorted((out / "traces").glob(f"*_recovery_{mode}_start*.rrd"))
    assert len(files) >= 2, files  # one per worker (more after a restart)
    for path in files:
        trace = read_trace(path)
        for event in trace.of_kind("action_result"):
            counts[event.entity.split("/")[1]] += 1
    return counts


def test_a_few_commands_end_to_end(tmp_path: Path) -> None:
    folder = tmp_path / "a"
    first = _run(folder)
    for name in ("commands.csv", "skills.csv", "report.md", "skills.png", "recovery.png", "metrics.json"):
        assert (folder / name).stat().st_size > 0
    with open(folder / "commands.csv", newline="") as fh:
        rows = list(csv.DictReader(fh))
    assert len(rows) == 2 * COMMANDS  # each command with recovery on and off
    assert all(r["reason"] not in ("INTERNAL", "TIMEOUT") for r in rows), rows
    assert all(float(r["sim_s"]) > 0 for r in rows), "the robot did not act in sim time"
    for mode in ("on", "off"):
        figures = first[mode]
        traced = _traced_results(folder, mode)
        assert traced["navigate"] > 0, "the robot never drove"
        # every attempt the table counts is an action result in a trace, and the other way round
        assert sum(t["total"] for t in figures["all_skills"].values()) == sum(traced.values()), (mode, traced)
        for skill, total in traced.items():
            assert figures["all_skills"][skill]["total"] == total, (mode, skill)
        for skill, row in SKILL_TO_ROW.items():
            if skill == "release":  # handovers are releases too, but no "place object" row
                assert figures["skills"][row]["total"] <= traced[skill], (mode, row)
            else:
                assert figures["skills"][row]["total"] == traced[skill], (mode, row)
        in_csv = sum(int(r["n_attempts"]) for r in rows if r["recovery"] == mode)
        assert in_csv == sum(traced.values()), mode
        assert figures["commands_without_attempts"] == 0

    second = _run(tmp_path / "b")
    for mode in ("on", "off"):
        for key in ("command_outcomes", "skills", "task_outcomes"):
            assert second[mode][key] == first[mode][key], (mode, key)
