"""A real run traced: simulator and executor as child processes, tracing on, two commands
(the four-task delivery, and a person found and a question answered), the executor stopped
cleanly, the ``.rrd`` read back with rerun's reader (`rerun.chunk.RrdReader`, through
`gpsr_smach.tracing.reader`), and the trace compared with the executor's own record of the
run: the active state paths (its events log and the feedback the client got), the skill
attempts of each command summary, the speech; `scripts/replay --check` passes on the file and
its headless timeline shows the speech and the actions."""

from __future__ import annotations

import json
import subprocess
from pathlib import Path
from typing import Any

import pytest

pytest.importorskip("rclpy")
pytest.importorskip("pybullet")

from gpsr_smach.tracing import entity_paths as ep  # noqa: E402
from gpsr_smach.tracing.reader import Trace, read_trace  # noqa: E402

from .nodes import ROOT, running  # noqa: E402
from .rosclient import CommandRun, ExecutorClient  # noqa: E402

pytestmark = pytest.mark.timeout(600)

SCENARIO = Path(__file__).parent / "exec_appendix_d.yaml"
COMMANDS = ("take the coke from the kitchen table and deliver it to anna in the kitchen",
            "find a person in the kitchen and answer a question")


def deepest_paths(transitions: list[dict[str, Any]], root: str = "PLAN") -> list[str]:
    """The deepest active state after each transition, as the executor computes it (each
    container's active child; a container that ends drops out), changes only."""
    active: dict[str, str] = {}
    out: list[str] = []
    for t in transitions:
        container, to = t["container"], t["to_state"]
        if to is None:
            active.pop(container, None)
        else:
            active[container] = to
        path, depth = root, 0
        while path in active and depth < 32:
            path, depth = f"{path}/{active[path]}", depth + 1
        if not out or out[-1] != path:
            out.append(path)
    return out


def split_by_command(trace: Trace) -> list[list[Any]]:
    """The trace's events, one list per command (from its `command` event on)."""
    parts: list[list[Any]] = []
    for event in trace.events:
        if event.kind == "command":
            parts.append([])
        if parts:
            parts[-1].append(event)
    return parts


def run_traced(tmp_path: Path) -> tuple[Path, Path, list[CommandRun], list[str], str]:
    trace_path, events_path = tmp_path / "run.rrd", tmp_path / "events.jsonl"
    sim = {"scenario": str(SCENARIO), "use_sim_time": False}
    exe = {"use_sim_time": True, "arena": "leipzig_2016", "trace": str(trace_path),
           "events_log": str(events_path)}
    with running(("sim_bridge.simulator_node", sim), ("gpsr_smach.node.executor_node", exe)) as nodes:
        client = ExecutorClient("tracing_scenario_client")
        try:
            assert client.wait_ready(60.0), "\n".join(n.output()[-2000:] for n in nodes)
            runs = []
            for text in COMMANDS:
                reply = client.stage(reset=True, clear_faults=True, robot_place="waiting_pose")
                assert reply.success, reply.message
                runs.append(client.execute(text, timeout=300))
            speech = list(client.robot_speech)
        finally:
            client.close()
        assert nodes[1].stop() == 0, nodes[1].output()[-3000:]   # a clean stop closes the file
        log = nodes[1].output()
    return trace_path, events_path, runs, speech, log


@pytest.fixture(scope="module")
def traced_run(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Any]:
    trace_path, events_path, runs, speech, log = run_traced(tmp_path_factory.mktemp("traced"))
    assert trace_path.exists(), log[-3000:]
    events = [json.loads(line) for line in events_path.read_text().splitlines()]
    return {"path": trace_path, "trace": read_trace(trace_path), "events": events, "runs": runs,
            "speech": speech, "log": log}


def test_the_commands_ran(traced_run: dict[str, Any]) -> None:
    runs = traced_run["runs"]
    assert [r.accepted for r in runs] == [True, True]
    # the delivery succeeds; the second command's person may have walked off (either way the
    # trace must match what the executor did)
    assert runs[0].summary["outcome"] == "succeeded", traced_run["log"][-4000:]
    assert len(runs[0].summary["tasks"]) == 4
    assert "tracing:" not in traced_run["log"].replace("tracing to", ""), traced_run["log"][-3000:]


