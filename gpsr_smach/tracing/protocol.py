"""What the executor calls: the recorder interface, and a recorder that records nothing.

`TraceRecorder` and `NullRecorder` both satisfy `Recorder`; the executor holds
a `Recorder` and never needs to know whether tracing is on.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any, Protocol


class Recorder(Protocol):
    """The recording API: one method per kind of event, plain-Python arguments only.

    `sim_time` is seconds of simulated time; when None the last time given to
    any call (or `set_sim_time`) is used.
    """

    def set_sim_time(self, sim_time: float) -> None: ...
    def record_arena(self, arena: Any) -> None: ...
    def record_command(self, text: str, sim_time: float | None = None) -> None: ...
    def record_command_result(self, summary: Mapping[str, Any],
                              sim_time: float | None = None) -> None: ...
    def record_interpretation(self, text: str, ok: bool, *, tasks: Sequence[Mapping[str, Any]] = (),
                              template: str = "", score: float | None = None,
                              tokens: Sequence[Any] = (), paraphrase: str = "", error: str = "",
                              sim_time: float | None = None) -> None: ...
    def record_interpretation_result(self, result: Any, sim_time: float | None = None) -> None: ...
    def record_machine(self, machine: Any, root: str = "SM_ROOT",
                       sim_time: float | None = None) -> None: ...
    def record_transition(self, container_path: str, from_state: str | None, outcome: str | None,
                          to_state: str | None, sim_time: float | None = None) -> None: ...
    def record_transition_event(self, event: Any, sim_time: float | None = None) -> None: ...
    def record_machine_event(self, event: Any, sim_time: float | None = None) -> None: ...
    def record_action_goal(self, skill: str, goal: Mapping[str, Any], goal_id: str | None = None,
                           sim_time: float | None = None) -> str: ...
    def record_action_feedback(self, skill: str, feedback: Mapping[str, Any],
                               goal_id: str | None = None, sim_time: float | None = None) -> None: ...
    def record_action_result(self, skill: str, success: bool, reason: str, message: str = "",
                             result: Mapping[str, Any] | None = None, goal_id: str | None = None,
                             sim_time: float | None = None) -> None: ...
    def record_speech(self, speaker: str, text: str, sim_time: float | None = None) -> None: ...
    def record_world_change(self, item: str, change: str, before: Mapping[str, Any] | None,
                            after: Mapping[str, Any] | None,
                            sim_time: float | None = None) -> None: ...
    def record_belief_event(self, event: Any) -> None: ...
    def record_pose(self, x: float, y: float, yaw: float, sim_time: float | None = None) -> None: ...
    def record_camera_frame(self, image: Any, sim_time: float | None = None,
                            encoding: str = "rgb8") -> None: ...
    def flush(self) -> None: ...
    def close(self) -> None: ...


class NullRecorder:
    """A recorder that records nothing (tracing off, and the benchmark's baseline)."""

    enabled = False
    path: str | None = None

    def set_sim_time(self, sim_time: float) -> None:
        pass

    def record_arena(self, arena: Any) -> None:
        pass

    def record_command(self, text: str, sim_time: float | None = None) -> None:
        pass

    def record_command_result(self, summary: Mapping[str, Any],
                              sim_time: float | None = None) -> None:
        pass

    def record_interpretation(self, text: str, ok: bool, *, tasks: Sequence[Mapping[str, Any]] = (),
                              template: str = "", score: float | None = None,
                              tokens: Sequence[Any] = (), paraphrase: str = "", error: str = "",
                              sim_time: float | None = None) -> None:
        pass

    def record_interpretation_result(self, result: Any, sim_time: float | None = None) -> None:
        pass

    def record_machine(self, machine: Any, root: str = "SM_ROOT",
                       sim_time: float | None = None) -> None:
        pass

    def record_transition(self, container_path: str, from_state: str | None, outcome: str | None,
                          to_state: str | None, sim_time: float | None = None) -> None:
        pass

    def record_transition_event(self, event: Any, sim_time: float | None = None) -> None:
        pass

    def record_machine_event(self, event: Any, sim_time: float | None = None) -> None:
        pass

    def record_action_goal(self, skill: str, goal: Mapping[str, Any], goal_id: str | None = None,
                           sim_time: float | None = None) -> str:
        return goal_id or ""

    def record_action_feedback(self, skill: str, feedback: Mapping[str, Any],
                               goal_id: str | None = None, sim_time: float | None = None) -> None:
        pass

    def record_action_result(self, skill: str, success: bool, reason: str, message: str = "",
                             result: Mapping[str, Any] | None = None, goal_id: str | None = None,
                             sim_time: float | None = None) -> None:
        pass

    def record_speech(self, speaker: str, text: str, sim_time: float | None = None) -> None:
        pass

    def record_world_change(self, item: str, change: str, before: Mapping[str, Any] | None,
                            after: Mapping[str, Any] | None, sim_time: float | None = None) -> None:
        pass

    def record_belief_event(self, event: Any) -> None:
        pass

    def record_pose(self, x: float, y: float, yaw: float, sim_time: float | None = None) -> None:
        pass

    def record_camera_frame(self, image: Any, sim_time: float | None = None,
                            encoding: str = "rgb8") -> None:
        pass

    def flush(self) -> None:
        pass

    def close(self) -> None:
        pass

    def __enter__(self) -> NullRecorder:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()
