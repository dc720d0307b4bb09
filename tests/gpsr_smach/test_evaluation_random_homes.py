"""A short command set in two generated homes, end to end through ROS: the real simulator and
executor nodes in each home, the ideal profile (no faults), recovery on. In a world without
faults every command of 2016 Category I should succeed wherever the home puts the furniture:
staging stands people and objects where the robot can find them, and the searches cover them."""

import csv
import importlib.util
import json
from pathlib import Path

import pytest

from gpsr_smach.evaluation.cli import main

NODES = ("sim_bridge.simulator_node", "gpsr_smach.node.executor_node")
missing = [m for m in NODES if importlib.util.find_spec(m) is None]
pytestmark = [
    pytest.mark.skipif(bool(missing), reason=f"nodes not built yet: {', '.join(missing)}"),
    pytest.mark.timeout(900),
]
HOMES = ("random:4", "random:7")
COMMANDS = 3


def test_category_one_commands_succeed_in_two_random_homes(tmp_path: Path) -> None:
    out = tmp_path / "sweep"
    argv = ["--arenas", ",".join(HOMES), "--commands", str(COMMANDS), "--grammar", "2016-cat1",
            "--profile", "ideal", "--recovery", "on", "--workers", "1", "--seed", "3",
            "--timeout", "120", "--out", str(out), "--no-progress"]
    assert main(argv) == 0
    with open(out / "arenas.csv", newline="") as fh:
        rows = list(csv.DictReader(fh))
    assert [r["arena"] for r in rows] == list(HOMES)
    for home in HOMES:
        label = home.replace(":", "_")
        with open(out / label / "commands.csv", newline="") as fh:
            commands = list(csv.DictReader(fh))
        assert len(commands) == COMMANDS, home
        assert all(c["as_truth"] == "yes" and not c["staging_problem"] for c in commands), commands
        failed = [(c["text"], c["reason"], c["message"]) for c in commands if c["outcome"] != "succeeded"]
        assert not failed, (home, failed)
    across = json.loads((out / "metrics.json").read_text())["across_arenas"]["on"]
    assert across["command_success_worst"] == pytest.approx(1.0)
