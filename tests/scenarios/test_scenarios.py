"""Scenario tests: each YAML file here with a ``commands:`` section (the command half,
the README, "Scenario files") runs through ROS against a simulator node and an executor
node started as child processes; every command's per-task outcomes and the final ground
truth are checked."""

from __future__ import annotations

import time
import warnings
from pathlib import Path
from typing import Any

import pytest
import yaml

pytest.importorskip("rclpy")
pytest.importorskip("pybullet")

from gpsr_smach.evaluation.ros_worker import robot_moved  # noqa: E402
from sim_bridge.person_staging import format_item, parse_person  # noqa: E402

from .nodes import Node, report, running  # noqa: E402
from .rosclient import ExecutorClient  # noqa: E402

HERE = Path(__file__).parent
SCENARIOS = sorted(p for p in HERE.glob("*.yaml") if "commands" in (yaml.safe_load(p.read_text()) or {}))

pytestmark = pytest.mark.timeout(1200)

#: Wall seconds a command may take unless its scenario says otherwise (they take seconds).
COMMAND_TIMEOUT_S = 300.0


def stage_request(stage: dict[str, Any]) -> dict[str, Any]:
    """The /gpsr/sim/stage fields of a command's ``stage:``."""
    req: dict[str, Any] = {"reset": bool(stage.get("reset", True)), "clear_faults": bool(stage.get("clear_faults",
                                                                                                  True))}
    req["objects"] = [f"{k}={v}" for k, v in (stage.get("objects") or {}).items()]
    # a person's value is a place or a mapping with looks: the service's "name=place;key=value"
    req["people"] = [format_item(str(k), parse_person(v, f"stage.people.{k}"))
                     for k, v in (stage.get("people") or {}).items()]
    if stage.get("faults"):
        req["faults_yaml"] = yaml.safe_dump(stage["faults"])
    if stage.get("scripts"):
        req["scripts_yaml"] = yaml.safe_dump(stage["scripts"])
    robot = stage.get("robot")
    if robot is not None:
        req["robot_place"] = ",".join(str(v) for v in robot) if isinstance(robot, list) else str(robot)
    return req


def held_objects(robot_holding: str) -> set[str]:
    """The objects the truth's ``robot_holding`` names ("" none, "soap,tray" one per hand)."""
    return {name for name in robot_holding.split(",") if name}


def check_truth(truth: Any, expected: dict[str, Any]) -> list[str]:
    """The final ground truth against an ``expect: truth:`` block: ``robot_holding`` is the
    one object held ("" for none) or a list of them (both hands, in any order); every other
    key is an entity whose EntityState fields must match (``robot: {held_left: tray}``,
    ``soap: {held_by: robot, hand: right}``)."""
    entities = {e.name: e for e in truth.entities}
    problems = []
    for name, fields in expected.items():
        if name == "robot_holding":
            want = set(fields) if isinstance(fields, list) else held_objects(fields or "")
            if held_objects(truth.robot_holding) != want:
                problems.append(f"robot holds {truth.robot_holding!r}, expected {fields!r}")
            continue
        entity = entities.get(name)
        if entity is None:
            problems.append(f"no entity {name} in the truth")
            continue
        for field, want in fields.items():
            got = getattr(entity, field)
            if got != want:
                problems.append(f"{name}.{field} is {got!r}, expected {want!r}")
    return problems


def check_stopped(client: ExecutorClient, sim_seconds: float = 2.0) -> list[str]:
    """The robot does not move any more once the command ended (its goals were cancelled)."""
    def robot() -> tuple[float, float, float]:
        truth = client.ground_truth()
        body = next(e for e in truth.entities if e.name == "robot")
        return float(body.x), float(body.y), float(truth.sim_time)
    x0, y0, t0 = robot()
    deadline = time.monotonic() + 30.0
    x1, y1, t1 = x0, y0, t0
    while t1 - t0 < sim_seconds and time.monotonic() < deadline:
        time.sleep(0.2)
        x1, y1, t1 = robot()
    moved = ((x1 - x0) ** 2 + (y1 - y0) ** 2) ** 0.5
    if t1 - t0 < sim_seconds:
        return [f"sim time did not advance {sim_seconds} s to watch the robot"]
    return [f"the robot moved {moved:.2f} m in {t1 - t0:.1f} sim s after the command ended"] if moved > 0.02 else []


def check_attempts(attempts: list[dict[str, Any]], expected: Any) -> list[str]:
    """``{skill: [reason, ...]}``: the reasons of that skill's attempts, in order; or a list of
    ``"skill reason"`` strings that must appear as consecutive attempts of the summary."""
    seen = [f"{a.get('skill')} {a.get('reason')}" for a in attempts]
    if isinstance(expected, dict):
        problems = []
        for skill, reasons in expected.items():
            got = [a.get("reason") for a in attempts if a.get("skill") == skill]
            if got != list(reasons):
                problems.append(f"{skill} attempts {got}, expected {list(reasons)} (all: {seen})")
        return problems
    want = [str(w) for w in expected]
    if any(seen[i:i + len(want)] == want for i in range(len(seen) - len(want) + 1)):
        return []
    return [f"attempts {seen} do not contain {want} in a row"]


