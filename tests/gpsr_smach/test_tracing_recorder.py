"""TraceRecorder: what goes in comes back out of the file, and tracing never stops the caller."""

from __future__ import annotations

import os
import signal
import socket
import subprocess
import sys
import textwrap
import threading
import time
from pathlib import Path

import numpy as np
import pyarrow as pa
import pytest
from rerun.chunk import RrdReader

from gpsr_smach.tracing import NullRecorder, TraceConfig, TraceRecorder, open_recorder
from gpsr_smach.tracing import entity_paths as ep
from gpsr_smach.tracing.reader import read_trace
from gpsr_smach.tracing.ros_adapter import image_from_msg, message_to_dict
from gpsr_smach.tracing.synthetic import PLAN, TICK, run_synthetic
from world_model.arena import Pose2D, load_arena
from world_model.world import WorldModel

ROOT = Path(__file__).resolve().parents[2]


class ListLogger:
    """Collects warnings, like the executor's logger would print them."""

    def __init__(self) -> None:
        self.messages: list[str] = []

    def warning(self, message: str) -> None:
        self.messages.append(message)


def _recorder(path: Path, **kwargs: object) -> tuple[TraceRecorder, ListLogger]:
    logger = ListLogger()
    config = TraceConfig(path=str(path), run_id=kwargs.pop("run_id", "test-run"),  # type: ignore[arg-type]
                         **kwargs)  # type: ignore[arg-type]
    return TraceRecorder(config, logger), logger


def test_synthetic_run_reads_back_as_recorded(tmp_path: Path) -> None:
    path = tmp_path / "run.rrd"
    recorder, logger = _recorder(path)
    run = run_synthetic(recorder, arena=load_arena("leipzig_2016"), close=recorder.close)
    assert run.outcome == "succeeded"
    assert logger.messages == []

    trace = read_trace(path)
    assert trace.complete
    steps = [e.step for e in trace.events]
    assert steps == sorted(steps) and len(set(steps)) == len(steps)

    # Transitions: the file's equal the instrumentation's own record (plus the starts).
    recorded = [(t.container_path, t.from_state, t.outcome, t.to_state)
                for t in run.transitions.transitions()]
    in_file = [(e.data["container"], e.data["from_state"], e.data["outcome"], e.data["to_state"])
               for e in trace.of_kind("transition")]
    assert [t for t in in_file if t[1] is not None] == recorded
    starts = [t for t in in_file if t[1] is None]
    assert starts[0] == ("SM_ROOT", None, None, "TASK_1_get_object")
    assert len(starts) == 1 + len(PLAN)  # the root, and each task machine, start once

    # Actions: goals and results in the order the run made them, with their durations.
    results = [(e.data["skill"], e.data["goal_id"], e.data["success"], e.data["reason"])
               for e in trace.of_kind("action_result")]
    assert results == run.actions
    goals = [e.data["skill"] for e in trace.of_kind("action_goal")]
    assert goals == [call.skill for calls in PLAN.values() for call in calls]
    durations = [e.data["duration"] for e in trace.of_kind("action_result")]
    assert durations == pytest.approx([c.duration for calls in PLAN.values() for c in calls])

    # The rest of the event mix is there too.
    poses = trace.of_kind("pose")
    assert len(poses) == 1 + round(run.sim_time / TICK)
    assert len(trace.of_kind("camera_frame")) == 3
    assert [e.data["text"] for e in trace.of_kind("speech")][-1] == "here is the coke"
    assert {e.data["item"] for e in trace.of_kind("world_change")} == {"coke", "anna"}
    assert trace.of_kind("machine")[0].data["graph"]["root"] == "SM_ROOT"
    assert trace.run["run_id"] == "test-run" and trace.run["arena"] == "leipzig_2016"
    assert ep.undocumented(trace.entity_paths) == []
    assert {"map/arena/rooms", "map/arena/furniture", "map/robot/path",
            "map/beliefs/objects", "actions/navigate/duration"} <= trace.entity_paths


