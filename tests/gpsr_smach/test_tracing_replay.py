"""scripts/replay: the headless timeline of a known run, JSON lines, --check, the viewer switch."""

from __future__ import annotations

import json
import os
import re
import subprocess
from pathlib import Path

import numpy as np
import pytest
import rerun as rr

import smach_compat as smach
from gpsr_smach.tracing import TraceConfig, TraceRecorder, replay
from gpsr_smach.tracing import entity_paths as ep
from gpsr_smach.tracing.reader import read_trace
from gpsr_smach.tracing.timeline import format_jsonl, format_timeline

ROOT = Path(__file__).resolve().parents[2]
SCRIPT = ROOT / "scripts" / "replay"

KNOWN_TIMELINE = """\
trace known-run (gpsr_smach)
  sim_time   step  event      what
    0.000s      1  command    "go to the kitchen and say hello"
    0.000s      2  interpret  "go to the kitchen and say hello" -> go_to(kitchen); say(hello) [template go+say, score 0.875]
    0.500s      3  machine    SM_ROOT: 3 states, 5 transitions
    0.500s      4  state      SM_ROOT/NAVIGATE  (start)
    0.500s      5  action     navigate goal {"place":"kitchen"}
    9.250s     11  action     navigate -> failed BLOCKED in 8.750s: the door is closed
    9.250s     12  state      SM_ROOT/SAY  (NAVIGATE: failed)
    9.250s     13  world      kitchen_door: blocked open -> closed
    9.300s     14  action     say goal {"text":"hello"}
   10.300s     15  speech     robot: "hello"
   10.300s     16  action     say -> succeeded OK in 1.000s
   10.300s     17  state      SM_ROOT/SAY returned succeeded
   10.400s     18  camera     160x120 frame (from 320x240)
   11.000s     19  speech     operator: "thank you"
   11.000s     20  result     failed: 1 go_to failed (BLOCKED), 2 say succeeded
robot: 4 poses, travelled 3.00 m, last at (3.00, 0.00)
action feedback: 1 messages (see --json)
"""


class _Leaf(smach.State):  # type: ignore[misc, name-defined]
    def __init__(self) -> None:
        smach.State.__init__(self, outcomes=["succeeded", "failed"])

    def execute(self, ud: object) -> str:
        return "succeeded"


def _machine() -> object:
    sm = smach.StateMachine(outcomes=["succeeded", "failed"])
    with sm:
        smach.StateMachine.add("NAVIGATE", _Leaf(), transitions={"succeeded": "SAY",
                                                                 "failed": "SAY"})
        smach.StateMachine.add("SAY", _Leaf(), transitions={"succeeded": "succeeded",
                                                            "failed": "failed"})
    return sm


def record_known_run(path: Path) -> None:
    """A short run, every kind of event once or more, at known sim times."""
    rec = TraceRecorder(TraceConfig(path=str(path), run_id="known-run"))
    rec.record_command("go to the kitchen and say hello", 0.0)
    rec.record_interpretation(
        "go to the kitchen and say hello", True,
        tasks=[{"plan": "user_speech", "action_type": "go_to", "params": ["kitchen"], "step": 1},
               {"plan": "user_speech", "action_type": "say", "params": ["hello"], "step": 2}],
        template="go+say", score=0.875, tokens=["go", "kitchen", "say", "hello"])
    rec.record_machine(_machine(), "SM_ROOT", sim_time=0.5)
    rec.record_transition("SM_ROOT", None, None, "NAVIGATE", 0.5)
    goal = rec.record_action_goal("navigate", {"place": "kitchen"}, sim_time=0.5)
    for i in range(3):
        rec.record_pose(float(i), 0.0, 0.0, sim_time=1.0 + i)
    rec.record_action_feedback("navigate", {"distance_left": 2.5}, goal, sim_time=2.0)
    rec.record_pose(3.0, 0.0, 0.0, sim_time=9.0)
    rec.record_action_result("navigate", False, "BLOCKED", "the door is closed",
                             goal_id=goal, sim_time=9.25)
    rec.record_transition("SM_ROOT", "NAVIGATE", "failed", "SAY", 9.25)
    rec.record_world_change("kitchen_door", "blocked", {"type": "door", "status": "open"},
                            {"type": "door", "status": "closed"}, 9.25)
    rec.record_action_goal("say", {"text": "hello"}, sim_time=9.3)
    rec.record_speech("robot", "hello", 10.3)
    rec.record_action_result("say", True, "OK", sim_time=10.3)
    rec.record_transition("SM_ROOT", "SAY", "succeeded", None, 10.3)
    rec.record_camera_frame(np.zeros((240, 320, 3), dtype=np.uint8), 10.4)
    rec.record_speech("operator", "thank you", 11.0)
    rec.record_command_result({"text": "go to the kitchen and say hello", "outcome": "failed",
                               "outcomes": [{"step": 1, "action_type": "go_to",
                                             "outcome": "failed", "reason": "BLOCKED"},
                                            {"step": 2, "action_type": "say",
                                             "outcome": "succeeded", "reason": "OK"}]}, 11.0)
    rec.close()
    assert rec.failures == []


