"""`TraceRecorder`: one rerun recording per run, written to a file and optionally to a viewer.

Every event is logged on two timelines, ``sim_time`` (seconds of simulated
time) and ``step`` (1, 2, 3 ... in recording order), at a documented entity
path (`entity_paths`), as a TextLog a person reads in the viewer plus the
event itself as one JSON object (component ``event``) a program reads back.

Cheap on the caller's thread: most calls append to a per-entity buffer that
is sent as columns (`send_columns`) every `flush_interval` seconds or
`flush_events` events; rerun's own writer thread does the encoding and I/O.
Each recorder has its own `rr.RecordingStream` (never the global one), so
several can coexist. The file and the viewer get separate streams with the
same recording id, so a viewer that is slow or gone never holds up the file.

Never raises into the executor: when the file cannot be written or the viewer
goes away, it says so once through the logger and goes on without that sink.
"""

from __future__ import annotations

import json
import logging
import math
import os
import socket
import threading
import time
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any
from urllib.parse import urlparse

import numpy as np
import rerun as rr

from gpsr_smach.tracing import entity_paths as ep
from gpsr_smach.tracing.adapters import belief_summary, container_path_text, token_words
from gpsr_smach.tracing.arena_map import arena_layers
from gpsr_smach.tracing.config import TraceConfig
from gpsr_smach.tracing.describe import describe
from gpsr_smach.tracing.machine_graph import (
    OUTCOME_NODE,
    MachineGraph,
    build_machine_graph,
    outcome_node_id,
)

_LOG = logging.getLogger("gpsr_smach.tracing")

ACTIVE_COLOR = (255, 140, 0)
ACTIVE_PARENT_COLOR = (255, 205, 120)
VISITED_COLOR = (110, 170, 230)
IDLE_COLOR = (150, 150, 150)
OUTCOME_COLOR = (200, 200, 200)
ROBOT_COLOR = (20, 20, 20)
PATH_COLOR = (90, 90, 90)
BELIEVED_OBJECT_COLOR = (255, 120, 120)
BELIEVED_PERSON_COLOR = (120, 150, 255)
DEFAULT_VIEWER_PORT = 9876


def _safe_segment(name: str) -> str:
    """A skill name as one entity path segment."""
    cleaned = "".join(c if c.isalnum() or c in "_-" else "_" for c in str(name))
    return cleaned or "unknown"


@dataclass
class _TextBatch:
    """Buffered TextLog events of one entity, sent together as columns."""

    steps: list[int] = field(default_factory=list)
    times: list[float] = field(default_factory=list)
    texts: list[str] = field(default_factory=list)
    levels: list[str] = field(default_factory=list)
    events: list[str] = field(default_factory=list)

    def clear(self) -> None:
        for column in (self.steps, self.times, self.texts, self.levels, self.events):
            column.clear()


@dataclass
class _PoseBatch:
    """Buffered robot poses, sent together as Arrows3D columns."""

    steps: list[int] = field(default_factory=list)
    times: list[float] = field(default_factory=list)
    poses: list[tuple[float, float, float]] = field(default_factory=list)
    events: list[str] = field(default_factory=list)

    def clear(self) -> None:
        for column in (self.steps, self.times, self.poses, self.events):
            column.clear()


@dataclass
class _Sink:
    """One rerun stream (the file's or the viewer's) and whether it still works."""

    name: str
    stream: rr.RecordingStream
    target: str


@dataclass
class _OpenGoal:
    sim_time: float
    wall_time: float


# The JSON of each event goes in the component named ep.EVENT_COMPONENT ("event").
assert ep.EVENT_COMPONENT == "event"