def test_active_states_read_with_rerun_reader_alone(tmp_path: Path) -> None:
    """Independently of our reader: rerun's RrdReader sees the active state path over time."""
    path = tmp_path / "run.rrd"
    recorder, _ = _recorder(path)
    run = run_synthetic(recorder, close=recorder.close)
    rows: list[tuple[int, float, str]] = []
    for chunk in RrdReader(str(path)).stream().collect().stream():
        if str(chunk.entity_path) != "/executor/state":
            continue
        batch = chunk.to_record_batch()
        steps = batch.column("step").to_pylist()
        times = batch.column("sim_time").cast(pa.int64()).to_pylist()
        texts = [cell[0] for cell in batch.column("TextLog:text").to_pylist()]
        rows += list(zip(steps, times, texts, strict=True))
    rows.sort()
    active = [text.split("  ")[0] for _, _, text in rows]
    expected_first = ["SM_ROOT/TASK_1_get_object", "SM_ROOT/TASK_1_get_object/NAVIGATE",
                      "SM_ROOT/TASK_1_get_object/ATTEND"]
    assert active[:3] == expected_first
    moves = [f"{t.container_path}/{t.to_state}" for t in run.transitions.transitions()
             if t.to_state is not None]
    assert [a for a in active if a in moves] == moves
    assert [t for _, t, _ in rows] == sorted(t for _, t, _ in rows)


def test_unwritable_path_reports_once_and_the_caller_goes_on(tmp_path: Path) -> None:
    blocker = tmp_path / "a_file"
    blocker.write_text("not a directory")
    recorder, logger = _recorder(blocker / "trace.rrd")
    run = run_synthetic(recorder, close=recorder.close)
    assert run.outcome == "succeeded"
    assert len(logger.messages) == 1
    assert "cannot write the trace file" in logger.messages[0]
    assert recorder.path is None and not recorder.active
    recorder.close()  # twice is fine


def test_absent_viewer_reports_once_and_the_file_is_written(tmp_path: Path) -> None:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    path = tmp_path / "run.rrd"
    recorder, logger = _recorder(path, viewer_url=f"rerun+http://127.0.0.1:{port}/proxy")
    run_synthetic(recorder, close=recorder.close)
    assert len(logger.messages) == 1 and "no rerun viewer" in logger.messages[0]
    assert len(read_trace(path).of_kind("action_result")) == len(
        [c for calls in PLAN.values() for c in calls])


def test_viewer_that_goes_away_is_reported_once(tmp_path: Path) -> None:
    """A listener on loopback stands in for the viewer; when it closes, tracing goes on."""
    listener = socket.socket()
    listener.bind(("127.0.0.1", 0))
    listener.listen(8)
    port = listener.getsockname()[1]
    accepted: list[socket.socket] = []

    def accept() -> None:
        while True:
            try:
                accepted.append(listener.accept()[0])
            except OSError:
                return

    threading.Thread(target=accept, daemon=True).start()
    path = tmp_path / "run.rrd"
    recorder, logger = _recorder(path, viewer_url=f"rerun+http://127.0.0.1:{port}/proxy",
                                 flush_interval=0.0, viewer_probe_interval=0.05)
    recorder.record_command("go to the kitchen", 0.0)
    assert logger.messages == []
    listener.close()
    for conn in accepted:
        conn.close()
    for i in range(20):
        recorder.record_pose(i * 0.1, 0.0, 0.0, sim_time=i * 0.1)
        time.sleep(0.01)
    recorder.close()
    assert len(logger.messages) == 1 and "went away" in logger.messages[0]
    assert len(read_trace(path).of_kind("pose")) == 20


WRITER = textwrap.dedent("""
    import sys, time
    from gpsr_smach.tracing import TraceConfig, TraceRecorder
    rec = TraceRecorder(TraceConfig(path=sys.argv[1], run_id="killed", flush_interval=0.05))
    rec.record_command("go to the kitchen", 0.0)
    for i in range(100):
        rec.record_pose(i * 0.1, 0.0, 0.0, sim_time=i * 0.1)
    rec.flush()
    print("ready", flush=True)
    i = 100
    while True:
        rec.record_pose(i * 0.1, 0.0, 0.0, sim_time=i * 0.1)
        i += 1
        time.sleep(0.005)
""")


def _holds_poses(path: Path, count: int) -> bool:
    """Whether the (growing) file already holds ``count`` poses."""
    try:
        return len(read_trace(path).of_kind("pose")) >= count
    except Exception:  # noqa: BLE001 - a file still being written may not read yet
        return False


def test_file_still_opens_after_the_writer_is_killed(tmp_path: Path) -> None:
    path = tmp_path / "killed.rrd"
    env = dict(os.environ, PYTHONPATH=str(ROOT))
    proc = subprocess.Popen([sys.executable, "-c", WRITER, str(path)], stdout=subprocess.PIPE,
                            text=True, env=env, cwd=str(tmp_path))
    try:
        assert proc.stdout is not None and proc.stdout.readline().strip() == "ready"
        # rerun's writer thread writes what was flushed in its own time: kill the writer only
        # once the file holds it (bounded)
        deadline = time.monotonic() + 60.0
        while time.monotonic() < deadline and not _holds_poses(path, 100):
            time.sleep(0.05)
    finally:
        proc.send_signal(signal.SIGKILL)
        proc.wait(timeout=10)
    trace = read_trace(path)
    assert not trace.complete
    assert trace.of_kind("command")[0].data["text"] == "go to the kitchen"
    assert len(trace.of_kind("pose")) >= 100


