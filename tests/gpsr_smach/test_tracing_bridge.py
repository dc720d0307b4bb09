"""The executor bridge without ROS: parameters to a TraceConfig, executor events into a trace
(goal ids, observed result fields, the interpretation, operator speech once), and a recorder
that fails or is slow never holding the executor up."""

from __future__ import annotations

import json
import time
from pathlib import Path
from types import SimpleNamespace
from typing import Any

import pytest

from gpsr_smach.executor import ExecutorEvent
from gpsr_smach.tracing import TraceConfig, TraceRecorder
from gpsr_smach.tracing.executor_bridge import ExecutorTraceBridge, trace_config_from_params
from gpsr_smach.tracing.reader import read_trace


class FakeExecutor:
    def __init__(self) -> None:
        self.observers: list[Any] = []
        self.plan_hooks: list[Any] = []

    def emit(self, kind: str, name: str, data: dict[str, Any], sim_time: float, source: Any = None) -> None:
        event = ExecutorEvent(kind, name, data, time.time(), sim_time, source)
        for observer in list(self.observers):
            observer(event)


class FakeInterpretation:
    ok = True

    def to_dict(self) -> dict[str, Any]:
        return {"ok": True, "text": "go to the kitchen", "template": "go", "score": 1.0,
                "tasks": [{"plan": "user_speech", "action_type": "go_to", "params": ["kitchen"], "step": 1}],
                "tokens": [{"word": "go", "tag": "verb"}], "paraphrase": "I go to the kitchen"}


@pytest.mark.parametrize(("trace", "enabled", "viewer", "on", "path", "url"), [
    ("", True, "", True, None, None),
    ("on", True, "", True, None, None),
    ("run.rrd", True, "", True, "run.rrd", None),
    ("off", True, "", False, None, None),
    (False, True, "", False, None, None),
    ("none", True, "", False, None, None),
    ("run.rrd", False, "", False, "run.rrd", None),
    ("", True, "rerun+http://127.0.0.1:9876/proxy", True, None, "rerun+http://127.0.0.1:9876/proxy"),
])
def test_parameters_map_to_a_trace_config(trace: Any, enabled: bool, viewer: str, on: bool,
                                          path: str | None, url: str | None) -> None:
    config = trace_config_from_params(trace, enabled, viewer)
    assert (config.enabled, config.path, config.viewer_url) == (on, path, url)
    if path is None:
        assert config.resolved_path().startswith("traces/") and config.resolved_path().endswith(".rrd")


def test_executor_events_become_a_trace(tmp_path: Path) -> None:
    executor = FakeExecutor()
    path = tmp_path / "bridge.rrd"
    bridge = ExecutorTraceBridge(executor, TraceRecorder(TraceConfig(path=str(path))), root="PLAN")
    executor.emit("command", "started", {"text": "go to the kitchen"}, 1.0)
    executor.emit("command", "interpreted", {"text": "go to the kitchen", "ok": True}, 1.0, FakeInterpretation())
    for attempt in (1, 2):
        executor.emit("skill", "goal", {"skill": "navigate", "label": "GO_TO", "attempt": attempt,
                                        "goal": {"place": "kitchen"}}, 1.0 + attempt)
        executor.emit("skill", "feedback", {"skill": "navigate", "label": "GO_TO",
                                            "feedback": {"distance": 2.0}}, 1.5 + attempt)
        executor.emit("skill", "result", {"skill": "navigate", "label": "GO_TO", "attempt": attempt,
                                          "outcome": "succeeded" if attempt == 2 else "aborted",
                                          "reason": "OK" if attempt == 2 else "BLOCKED", "message": "",
                                          "result": {"success": attempt == 2, "x": 1.0}}, 1.9 + attempt)
    bridge.on_operator_speech(SimpleNamespace(data=json.dumps({"stamp": 4.0, "speaker": "anna",
                                                               "text": "Hello robot"})))
    executor.emit("skill", "speech", {"skill": "listen", "label": "LISTEN", "speaker": "anna",
                                      "text": "hello robot"}, 4.5)   # what the listen state heard: not again
    executor.emit("skill", "speech", {"skill": "say", "label": "SAY", "speaker": "robot", "text": "hi"}, 5.0)
    executor.emit("command", "finished", {"text": "go to the kitchen", "outcome": "succeeded",
                                          "tasks": [], "outcomes": []}, 6.0)
    bridge.close()
    assert not bridge.failures
    trace = read_trace(path)
    goals = [e.data for e in trace.of_kind("action_goal")]
    results = [e.data for e in trace.of_kind("action_result")]
    feedback = [e.data for e in trace.of_kind("action_feedback")]
    assert [g["goal_id"] for g in goals] == ["GO_TO#1", "GO_TO#2"]
    assert [r["goal_id"] for r in results] == ["GO_TO#1", "GO_TO#2"]
    assert [f["goal_id"] for f in feedback] == ["GO_TO#1", "GO_TO#2"]
    assert [r["duration"] for r in results] == [pytest.approx(0.9), pytest.approx(0.9)]
    assert results[1]["result"] == {"success": True, "x": 1.0}
    (interpretation,) = trace.of_kind("interpretation")
    assert interpretation.data["template"] == "go" and interpretation.data["tasks"][0]["action_type"] == "go_to"
    speech = [(e.entity, e.data["speaker"], e.data["text"]) for e in trace.of_kind("speech")]
    assert speech == [("speech/operator", "anna", "Hello robot"), ("speech/robot", "robot", "hi")]


class BrokenRecorder:
    enabled = True
    path = None

    def __getattr__(self, name: str) -> Any:
        def fail(*_a: Any, **_k: Any) -> None:
            raise OSError("disk full")
        return fail


class SlowRecorder(BrokenRecorder):
    def __getattr__(self, name: str) -> Any:
        def slow(*_a: Any, **_k: Any) -> None:
            time.sleep(0.05)
        return slow


def _many_events(executor: FakeExecutor, n: int) -> float:
    started = time.perf_counter()
    for i in range(n):
        executor.emit("skill", "feedback", {"skill": "navigate", "label": "GO_TO", "feedback": {}}, float(i))
        executor.emit("machine", "transition", {}, float(i), SimpleNamespace(container_path="PLAN", from_state="A",
                                                                            outcome="ok", to_state="B"))
    return time.perf_counter() - started


def test_a_failing_recorder_is_reported_once_and_the_executor_goes_on() -> None:
    executor = FakeExecutor()
    said: list[str] = []
    logger = SimpleNamespace(warning=said.append)
    bridge = ExecutorTraceBridge(executor, BrokenRecorder(), arena=object(), logger=logger)
    _many_events(executor, 50)
    bridge.close()
    assert len(said) == len(set(said)) == len(bridge.failures)
    assert 1 <= len(said) <= 4 and all("disk full" in s for s in said)
    assert executor.observers == [] and executor.plan_hooks == []


def test_a_slow_recorder_does_not_slow_the_executor() -> None:
    executor = FakeExecutor()
    bridge = ExecutorTraceBridge(executor, SlowRecorder())
    took = _many_events(executor, 100)   # 200 events: 10 s if they were recorded inline
    assert took < 0.5
    bridge.close(timeout=0.2)            # bounded: what is still queued is let go, and said once
    assert any("still queued" in f for f in bridge.failures)
