"""The one place where a running executor is wired to a trace recorder.

`ExecutorTraceBridge` listens to an `Executor`'s observer events and plan hooks and, when
given a ROS node, to the simulator's (or robot's) topics, and records all of it:

- the arena map (static), once, when the bridge is attached;
- each command, what the interpreter made of it (tokens, template, score, task list, or why
  not), and the command summary;
- the compiled machine as a graph (a plan hook, before the plan runs), then every smach
  start and transition with its outcome (the active state path over time);
- every action goal, feedback and result, paired by a goal id made of the leaf state's label
  and attempt number (``STEP_1/NAVIGATE#1``), results with the fields they observed;
- robot speech (the executor's say states) and operator speech (``/gpsr/speech/operator``;
  what a listen state heard is recorded only when the topic did not already give it);
- world-model changes (the executor's belief events);
- the robot's believed pose (``/gpsr/robot/pose``, thinned to at most `pose_rate` a sim
  second, and only when it moved or a second passed) and camera frames
  (``/gpsr/camera/image``, at most one per `camera_interval` sim seconds).

Never stops or slows the executor: the executor's threads and the topic callbacks only put
the event on a queue (and the topics are thinned there, on a callback group of their own with
best-effort, shallow queues); a worker thread of the bridge makes every call into the
recorder, guarded, a failure reported once per kind through the node's logger (or this
module's). If the worker falls `max_queue` events behind, new ones are dropped (said once).
`close()` lets the worker finish the queue (bounded) and closes the file.

`trace_config_from_params` maps the executor node's parameters (``trace``,
``trace_enabled``, ``trace_viewer``) to a `TraceConfig`. `EventLog` writes the executor's
own events as JSON lines (the node's ``events_log`` parameter), independent of rerun, so a
test can compare a trace with what the executor itself did.
"""

from __future__ import annotations

import json
import logging
import math
import threading
from collections import deque
from collections.abc import Callable
from pathlib import Path
from typing import Any

from gpsr_smach.tracing.config import TraceConfig

_LOG = logging.getLogger("gpsr_smach.tracing")

POSE_TOPIC = "/gpsr/robot/pose"
CAMERA_TOPIC = "/gpsr/camera/image"
OPERATOR_SPEECH_TOPIC = "/gpsr/speech/operator"

#: How often (wall s) the node's recorder sends its buffered events to rerun: less often than the
#: recorder's default, since each send costs the same whatever it carries (a viewer lags by this).
NODE_FLUSH_INTERVAL = 1.0

#: Values of the ``trace`` parameter that switch tracing off.
OFF_WORDS = frozenset({"off", "false", "no", "none", "0", "disabled"})
#: Values of the ``trace`` parameter that mean "on, at the default path".
ON_WORDS = frozenset({"on", "true", "yes", "1", "default"})


def trace_config_from_params(trace: Any = "", enabled: Any = True, viewer: Any = "") -> TraceConfig:
    """The `TraceConfig` of the executor node's parameters.

    ``trace``: a ``.rrd`` path; "" (or on/true) for ``traces/<date-time>.rrd``; off/false/none
    (or the boolean false) switches tracing off. ``enabled`` (``trace_enabled``): false switches
    it off too. ``viewer`` (``trace_viewer``): a rerun viewer address to stream to as well,
    e.g. ``rerun+http://127.0.0.1:9876/proxy``; "" for none."""
    on = bool(enabled)
    path: str | None = None
    if isinstance(trace, bool):
        on = on and trace
    else:
        text = str(trace or "").strip()
        if text.lower() in OFF_WORDS:
            on = False
        elif text and text.lower() not in ON_WORDS:
            path = text
    url = str(viewer or "").strip() or None
    return TraceConfig(enabled=on, path=path, viewer_url=url, flush_interval=NODE_FLUSH_INTERVAL)


