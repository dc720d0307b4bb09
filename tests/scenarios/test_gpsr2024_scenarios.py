"""Scenarios of the 2024-2026 command set (``tests/scenarios/gpsr2024/*.yaml``): commands in
the official generator's wording, each staged from the arena's start, run through ROS on a
simulator and an executor node by the runner of `test_scenarios`, and checked against the
simulator's ground truth or the true answer. A fast test without ROS checks that together they
cover every main structure and follow-up of the command set."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import pytest
import yaml

from interpretation.generate.gpsr2024 import CommandSet
from interpretation.generate.match2024 import Matcher
from world_model.arena import load_arena

HERE = Path(__file__).parent / "gpsr2024"
SCENARIOS = sorted(HERE.glob("*.yaml"))

#: The expectations that check the world or the robot's words, not only the executor's outcome.
GROUND_TRUTH_CHECKS = ("truth", "robot_says")


def scenario_commands() -> list[tuple[str, dict[str, Any]]]:
    """Every command of the 2024 scenario files, with its file's stem."""
    return [(path.stem, command) for path in SCENARIOS
            for command in yaml.safe_load(path.read_text())["commands"]]


def test_the_scenarios_cover_the_whole_command_set() -> None:
    """Every command reads strictly (the generator's exact wording) in its scenario's arena,
    and the parts read cover all main structures and follow-ups of the command set."""
    command_set = CommandSet.load()
    matchers: dict[str, Matcher] = {}
    covered: set[str] = set()
    for path in SCENARIOS:
        scenario = yaml.safe_load(path.read_text())
        arena = str(scenario.get("arena", "leipzig_2016"))
        matcher = matchers.setdefault(arena, Matcher(load_arena(arena), command_set))
        for command in scenario["commands"]:
            covered |= {part.name for part in matcher.read(command["text"]).parts}
    assert set(command_set.main) - covered == set(), "main structures no scenario command has"
    follow_ups = {name for slot in command_set.follow_ups.values() for name in slot}
    assert len(command_set.main) == 23 and len(follow_ups) == 14
    assert follow_ups - covered == set(), "follow-ups no scenario command has"


def test_every_command_is_checked_against_the_truth() -> None:
    """Each command is staged from a reset and checks the truth or what the robot said, beside
    the executor's outcome."""
    for stem, command in scenario_commands():
        expect = command.get("expect") or {}
        assert "outcome" in expect, (stem, command["text"])
        assert any(expect.get(key) for key in GROUND_TRUTH_CHECKS), (stem, command["text"])
        assert (command.get("stage") or {}).get("reset") is True, (stem, command["text"])


@pytest.mark.timeout(1200)
@pytest.mark.parametrize("path", SCENARIOS, ids=[p.stem for p in SCENARIOS])
def test_gpsr2024_scenario(path: Path) -> None:
    """One file's commands on one simulator and one executor node."""
    from .test_scenarios import run_scenario_file  # skips without rclpy or pybullet

    run_scenario_file(path)