def test_active_states_equal_the_executors_record(traced_run: dict[str, Any]) -> None:
    trace: Trace = traced_run["trace"]
    assert trace.complete
    per_command = split_by_command(trace)
    assert len(per_command) == len(COMMANDS)
    logged = [e for e in traced_run["events"] if e["kind"] in ("command", "active_path")]
    own: list[list[str]] = []
    for e in logged:
        if e["kind"] == "command" and e["name"] == "started":
            own.append([])
        elif e["kind"] == "active_path":
            own[-1].append(e["data"]["path"])
    for i, (events, run) in enumerate(zip(per_command, traced_run["runs"], strict=True)):
        transitions = [e.data for e in events if e.kind == "transition"]
        from_trace = deepest_paths(transitions)
        assert from_trace == own[i], f"command {i + 1}"
        # the client's feedback too, but the last message or two may come after the result
        assert run.feedback == from_trace[:len(run.feedback)], f"command {i + 1}: the client's feedback"
        assert len(run.feedback) >= len(from_trace) - 2, f"command {i + 1}: feedback lost"
        assert any(p.startswith(f"PLAN/STEP_{len(run.summary['tasks'])}_") for p in from_trace)


def test_actions_equal_the_summaries_attempts(traced_run: dict[str, Any]) -> None:
    trace: Trace = traced_run["trace"]
    for i, (events, run) in enumerate(zip(split_by_command(trace), traced_run["runs"], strict=True)):
        results = [e.data for e in events if e.kind == "action_result"]
        attempts = run.summary["attempts"]
        assert attempts, f"command {i + 1} made no attempts"
        assert [(r["skill"], r["success"], r["reason"]) for r in results] == \
            [(a["skill"], a["success"], a["reason"]) for a in attempts], f"command {i + 1}"
        goals = {e.data["goal_id"]: e.data for e in events if e.kind == "action_goal"}
        for r in results:  # each result pairs with its own goal, and carries what it observed
            assert r["goal_id"] in goals and goals[r["goal_id"]]["skill"] == r["skill"]
            assert r["duration"] is not None and r["duration"] >= 0
            assert isinstance(r["result"], dict) and "success" in r["result"]
        for f in (e.data for e in events if e.kind == "action_feedback"):
            assert f["goal_id"] in goals


def test_everything_else_is_recorded(traced_run: dict[str, Any]) -> None:
    trace: Trace = traced_run["trace"]
    interpretations = trace.of_kind("interpretation")
    assert [e.data["text"] for e in interpretations] == list(COMMANDS)
    assert all(e.data["ok"] and e.data["tasks"] and e.data["template"] and e.data["tokens"]
               for e in interpretations)
    assert [e.data["outcome"] for e in trace.of_kind("command_result")] == \
        [r.summary["outcome"] for r in traced_run["runs"]]
    assert len(trace.of_kind("machine")) == len(COMMANDS)
    robot = [e.data["text"] for e in trace.events if e.entity == ep.SPEECH_ROBOT]
    assert robot == traced_run["speech"]
    operator = [e.data["text"].lower() for e in trace.events if e.entity == ep.SPEECH_OPERATOR]
    assert len(operator) == 1, operator  # the topic's utterance; the listen state's copy is not repeated
    assert trace.of_kind("world_change")
    poses = trace.of_kind("pose")
    assert len(poses) > 10
    assert trace.of_kind("camera_frame")
    for path in (ep.MAP_ROOMS, ep.MAP_FURNITURE, ep.ROBOT_PATH, ep.CAMERA):
        assert path in trace.entity_paths


def test_replay_checks_and_shows_the_run(traced_run: dict[str, Any]) -> None:
    path = str(traced_run["path"])
    env = {"PATH": "/usr/bin:/bin", "HOME": str(Path(path).parent)}
    check = subprocess.run([str(ROOT / "scripts" / "replay"), "--check", path], env=env,
                           capture_output=True, text=True, timeout=180)
    assert check.returncode == 0, check.stdout + check.stderr
    shown = subprocess.run([str(ROOT / "scripts" / "replay"), path], env=env,
                           capture_output=True, text=True, timeout=180)
    assert shown.returncode == 0, shown.stderr
    timeline = shown.stdout
    for said in traced_run["speech"]:
        assert f'robot: "{said}"' in timeline
    heard = [e.data for e in traced_run["trace"].events if e.entity == ep.SPEECH_OPERATOR]
    assert heard
    for said in heard:  # the operator's words, under the speaker's name
        assert f'{said["speaker"]}: "{said["text"]}"' in timeline
    for skill in ("navigate", "find_objects", "grasp", "find_people", "release"):
        assert f"  {skill} -> succeeded" in timeline, skill
    for run in traced_run["runs"]:
        for attempt in run.summary["attempts"]:
            assert f"  {attempt['skill']} -> " in timeline
    assert "robot: " in timeline and " poses, travelled " in timeline