class ExecutorTraceBridge:
    """Records what an `Executor` (and the robot under it) does; see the module docstring.

    ``executor``: the `gpsr_smach.executor.Executor` (observers and plan hooks are used);
    ``recorder``: a `Recorder` (a `NullRecorder` makes the bridge a no-op); ``node``: an rclpy
    node to subscribe on (None: no topics); ``arena``: recorded as the map when given.
    `close()` detaches everything and closes the recorder."""

    def __init__(self, executor: Any, recorder: Any, node: Any = None, arena: Any = None, *,
                 logger: Any = None, root: str | None = None, pose_rate: float = 10.0,
                 camera_interval: float = 0.25, speech_window: float = 30.0, threaded: bool = True,
                 max_queue: int = 100_000, drain_interval: float = 0.1) -> None:
        self.executor = executor
        self.recorder = recorder
        self.node = node
        self.logger = logger if logger is not None else (node.get_logger() if node is not None else _LOG)
        self.root = root or _plan_label()
        self.pose_interval = 1.0 / pose_rate if pose_rate > 0 else 0.0
        self.camera_interval = camera_interval
        self.speech_window = speech_window
        self.failures: list[str] = []
        self._reported: set[str] = set()
        self._lock = threading.Lock()
        self._open_goals: dict[str, str] = {}          # state label -> its running goal id
        self._last_pose: tuple[float, float, float, float] | None = None  # x, y, yaw, sim time
        self._last_frame = -math.inf
        self._operator_said: list[tuple[float, str]] = []  # (sim time, text) from the topic
        self._subscriptions: list[Any] = []
        self._closed = False
        self._queue: deque[tuple[str, Callable[..., Any], tuple[Any, ...]]] = deque()
        self._max_queue = max_queue
        self._drain_interval = drain_interval
        self._wake = threading.Event()
        self._worker: threading.Thread | None = None
        self.enabled = bool(getattr(recorder, "enabled", True))
        if not self.enabled:
            return
        if threaded:
            self._worker = threading.Thread(target=self._drain_loop, name="trace-bridge", daemon=True)
            self._worker.start()
        if arena is not None:
            self._put("arena", recorder.record_arena, arena)
        executor.observers.append(self.on_event)
        executor.plan_hooks.append(self.on_plan)
        if node is not None:
            self._subscribe(node)

    # ------------------------------------------------------------------ failures

    def _report(self, key: str, exc: BaseException) -> None:
        if key in self._reported:
            return
        self._reported.add(key)
        message = f"tracing: recording {key} failed: {exc!r}; the run goes on (said once)"
        self.failures.append(message)
        try:
            warn = getattr(self.logger, "warning", None) or self.logger.warn
            warn(message)
        except Exception:
            pass

    def _guard(self, key: str, call: Callable[..., Any], *args: Any, **kwargs: Any) -> Any:
        try:
            return call(*args, **kwargs)
        except Exception as exc:  # tracing never stops the executor
            self._report(key, exc)
            return None

    # ------------------------------------------------------------------ the queue

    def _put(self, key: str, call: Callable[..., Any], *args: Any) -> None:
        """Queue one recorder call (made at once when the bridge has no worker)."""
        if self._worker is None:
            self._guard(key, call, *args)
            return
        if len(self._queue) >= self._max_queue:
            self._report("events", RuntimeError(f"the trace worker is {self._max_queue} events behind; "
                                                "events are dropped"))
            return
        self._queue.append((key, call, args))

    def _drain_loop(self) -> None:
        while True:
            self._wake.wait(self._drain_interval)
            self._drain()
            if self._closed and not self._queue:
                return

    def _drain(self) -> None:
        queue = self._queue
        while queue:
            key, call, args = queue.popleft()
            self._guard(key, call, *args)

    # ------------------------------------------------------------------ executor side

    def on_plan(self, plan: Any) -> None:
        """Plan hook: the compiled machine as a graph, before it runs."""
        if not self._closed:
            self._put("machine", self.recorder.record_machine, plan.machine, self.root)
        return None

    def on_event(self, event: Any) -> None:
        """Executor observer: one `ExecutorEvent` into the recorder."""
        if not self._closed:
            self._put(f"{event.kind} events", self._record_event, event)

    def _record_event(self, event: Any) -> None:
        rec, t, d = self.recorder, event.sim_time, event.data
        kind, name = event.kind, event.name
        if kind == "machine":
            if event.source is not None:
                rec.record_machine_event(event.source, sim_time=t)
        elif kind == "skill":
            self._record_skill(name, d, t)
        elif kind == "belief":
            if event.source is not None:
                rec.record_belief_event(event.source)
        elif kind == "command":
            if name == "started":
                rec.record_command(str(d.get("text", "")), sim_time=t)
            elif name == "interpreted":
                source = event.source
                if source is not None and callable(getattr(source, "to_dict", None)):
                    rec.record_interpretation_result(source, sim_time=t)
                else:
                    rec.record_interpretation(str(d.get("text", "")), bool(d.get("ok")),
                                              tasks=d.get("tasks") or (), error=str(d.get("reason", "")),
                                              sim_time=t)
            elif name == "finished":
                rec.record_command_result(d, sim_time=t)
                rec.flush()  # a command's end is in the file (and the viewer) at once

    def _record_skill(self, name: str, d: dict[str, Any], t: float) -> None:
        rec = self.recorder
        skill = str(d.get("skill", ""))
        label = str(d.get("label", "") or skill)
        goal_id: str | None
        if name == "goal":
            goal_id = f"{label}#{d.get('attempt', 1)}"
            with self._lock:
                self._open_goals[label] = goal_id
            rec.record_action_goal(skill, d.get("goal") or {}, goal_id=goal_id, sim_time=t)
        elif name == "feedback":
            with self._lock:
                goal_id = self._open_goals.get(label)
            rec.record_action_feedback(skill, d.get("feedback") or {}, goal_id=goal_id, sim_time=t)
        elif name == "result":
            with self._lock:
                goal_id = self._open_goals.pop(label, None)
            if goal_id is None:  # a result without a goal (the server was never reached)
                goal_id = f"{label}#{d.get('attempt', 1)}"
            result = d.get("result") or {}
            rec.record_action_result(skill, d.get("outcome") == "succeeded", str(d.get("reason", "")),
                                     str(d.get("message", "")), result=result, goal_id=goal_id,
                                     sim_time=t)
        elif name == "speech":
            speaker = str(d.get("speaker", "robot") or "robot")
            text = str(d.get("text", ""))
            if speaker != "robot" and self._heard_on_topic(text, t):
                return
            rec.record_speech(speaker, text, sim_time=t)

    def _heard_on_topic(self, text: str, sim_time: float) -> bool:
        """Whether the operator topic already gave this utterance (a listen state's result
        repeats what the operator said)."""
        wanted = text.strip().lower()
        with self._lock:
            for said_at, said in self._operator_said:
                if said == wanted and sim_time - said_at <= self.speech_window:
                    return True
        return False

    # ------------------------------------------------------------------ ROS side

    def _subscribe(self, node: Any) -> None:
        try:
            from rclpy.callback_groups import MutuallyExclusiveCallbackGroup
            from rclpy.qos import QoSProfile, ReliabilityPolicy
            from sensor_msgs.msg import Image
            from std_msgs.msg import String

            from gpsr_smach.ros_types import RobotPose
        except Exception as exc:
            self._report("topics", exc)
            return
        group = MutuallyExclusiveCallbackGroup()  # one thread at most for tracing
        cheap = QoSProfile(depth=2, reliability=ReliabilityPolicy.BEST_EFFORT)
        for msg_type, topic, callback, qos in (
                (RobotPose, POSE_TOPIC, self.on_pose, cheap),
                (Image, CAMERA_TOPIC, self.on_image, cheap),
                (String, OPERATOR_SPEECH_TOPIC, self.on_operator_speech, 20)):
            try:
                self._subscriptions.append(
                    node.create_subscription(msg_type, topic, callback, qos, callback_group=group))
            except Exception as exc:
                self._report(f"subscribing to {topic}", exc)

    def on_pose(self, msg: Any) -> None:
        """``/gpsr/robot/pose``: recorded when it moved (or a second passed), at most `pose_rate` Hz."""
        if self._closed:
            return
        try:
            t = _stamp_seconds(msg.stamp)
            x, y, yaw = float(msg.x), float(msg.y), float(msg.yaw)
            last = self._last_pose
            if last is not None:
                dt = t - last[3]
                if 0.0 <= dt < self.pose_interval:
                    return
                still = (math.hypot(x - last[0], y - last[1]) < 0.01
                         and abs(math.remainder(yaw - last[2], math.tau)) < 0.01)
                if still and 0.0 <= dt < 1.0:
                    return
            self._last_pose = (x, y, yaw, t)
            self._put("poses", self.recorder.record_pose, x, y, yaw, t)
        except Exception as exc:
            self._report("poses", exc)

    def on_image(self, msg: Any) -> None:
        """``/gpsr/camera/image``: a small frame, at most one per `camera_interval` sim seconds."""
        if self._closed:
            return
        try:
            t = _stamp_seconds(msg.header.stamp)
            if 0.0 <= t - self._last_frame < self.camera_interval:
                return
            self._last_frame = t
            self._put("camera frames", self._record_frame, msg, t)
        except Exception as exc:
            self._report("camera frames", exc)

    def _record_frame(self, msg: Any, sim_time: float) -> None:
        from gpsr_smach.tracing.ros_adapter import image_from_msg

        image, encoding = image_from_msg(msg)
        self.recorder.record_camera_frame(image, sim_time=sim_time, encoding=encoding)

    def on_operator_speech(self, msg: Any) -> None:
        """``/gpsr/speech/operator``: JSON ``{"stamp", "speaker", "text"}``."""
        if not self._closed:
            self._put("operator speech", self._record_operator_speech, str(msg.data))

    def _record_operator_speech(self, raw: str) -> None:
        data = json.loads(raw)
        text = str(data.get("text", ""))
        t = float(data["stamp"]) if data.get("stamp") is not None else None
        speaker = str(data.get("speaker") or "operator")
        if speaker == "robot":
            speaker = "operator"
        with self._lock:
            now = t if t is not None else 0.0
            self._operator_said = [(s, x) for s, x in self._operator_said if now - s <= self.speech_window]
            self._operator_said.append((now, text.strip().lower()))
        self.recorder.record_speech(speaker, text, sim_time=t)

    # ------------------------------------------------------------------ end

    def close(self, timeout: float = 10.0) -> None:
        """Stop listening, let the worker record what is queued (up to `timeout` wall seconds)
        and close the recorder (bounded; never raises)."""
        if self._closed:
            return
        self._closed = True
        if self.on_event in self.executor.observers:
            self.executor.observers.remove(self.on_event)
        if self.on_plan in self.executor.plan_hooks:
            self.executor.plan_hooks.remove(self.on_plan)
        for sub in self._subscriptions:
            try:
                self.node.destroy_subscription(sub)
            except Exception:
                pass
        self._subscriptions.clear()
        if self._worker is not None:
            self._wake.set()
            self._worker.join(timeout)
            if self._worker.is_alive():
                self._report("the end of the trace", TimeoutError(
                    f"{len(self._queue)} events still queued after {timeout:.0f} s; closing without them"))
                self._queue.clear()
        else:
            self._drain()
        self._guard("the end of the trace", self.recorder.close)

    @property
    def path(self) -> str | None:
        """The trace file (None when tracing is off or the file could not be written)."""
        return getattr(self.recorder, "path", None)