class TraceRecorder:
    """Records one run. See the module docstring; the methods are the `Recorder` protocol."""

    enabled = True

    def __init__(self, config: TraceConfig | None = None, logger: Any = None) -> None:
        self.config = config or TraceConfig()
        self.path: str | None = self.config.resolved_path()
        self._logger = logger or _LOG
        self._lock = threading.RLock()
        self._reported: set[str] = set()
        self._sinks: list[_Sink] = []
        self._step = 0
        self._sim_time = 0.0
        self._text_batches: dict[str, _TextBatch] = {}
        self._poses = _PoseBatch()
        self._pending = 0
        self._last_flush = time.monotonic()
        self._last_probe = time.monotonic()
        self._goals: dict[tuple[str, str], _OpenGoal] = {}
        self._last_goal: dict[str, str] = {}
        self._goal_counter = 0
        self._graph: MachineGraph | None = None
        self._visited: set[str] = set()
        self._path_points: list[tuple[float, float, float]] = []
        self._path_dirty = False
        self._path_logged_at = -math.inf
        self._believed: dict[str, dict[str, tuple[float, float]]] = {"object": {}, "person": {}}
        self._arena_name: str | None = None
        self._closed = False
        self.failures: list[str] = []
        self._open_file()
        if self.config.viewer_url:
            self._open_viewer(self.config.viewer_url)
        self._log_run_header()

    # ------------------------------------------------------------------ sinks

    def _report(self, key: str, message: str) -> None:
        """Say a problem once (per kind of problem) and remember it."""
        if key in self._reported:
            return
        self._reported.add(key)
        self.failures.append(message)
        try:
            warn = getattr(self._logger, "warning", None) or self._logger.warn
            warn(message)
        except Exception:  # a broken logger must not stop the run either
            pass

    def _new_stream(self) -> rr.RecordingStream:
        return rr.RecordingStream(self.config.application_id, recording_id=self.config.run_id,
                                  make_default=False, make_thread_default=False)

    def _open_file(self) -> None:
        path = self.path or ""
        try:
            directory = os.path.dirname(os.path.abspath(path))
            os.makedirs(directory, exist_ok=True)
            stream = self._new_stream()
            stream.save(path)
        except Exception as exc:
            self._report("file", f"tracing: cannot write the trace file {path}: {exc}; "
                                 "the run goes on without it")
            self.path = None
            return
        self._sinks.append(_Sink("file", stream, path))

    def _open_viewer(self, url: str) -> None:
        if not self._viewer_reachable(url):
            self._report("viewer", f"tracing: no rerun viewer answers at {url}; "
                                   "tracing to the file only")
            return
        try:
            stream = self._new_stream()
            stream.connect_grpc(url)
        except Exception as exc:
            self._report("viewer", f"tracing: cannot stream to the rerun viewer at {url}: {exc}; "
                                   "tracing to the file only")
            return
        self._sinks.append(_Sink("viewer", stream, url))

    @staticmethod
    def _viewer_reachable(url: str, timeout: float = 0.3) -> bool:
        parsed = urlparse(url)
        host = parsed.hostname or "127.0.0.1"
        port = parsed.port or DEFAULT_VIEWER_PORT
        try:
            with socket.create_connection((host, port), timeout=timeout):
                return True
        except OSError:
            return False

    def _drop_sink(self, sink: _Sink, reason: str) -> None:
        """Stop using a sink that failed; its teardown runs off the caller's thread."""
        if sink in self._sinks:
            self._sinks.remove(sink)
        if sink.name == "file":
            self._report("file", f"tracing: writing the trace file {sink.target} failed: {reason}; "
                                 "the run goes on without it")
        else:
            self._report("viewer", f"tracing: the rerun viewer at {sink.target} went away "
                                   f"({reason}); tracing to the file only")
        threading.Thread(target=self._teardown, args=(sink, 0.5), daemon=True).start()

    @staticmethod
    def _teardown(sink: _Sink, timeout: float) -> None:
        try:
            sink.stream.flush(timeout_sec=timeout)
        except Exception:
            pass
        try:
            sink.stream.disconnect()
        except Exception:
            pass

    def _each_sink(self, action: str, call: Any) -> None:
        for sink in list(self._sinks):
            try:
                call(sink.stream)
            except Exception as exc:
                self._drop_sink(sink, f"{action}: {exc}")

    # ------------------------------------------------------------------ time and buffering

    def _stamp(self, sim_time: float | None) -> tuple[int, float]:
        """The next step number and the sim time of an event (the last known one when None)."""
        if sim_time is not None:
            self._sim_time = float(sim_time)
        self._step += 1
        return self._step, self._sim_time

    def set_sim_time(self, sim_time: float) -> None:
        """Set the sim time used by later calls that give none."""
        with self._lock:
            self._sim_time = float(sim_time)

    @property
    def active(self) -> bool:
        """Whether anything is still being written (a file or a viewer)."""
        return bool(self._sinks) and not self._closed

    def _text_event(self, path: str, data: dict[str, Any], sim_time: float | None,
                    level: str = "INFO") -> None:
        if not self.active:
            return
        step, t = self._stamp(sim_time)
        batch = self._text_batches.get(path)
        if batch is None:
            batch = self._text_batches[path] = _TextBatch()
        batch.steps.append(step)
        batch.times.append(t)
        batch.texts.append(describe(data))
        batch.levels.append(level)
        batch.events.append(json.dumps(data, default=str, ensure_ascii=False,
                                       separators=(",", ":")))
        self._after_event()

    def _after_event(self) -> None:
        self._pending += 1
        if (self._pending >= self.config.flush_events
                or time.monotonic() - self._last_flush >= self.config.flush_interval):
            self._flush_buffers()

    def _log_now(self, path: str, archetypes: Sequence[Any], step: int | None, t: float | None,
                 static: bool = False) -> None:
        """Log rare, bulky things (graph, images, map layers) at once, on every sink."""
        def log(stream: rr.RecordingStream) -> None:
            if not static and step is not None and t is not None:
                stream.set_time(ep.STEP, sequence=step)
                stream.set_time(ep.SIM_TIME, duration=t)
            stream.log(path, *archetypes, static=static)
        self._each_sink("log", log)

    def _flush_buffers(self) -> None:
        self._pending = 0
        self._last_flush = time.monotonic()
        for path, batch in self._text_batches.items():
            if not batch.steps:
                continue
            indexes = [rr.TimeColumn(ep.STEP, sequence=batch.steps),
                       rr.TimeColumn(ep.SIM_TIME, duration=batch.times)]
            columns = [*rr.TextLog.columns(text=batch.texts, level=batch.levels),
                       *rr.AnyValues.columns(event=batch.events)]
            self._each_sink("send", lambda s, p=path, i=indexes, c=columns:
                            s.send_columns(p, indexes=i, columns=c))
            batch.clear()
        if self._poses.steps:
            poses = np.asarray(self._poses.poses, dtype=np.float64)
            origins = np.column_stack([poses[:, 0], poses[:, 1], np.zeros(len(poses))])
            vectors = np.column_stack([0.4 * np.cos(poses[:, 2]), 0.4 * np.sin(poses[:, 2]),
                                       np.zeros(len(poses))])
            indexes = [rr.TimeColumn(ep.STEP, sequence=self._poses.steps),
                       rr.TimeColumn(ep.SIM_TIME, duration=self._poses.times)]
            columns = [*rr.Arrows3D.columns(origins=origins, vectors=vectors),
                       *rr.AnyValues.columns(event=self._poses.events)]
            self._each_sink("send", lambda s: s.send_columns(ep.ROBOT, indexes=indexes,
                                                             columns=columns))
            self._poses.clear()
        self._maybe_log_path(force=False)
        if any(s.name == "viewer" for s in self._sinks) and (
                time.monotonic() - self._last_probe >= self.config.viewer_probe_interval):
            self._last_probe = time.monotonic()
            for sink in [s for s in self._sinks if s.name == "viewer"]:
                if not self._viewer_reachable(sink.target, timeout=0.1):
                    self._drop_sink(sink, "it no longer answers")

    def flush(self) -> None:
        """Send everything buffered to rerun now (it is written by rerun's own thread)."""
        with self._lock:
            if self.active:
                self._flush_buffers()

    # ------------------------------------------------------------------ run, arena, command

    def _log_run_header(self) -> None:
        data = {"kind": "run", "run_id": self.config.run_id,
                "application_id": self.config.application_id, "arena": self._arena_name,
                "started": time.strftime("%Y-%m-%dT%H:%M:%S%z")}
        self._log_now(ep.RUN, [rr.TextDocument(describe(data)),
                               rr.AnyValues(event=json.dumps(data))],
                      None, None, static=True)

    def record_arena(self, arena: Any) -> None:
        """The arena map (rooms, furniture, doors, start places of objects and people), static."""
        with self._lock:
            if not self.active:
                return
            try:
                layers = arena_layers(arena)
            except Exception as exc:
                self._report("arena", f"tracing: cannot draw the arena map: {exc}")
                return
            self._arena_name = getattr(arena, "name", None)
            for layer in layers:
                self._log_now(layer.path, [layer.archetype], None, None, static=True)
            self._log_run_header()

    def record_command(self, text: str, sim_time: float | None = None) -> None:
        """A command the executor was given (as text)."""
        with self._lock:
            self._text_event(ep.COMMAND, {"kind": "command", "text": text}, sim_time)

    def record_command_result(self, summary: Mapping[str, Any],
                              sim_time: float | None = None) -> None:
        """The command summary (`{"text", "tasks", "outcomes", "outcome"}`) when it ends."""
        with self._lock:
            data = {**dict(summary), "kind": "command_result"}
            level = "INFO" if summary.get("outcome") == "succeeded" else "WARN"
            self._text_event(ep.COMMAND, data, sim_time, level)

    # ------------------------------------------------------------------ interpretation

    def record_interpretation(self, text: str, ok: bool, *, tasks: Sequence[Mapping[str, Any]] = (),
                              template: str = "", score: float | None = None,
                              tokens: Sequence[Any] = (), paraphrase: str = "", error: str = "",
                              sim_time: float | None = None) -> None:
        """What the interpreter made of a command: tokens, template, score and task list (or why not)."""
        with self._lock:
            data: dict[str, Any] = {"kind": "interpretation", "text": text, "ok": bool(ok),
                                    "tasks": [dict(t) for t in tasks], "template": template,
                                    "score": score, "tokens": token_words(tokens),
                                    "paraphrase": paraphrase}
            if error:
                data["error"] = error
            self._text_event(ep.INTERPRETATION, data, sim_time, "INFO" if ok else "WARN")

    def record_interpretation_result(self, result: Any, sim_time: float | None = None) -> None:
        """Adapter for `interpretation`'s InterpretationResult / InterpretationError."""
        d = result.to_dict()
        self.record_interpretation(
            d.get("text", ""), bool(d.get("ok")), tasks=d.get("tasks", ()),
            template=d.get("template", ""), score=d.get("score"), tokens=d.get("tokens", ()),
            paraphrase=d.get("paraphrase", ""), error=d.get("error", ""), sim_time=sim_time)

    # ------------------------------------------------------------------ machine and states

    def record_machine(self, machine: Any, root: str = "SM_ROOT",
                       sim_time: float | None = None) -> None:
        """The compiled machine as a graph (its node ids are the state paths under `root`)."""
        try:
            graph = build_machine_graph(machine, root)
        except Exception as exc:
            with self._lock:
                self._report("machine", f"tracing: cannot draw the state machine: {exc}")
            return
        self.record_machine_graph(graph, sim_time)

    def record_machine_graph(self, graph: MachineGraph, sim_time: float | None = None) -> None:
        """Like `record_machine`, from a graph already built."""
        with self._lock:
            if not self.active:
                return
            self._graph = graph
            self._visited = set()
            step, t = self._stamp(sim_time)
            data = {"kind": "machine", "graph": graph.to_dict()}
            self._log_now(ep.MACHINE, [
                self._graph_nodes(active=None),
                rr.GraphEdges([(e.source, e.target) for e in graph.edges], graph_type="directed"),
                rr.TextLog(describe(data)),
                rr.AnyValues(event=json.dumps(data, default=str)),
            ], step, t)

    def _graph_nodes(self, active: str | None) -> rr.GraphNodes:
        graph = self._graph
        assert graph is not None
        on_path: set[str] = set()
        if active:
            parts = active.split("/")
            on_path = {"/".join(parts[:i]) for i in range(1, len(parts) + 1)}
        colors = []
        for node in graph.nodes:
            if node.id == active:
                colors.append(ACTIVE_COLOR)
            elif node.id in on_path:
                colors.append(ACTIVE_PARENT_COLOR)
            elif node.id in self._visited:
                colors.append(VISITED_COLOR)
            elif node.kind == OUTCOME_NODE:
                colors.append(OUTCOME_COLOR)
            else:
                colors.append(IDLE_COLOR)
        return rr.GraphNodes([n.id for n in graph.nodes], labels=[n.label for n in graph.nodes],
                             colors=colors)

    def record_transition(self, container_path: str, from_state: str | None, outcome: str | None,
                          to_state: str | None, sim_time: float | None = None) -> None:
        """A transition inside a container: `from_state` returned `outcome`, `to_state` runs next
        (None: the container ends with `outcome`; `from_state` None: the container starts)."""
        with self._lock:
            if not self.active:
                return
            container = container_path_text(container_path)
            active = f"{container}/{to_state}" if to_state is not None else container
            data = {"kind": "transition", "container": container, "from_state": from_state,
                    "outcome": outcome, "to_state": to_state, "active": active}
            self._text_event(ep.STATE, data, sim_time)
            if self._graph is not None:
                node = active
                if to_state is None or node not in self._graph.index:
                    end = outcome_node_id(container, str(to_state if to_state else outcome))
                    node = end if end in self._graph.index else node
                self._visited.add(node)
                self._log_now(ep.MACHINE, [self._graph_nodes(active=node)], self._step,
                              self._sim_time)

    def record_transition_event(self, event: Any, sim_time: float | None = None) -> None:
        """Adapter for `gpsr_smach.introspection.TransitionEvent`. Its `time` comes from the
        clock given to `instrument()` (wall time unless told otherwise), so it is not used:
        pass `sim_time` (e.g. ``sim_time=event.time`` with a sim clock), or the last known
        sim time applies."""
        self.record_transition(event.container_path, event.from_state, event.outcome,
                               event.to_state, sim_time)

    def record_machine_event(self, event: Any, sim_time: float | None = None) -> None:
        """A sink for `instrument(machine, sink)`'s events: a StartEvent makes each initial
        state active (a transition with `from_state` None), a TransitionEvent is recorded as
        it is, a TerminationEvent adds nothing (its TransitionEvent to None came first)."""
        if hasattr(event, "initial_states"):
            for state in event.initial_states:
                self.record_transition(event.container_path, None, None, str(state), sim_time)
        elif hasattr(event, "terminal_states"):
            return
        else:
            self.record_transition_event(event, sim_time)

    # ------------------------------------------------------------------ actions

    def record_action_goal(self, skill: str, goal: Mapping[str, Any], goal_id: str | None = None,
                           sim_time: float | None = None) -> str:
        """A goal sent to a skill's action server; returns the goal id (made up when not given)."""
        with self._lock:
            if goal_id is None:
                self._goal_counter += 1
                goal_id = f"{skill}-{self._goal_counter}"
            if not self.active:
                return goal_id
            self._goals[(skill, goal_id)] = _OpenGoal(
                float(sim_time) if sim_time is not None else self._sim_time, time.monotonic())
            self._last_goal[skill] = goal_id
            data = {"kind": "action_goal", "skill": skill, "goal_id": goal_id, "goal": dict(goal)}
            self._text_event(ep.skill_path(ep.ACTION, _safe_segment(skill)), data, sim_time)
            return goal_id

    def record_action_feedback(self, skill: str, feedback: Mapping[str, Any],
                               goal_id: str | None = None, sim_time: float | None = None) -> None:
        """Feedback from a skill's action server for a goal (the skill's last goal when None)."""
        with self._lock:
            goal_id = goal_id or self._last_goal.get(skill)
            data = {"kind": "action_feedback", "skill": skill, "goal_id": goal_id,
                    "feedback": dict(feedback)}
            self._text_event(ep.skill_path(ep.ACTION, _safe_segment(skill)), data, sim_time)

    def record_action_result(self, skill: str, success: bool, reason: str, message: str = "",
                             result: Mapping[str, Any] | None = None, goal_id: str | None = None,
                             sim_time: float | None = None) -> None:
        """A skill's result (success, reason code, message, what it observed) and its duration
        in sim time since its goal (and in wall time)."""
        with self._lock:
            if not self.active:
                return
            goal_id = goal_id or self._last_goal.get(skill)
            opened = self._goals.pop((skill, goal_id or ""), None)
            t = float(sim_time) if sim_time is not None else self._sim_time
            duration = round(t - opened.sim_time, 6) if opened else None
            wall = round(time.monotonic() - opened.wall_time, 6) if opened else None
            data = {"kind": "action_result", "skill": skill, "goal_id": goal_id,
                    "success": bool(success), "reason": reason, "message": message,
                    "result": dict(result or {}), "duration": duration, "wall_duration": wall}
            segment = _safe_segment(skill)
            self._text_event(ep.skill_path(ep.ACTION, segment), data, t,
                             "INFO" if success else "WARN")
            if duration is not None:
                self._log_now(ep.skill_path(ep.ACTION_DURATION, segment), [rr.Scalars(duration)],
                              self._step, t)

    # ------------------------------------------------------------------ speech and world

    def record_speech(self, speaker: str, text: str, sim_time: float | None = None) -> None:
        """Something said: `speaker` is "robot" or "operator" (anyone else counts as operator)."""
        with self._lock:
            path = ep.SPEECH_ROBOT if speaker == "robot" else ep.SPEECH_OPERATOR
            self._text_event(path, {"kind": "speech", "speaker": speaker, "text": text}, sim_time)

    def record_world_change(self, item: str, change: str, before: Mapping[str, Any] | None,
                            after: Mapping[str, Any] | None,
                            sim_time: float | None = None) -> None:
        """A change of belief about `item` (`change` is the update that made it); `before` and
        `after` are plain summaries (type, status, zone, room, holder, pose {x, y, yaw})."""
        with self._lock:
            if not self.active:
                return
            data = {"kind": "world_change", "item": item, "change": change,
                    "before": dict(before) if before else None,
                    "after": dict(after) if after else None}
            self._text_event(ep.WORLD_CHANGES, data, sim_time)
            kind = (after or before or {}).get("type")
            if kind in self._believed:
                pose = (after or {}).get("pose")
                places = self._believed[kind]
                if pose:
                    places[item] = (float(pose["x"]), float(pose["y"]))
                else:
                    places.pop(item, None)
                self._log_believed(kind)

    def _log_believed(self, kind: str) -> None:
        places = self._believed[kind]
        path = ep.MAP_BELIEVED_OBJECTS if kind == "object" else ep.MAP_BELIEVED_PEOPLE
        color = BELIEVED_OBJECT_COLOR if kind == "object" else BELIEVED_PERSON_COLOR
        height = 0.8 if kind == "object" else 1.2
        names = sorted(places)
        points = rr.Points3D([(places[n][0], places[n][1], height) for n in names],
                             labels=[n.replace("_", " ") for n in names], colors=color, radii=0.06)
        self._log_now(path, [points], self._step, self._sim_time)

    def record_belief_event(self, event: Any) -> None:
        """Adapter for the world model's BeliefEvent: pass this method to `WorldModel.subscribe`."""
        try:
            before, after = belief_summary(event.before), belief_summary(event.after)
        except Exception as exc:
            with self._lock:
                self._report("belief", f"tracing: cannot read a world-model event: {exc}")
            return
        self.record_world_change(str(event.item), str(event.kind), before, after, event.time)

    # ------------------------------------------------------------------ robot and camera

    def record_pose(self, x: float, y: float, yaw: float, sim_time: float | None = None) -> None:
        """The robot's pose as its localisation believes it (call at up to ~10 Hz)."""
        with self._lock:
            if not self.active:
                return
            step, t = self._stamp(sim_time)
            x, y, yaw = float(x), float(y), float(yaw)
            self._poses.steps.append(step)
            self._poses.times.append(t)
            self._poses.poses.append((x, y, yaw))
            self._poses.events.append(
                f'{{"kind":"pose","x":{x!r},"y":{y!r},"yaw":{yaw!r}}}')
            last = self._path_points[-1] if self._path_points else None
            if last is None or math.hypot(x - last[0], y - last[1]) >= self.config.path_min_step:
                self._path_points.append((x, y, 0.0))
                self._path_dirty = True
            self._after_event()

    def _maybe_log_path(self, force: bool) -> None:
        if not self._path_dirty:
            return
        if not force and self._sim_time - self._path_logged_at < self.config.path_interval:
            return
        self._path_dirty = False
        self._path_logged_at = self._sim_time
        self._log_now(ep.ROBOT_PATH, [rr.LineStrips3D([self._path_points], colors=PATH_COLOR)],
                      self._step, self._sim_time)

    def record_camera_frame(self, image: Any, sim_time: float | None = None,
                            encoding: str = "rgb8") -> None:
        """A camera frame when perception runs (H×W, H×W×3 or H×W×4 uint8; bgr8/bgra8 are
        turned to RGB), shrunk to at most `image_max_width` pixels wide."""
        with self._lock:
            if not self.active:
                return
            try:
                array = np.asarray(image)
                if array.ndim not in (2, 3):
                    raise ValueError(f"an image has 2 or 3 dimensions, not {array.ndim}")
                height, width = array.shape[:2]
                stride = max(1, math.ceil(width / max(1, self.config.image_max_width)))
                small = array[::stride, ::stride]
                if encoding in ("bgr8", "bgra8") and small.ndim == 3:
                    small = small[..., [2, 1, 0, *([3] if small.shape[2] == 4 else [])]]
                small = np.ascontiguousarray(small, dtype=np.uint8)
            except Exception as exc:
                self._report("image", f"tracing: cannot log a camera frame: {exc}")
                return
            step, t = self._stamp(sim_time)
            data = {"kind": "camera_frame", "width": int(small.shape[1]),
                    "height": int(small.shape[0]), "source_width": int(width),
                    "source_height": int(height), "encoding": encoding}
            self._log_now(ep.CAMERA, [rr.Image(small),
                                      rr.AnyValues(event=json.dumps(data))],
                          step, t)

    # ------------------------------------------------------------------ end

    def close(self, timeout: float = 5.0) -> None:
        """Send what is buffered, finish the file (rerun writes its footer) and let the viewer go.

        Bounded: the file gets up to `timeout` seconds; the viewer's stream is let go on a
        background thread, so a dead viewer cannot hold the caller up."""
        with self._lock:
            if self._closed:
                return
            if self._sinks:
                self._flush_buffers()
                self._maybe_log_path(force=True)
            self._closed = True
            sinks, self._sinks = self._sinks, []
        for sink in sinks:
            if sink.name == "viewer":
                threading.Thread(target=self._teardown, args=(sink, 2.0), daemon=True).start()
                continue
            try:
                sink.stream.flush(timeout_sec=timeout)
                sink.stream.disconnect()
            except Exception as exc:
                self._report("file", f"tracing: finishing the trace file {sink.target} failed: "
                                     f"{exc}")

    def __enter__(self) -> TraceRecorder:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


def open_recorder(config: TraceConfig | None = None, logger: Any = None) -> Any:
    """A `TraceRecorder` when tracing is on, else a `NullRecorder` (both are `Recorder`s)."""
    from gpsr_smach.tracing.protocol import NullRecorder

    config = config or TraceConfig()
    if not config.enabled:
        return NullRecorder()
    try:
        return TraceRecorder(config, logger)
    except Exception as exc:  # never let tracing stop the executor
        (logger or _LOG).warning(f"tracing: cannot start: {exc}; the run goes on untraced")
        return NullRecorder()