@pytest.fixture(scope="module")
def known_trace(tmp_path_factory: pytest.TempPathFactory) -> Path:
    path = tmp_path_factory.mktemp("replay") / "known.rrd"
    record_known_run(path)
    return path


def _run_script(*args: str) -> subprocess.CompletedProcess[str]:
    env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
    return subprocess.run([str(SCRIPT), *args], capture_output=True, text=True, env=env,
                          timeout=120, check=False)


def test_headless_timeline_of_a_known_run(known_trace: Path) -> None:
    assert format_timeline(read_trace(known_trace)) == KNOWN_TIMELINE


def test_replay_script_prints_the_timeline_without_a_display(known_trace: Path) -> None:
    done = _run_script(str(known_trace))
    assert done.returncode == 0, done.stderr
    assert done.stdout == KNOWN_TIMELINE


def test_json_lines_are_the_events_in_order(known_trace: Path) -> None:
    done = _run_script(str(known_trace), "--json")
    assert done.returncode == 0, done.stderr
    rows = [json.loads(line) for line in done.stdout.splitlines()]
    assert done.stdout == format_jsonl(read_trace(known_trace))
    assert rows[0]["kind"] == "run" and rows[0]["run_id"] == "known-run"
    assert [r["step"] for r in rows[1:]] == list(range(1, len(rows)))
    result = next(r for r in rows if r["kind"] == "action_result")
    assert result == {"step": 11, "sim_time": 9.25, "entity": "actions/navigate",
                      "kind": "action_result", "skill": "navigate", "goal_id": "navigate-1",
                      "success": False, "reason": "BLOCKED", "message": "the door is closed",
                      "result": {}, "duration": 8.75, "wall_duration": result["wall_duration"]}
    assert [r["active"] for r in rows if r["kind"] == "transition"] == [
        "SM_ROOT/NAVIGATE", "SM_ROOT/SAY", "SM_ROOT"]


def test_check_passes_on_a_good_file(known_trace: Path) -> None:
    done = _run_script(str(known_trace), "--check")
    assert done.returncode == 0, done.stderr
    assert done.stdout.startswith("OK ")


def test_check_fails_on_undocumented_entity_paths(tmp_path: Path) -> None:
    other = rr.RecordingStream("gpsr_smach", recording_id="stray")
    other.save(str(tmp_path / "extra.rrd"))
    other.log("debug/stuff", rr.TextLog("not documented"), static=True)
    other.flush(timeout_sec=5)
    other.disconnect()
    done = _run_script(str(tmp_path / "extra.rrd"), "--check")
    assert done.returncode == 1
    assert "/debug/stuff is not a documented one" in done.stderr
    assert "/run is missing" in done.stderr


def test_check_fails_on_a_file_that_is_not_a_recording(tmp_path: Path) -> None:
    path = tmp_path / "bogus.rrd"
    path.write_bytes(b"this is not a rerun recording\n" * 10)
    done = _run_script(str(path), "--check")
    assert done.returncode == 1
    assert "rerun rrd verify failed" in done.stderr
    assert _run_script(str(tmp_path / "missing.rrd"), "--check").returncode == 1
    assert _run_script(str(path)).returncode == 1


def test_a_display_opens_the_viewer(known_trace: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    opened: list[str] = []
    monkeypatch.setattr(replay, "open_viewer", lambda path: opened.append(path) or 0)
    monkeypatch.setenv("DISPLAY", ":99")
    assert replay.main([str(known_trace)]) == 0
    assert opened == [str(known_trace)]
    monkeypatch.delenv("DISPLAY")
    monkeypatch.setenv("WAYLAND_DISPLAY", "wayland-0")
    assert replay.main([str(known_trace), "--text"]) == 0
    assert opened == [str(known_trace)]


@pytest.mark.parametrize("doc_path", ["gpsr_smach/tracing/ENTITY_PATHS.md", "README.md"])
def test_entity_paths_doc_lists_exactly_the_recorders_paths(doc_path: str) -> None:
    text = (ROOT / doc_path).read_text()
    start = text.index("| Entity path |")
    doc = text[start:text.find("\n\n", start)]
    rows = re.findall(r"^\| `([^`]+)` \| ([^|]+) \| ([^|]+) \|", doc, flags=re.M)
    assert [r[0] for r in rows] == [p.pattern for p in ep.ENTITY_PATHS]
    for (_, archetypes, kinds), entry in zip(rows, ep.ENTITY_PATHS, strict=True):
        assert archetypes.strip() == entry.archetypes
        listed = tuple(k.strip() for k in kinds.split(",")) if kinds.strip() != "—" else ()
        assert listed == entry.kinds