class EventLog:
    """The executor's own record of a run: every `ExecutorEvent` as one JSON line
    (``{"kind", "name", "sim_time", "data"}``), written as it happens. A test aid (the node's
    ``events_log`` parameter), independent of rerun. Never raises into the executor."""

    def __init__(self, executor: Any, path: str) -> None:
        self.executor = executor
        self._lock = threading.Lock()
        self._file: Any = open(path, "w", encoding="utf-8")  # noqa: SIM115 (closed in close())
        executor.observers.append(self.on_event)

    def on_event(self, event: Any) -> None:
        line = json.dumps({"kind": event.kind, "name": event.name, "sim_time": event.sim_time,
                           "data": event.data}, default=str, ensure_ascii=False)
        with self._lock:
            if self._file is not None:
                try:
                    self._file.write(line + "\n")
                    self._file.flush()
                except Exception:
                    pass

    def close(self) -> None:
        if self.on_event in self.executor.observers:
            self.executor.observers.remove(self.on_event)
        with self._lock:
            if self._file is not None:
                self._file.close()
                self._file = None


def last_pose_belief(path: str | Path) -> tuple[float, float] | None:
    """Where the executor last believed the robot to be (x, y), from its events log; None
    before any change of that belief (or without the file)."""
    try:
        lines = Path(path).read_text(encoding="utf-8", errors="replace").splitlines()
    except OSError:
        return None
    for line in reversed(lines):
        if '"name": "robot_pose"' not in line:
            continue
        try:
            pose = json.loads(line)["data"]["pose"]
            return float(pose["x"]), float(pose["y"])
        except (ValueError, KeyError, TypeError):
            continue  # a line still being written, or without a pose
    return None