@pytest.mark.parametrize("path", SCENARIOS, ids=[p.stem for p in SCENARIOS])
def test_scenario(path: Path) -> None:
    run_scenario_file(path)


def run_scenario_file(path: Path) -> None:
    """One scenario file: a simulator node (``scenario:=FILE``) and an executor node, every
    command run and checked; the test fails with the problems and the nodes' report, and is
    expected to fail (xfail) when the file has a ``known_issue``."""
    scenario = yaml.safe_load(path.read_text())
    if scenario.get("known_issue"):
        pytest.xfail(str(scenario["known_issue"]))
    sim_params = {"scenario": str(path), "use_sim_time": False}
    exe_params = {"use_sim_time": True, "arena": scenario.get("arena", "leipzig_2016"),
                  **(scenario.get("executor") or {})}
    with running(("sim_bridge.simulator_node", sim_params), ("gpsr_smach.node.executor_node", exe_params)) as nodes:
        client = ExecutorClient()
        try:
            failures = run_scenario(client, nodes, scenario)
        except (AssertionError, TimeoutError, RuntimeError) as exc:
            pytest.fail(f"{exc}\n{report(nodes, stacks=True)}")
        finally:
            client.close()
        assert not failures, "\n".join(failures) + "\n" + report(nodes)


def run_scenario(client: ExecutorClient, nodes: list[Node], scenario: dict[str, Any]) -> list[str]:
    """Every command of a scenario in turn, on the same two nodes; the problems found (an
    exception when the nodes stop answering)."""
    assert client.wait_ready(60.0), "nodes not ready"
    # A new executor believes the arena's start (outside the entrance) until it hears
    # /gpsr/robot/pose; a command started before then would remember that as the command
    # position. Likewise after a staging that moved the robot.
    nodes[1].wait_pose_belief(0)
    failures: list[str] = []
    for i, command in enumerate(scenario["commands"], 1):
        if command.get("stage") is not None:
            before = client.robot_pose()
            reply = client.stage(**stage_request(command["stage"]))
            if not reply.success:
                failures.append(f"command {i}: staging failed: {reply.message}")
                continue
            if i > 1 and not command.get("keep_beliefs", False):
                # a staged world is a new world: the robot drops what it learnt (the
                # executor's /gpsr/executor/forget), as a freshly started one knows nothing
                reply = client.forget()
                assert reply.success, f"command {i}: forget refused: {reply.message}"
            after = client.robot_pose()
            if robot_moved(before, after):
                nodes[1].wait_pose_belief_at(after[0], after[1])
        problems = run_command(client, i, command, nodes)
        if command.get("known_issue"):
            for problem in problems:
                warnings.warn(f"known issue ({command['known_issue']}): {problem}", stacklevel=1)
        else:
            failures += problems
    return failures


def run_command(client: ExecutorClient, i: int, command: dict[str, Any], nodes: list[Node]) -> list[str]:
    text = command["text"]
    where = f"command {i} '{text}'"
    said_before = len(client.robot_speech)
    cancel_at = command.get("cancel_at")
    handle, run = client.send(text)
    if not run.accepted:
        return [f"{where}: goal rejected"]
    if cancel_at:
        deadline = time.monotonic() + 300
        while time.monotonic() < deadline and not any(p.startswith(cancel_at) for p in run.feedback):
            time.sleep(0.02)
        handle.cancel_goal_async()
    client.result(handle, run, timeout=float(command.get("timeout", COMMAND_TIMEOUT_S)),
                  alive=lambda: all(n.alive() for n in nodes))
    expect = command.get("expect") or {}
    problems = []
    summary = run.summary
    if "outcome" in expect and summary.get("outcome") != expect["outcome"]:
        problems.append(f"{where}: outcome {summary.get('outcome')!r}, expected {expect['outcome']!r}")
    if "tasks" in expect:
        got = [o["outcome"] for o in summary.get("outcomes", [])]
        if got != list(expect["tasks"]):
            problems.append(f"{where}: task outcomes {got}, expected {expect['tasks']} ({summary.get('outcomes')})")
    if "reasons" in expect:
        got = [o["reason"] for o in summary.get("outcomes", [])]
        for n, (g, w) in enumerate(zip(got, expect["reasons"], strict=False)):
            if w is not None and g != w:
                problems.append(f"{where}: task {n + 1} reason {g!r}, expected {w!r}")
    if "attempts" in expect:
        problems += [f"{where}: {p}" for p in check_attempts(summary.get("attempts", []), expect["attempts"])]
    if "truth" in expect:
        problems += [f"{where}: {p}" for p in check_truth(client.ground_truth(), expect["truth"])]
    if expect.get("robot_stopped"):
        problems += [f"{where}: {p}" for p in check_stopped(client)]
    said = " | ".join(client.robot_speech[said_before:]).lower()
    for phrase in expect.get("robot_says", []):
        if phrase.lower() not in said:
            problems.append(f"{where}: the robot never said {phrase!r} (said: {said!r})")
    return problems