def test_two_recorders_coexist(tmp_path: Path) -> None:
    a, _ = _recorder(tmp_path / "a.rrd", run_id="run-a")
    b, _ = _recorder(tmp_path / "b.rrd", run_id="run-b")
    a.record_speech("robot", "I am A", 1.0)
    b.record_speech("robot", "I am B", 2.0)
    a.close()
    b.close()
    assert [e.data["text"] for e in read_trace(tmp_path / "a.rrd").events] == ["I am A"]
    trace_b = read_trace(tmp_path / "b.rrd")
    assert [(e.sim_time, e.data["text"]) for e in trace_b.events] == [(2.0, "I am B")]
    assert trace_b.run["run_id"] == "run-b"


def test_tracing_off_gives_a_recorder_that_does_nothing(tmp_path: Path) -> None:
    recorder = open_recorder(TraceConfig(enabled=False, path=str(tmp_path / "no.rrd")))
    assert isinstance(recorder, NullRecorder)
    run_synthetic(recorder, close=recorder.close)
    assert not (tmp_path / "no.rrd").exists()
    assert isinstance(open_recorder(TraceConfig(path=str(tmp_path / "yes.rrd"))), TraceRecorder)


def test_camera_frames_are_logged_small_and_in_rgb(tmp_path: Path) -> None:
    path = tmp_path / "cam.rrd"
    recorder, _ = _recorder(path)
    frame = np.zeros((480, 640, 3), dtype=np.uint8)
    frame[..., 0] = 255  # blue in BGR
    recorder.record_camera_frame(frame, 1.0, encoding="bgr8")
    recorder.record_camera_frame(np.zeros((60, 80), dtype=np.uint8), 2.0, encoding="mono8")
    recorder.record_camera_frame(np.zeros((2, 2, 2, 2)), 3.0)  # nonsense: reported, skipped
    recorder.close()
    frames = read_trace(path).of_kind("camera_frame")
    assert [(f.data["width"], f.data["height"]) for f in frames] == [(160, 120), (80, 60)]
    for chunk in RrdReader(str(path)).stream().collect().stream():
        if str(chunk.entity_path) == "/camera/image":
            buffers = chunk.to_record_batch().column("Image:buffer").to_pylist()
            first = np.frombuffer(bytes(buffers[0][0]), dtype=np.uint8).reshape(120, 160, 3)
            assert first[0, 0].tolist() == [0, 0, 255]
    assert len(recorder.failures) == 1


def test_world_model_events_are_traced(tmp_path: Path) -> None:
    path = tmp_path / "world.rrd"
    recorder, logger = _recorder(path)
    world = WorldModel(load_arena("leipzig_2016"))
    world.subscribe(recorder.record_belief_event)
    obj = next(iter(world.arena.objects))
    place = next(iter(world.arena.placements))
    world.seen_at(obj, place, 5.0)
    world.taken(obj, 6.0)
    world.set_robot_pose(Pose2D(1.0, 2.0, 0.5), 7.0)
    recorder.close()
    assert logger.messages == []
    changes = read_trace(path).of_kind("world_change")
    about_obj = [c for c in changes if c.data["item"] == obj]
    assert len(about_obj) == 2
    assert about_obj[0].data["after"]["zone"] == place
    assert about_obj[0].sim_time == 5.0
    assert about_obj[1].data["after"]["status"] == "held"
    robot = [c for c in changes if c.data["item"] == "robot"]
    assert robot[-1].data["after"]["pose"] == {"x": 1.0, "y": 2.0, "yaw": 0.5}
    assert obj in robot[0].data["after"]["holding"]


class _FakeImage:
    """A sensor_msgs/Image-like message."""

    height, width, encoding, step = 2, 3, "rgb8", 9
    data = bytes(range(18))


class _FakeGoal:
    place = "kitchen_table"
    points = list(range(40))

    @staticmethod
    def get_fields_and_field_types() -> dict[str, str]:
        return {"place": "string", "points": "sequence<int32>"}


def test_ros_adapter_reads_messages_without_ros() -> None:
    array, encoding = image_from_msg(_FakeImage())
    assert encoding == "rgb8" and array.shape == (2, 3, 3) and array[1, 2].tolist() == [15, 16, 17]
    goal = message_to_dict(_FakeGoal())
    assert goal["place"] == "kitchen_table"
    assert len(goal["points"]) == 33 and goal["points"][-1] == "... 8 more"