def pose_beliefs(path: str | Path) -> int:
    """How many times the executor's belief of the robot's pose changed, from its events log
    (0 before the file exists). Harnesses that move the robot behind the executor's back
    (staging) wait on it: the next command must start from the pose localisation reports."""
    try:
        text = Path(path).read_text(encoding="utf-8", errors="replace")
    except OSError:
        return 0
    return text.count('"name": "robot_pose"')


def open_bridge(executor: Any, node: Any, arena: Any, trace: Any = "", enabled: Any = True,
                viewer: Any = "") -> ExecutorTraceBridge:
    """The executor node's tracing from its parameters: a recorder (a no-op one when tracing
    is off or cannot start) wired to `executor` and `node` by a bridge."""
    from gpsr_smach.tracing.recorder import open_recorder

    logger = node.get_logger() if node is not None else _LOG
    config = trace_config_from_params(trace, enabled, viewer)
    recorder = open_recorder(config, logger)
    bridge = ExecutorTraceBridge(executor, recorder, node, arena, logger=logger)
    if bridge.enabled and bridge.path:
        logger.info(f"tracing to {bridge.path}" + (f" and {config.viewer_url}" if config.viewer_url else ""))
    elif not config.enabled:
        logger.info("tracing off")
    return bridge


def _stamp_seconds(stamp: Any) -> float:
    return float(stamp.sec) + float(stamp.nanosec) * 1e-9


def _plan_label() -> str:
    from gpsr_smach.compiler import PLAN_LABEL

    return PLAN_LABEL
