"""One readable line per trace event, shared by the recorder's TextLogs and the replay timeline.

The recorder stores each event as a JSON object; this module turns such an
object back into the line a person reads, so the viewer's text logs and the
headless timeline say the same thing.
"""

from __future__ import annotations

import json
from collections.abc import Mapping, Sequence
from typing import Any

from world_model.reasons import Reason

#: The short label of each event kind in the timeline's second column.
LABELS: dict[str, str] = {
    "run": "run",
    "command": "command",
    "command_result": "result",
    "interpretation": "interpret",
    "machine": "machine",
    "transition": "state",
    "action_goal": "action",
    "action_feedback": "action",
    "action_result": "action",
    "speech": "speech",
    "world_change": "world",
    "pose": "pose",
    "camera_frame": "camera",
}


def compact_json(value: Any) -> str:
    """JSON on one line, keys in the order given, non-JSON values as text."""
    return json.dumps(value, default=str, ensure_ascii=False, separators=(",", ":"))


def format_task(task: Mapping[str, Any]) -> str:
    """``get_object(coke, kitchen_table)`` for a task in the JSON contract's form."""
    params = ", ".join(str(p) for p in task.get("params", ()))
    return f"{task.get('action_type', '?')}({params})"


def format_tasks(tasks: Sequence[Mapping[str, Any]]) -> str:
    return "; ".join(format_task(t) for t in tasks) or "no tasks"


def _world(data: Mapping[str, Any]) -> str:
    before = data.get("before") or {}
    after = data.get("after") or {}
    text = f"{data.get('item')}: {data.get('change')}"
    old, new = before.get("status"), after.get("status")
    if new and old and old != new:
        text += f" {old} -> {new}"
    elif new:
        text += f" {new}"
    elif not after:
        text += " (forgotten)"
    if after.get("zone"):
        text += f" at {after['zone']}"
    if after.get("holder"):
        text += f" with {after['holder']}"
    if after.get("holding") is not None:
        hand_of = {obj: hand for hand, obj in (after.get("hands") or {}).items()}
        held = [f"{obj} ({hand_of[obj]} hand)" if obj in hand_of else str(obj) for obj in after["holding"]]
        text += f" holding [{', '.join(held)}]"
    return text


def _result(data: Mapping[str, Any]) -> str:
    verdict = "succeeded" if data.get("success") else "failed"
    text = f"{data.get('skill')} -> {verdict} {data.get('reason')}"
    if data.get("duration") is not None:
        text += f" in {float(data['duration']):.3f}s"
    if data.get("message"):
        text += f": {data['message']}"
    return text


def _command_result(data: Mapping[str, Any]) -> str:
    parts = []
    for o in data.get("outcomes", ()):
        part = f"{o.get('step')} {o.get('action_type')} {o.get('outcome')}"
        if o.get("reason") and o.get("reason") != Reason.OK:
            part += f" ({o['reason']})"
        parts.append(part)
    return f"{data.get('outcome')}" + (f": {', '.join(parts)}" if parts else "")


def _interpretation(data: Mapping[str, Any]) -> str:
    if not data.get("ok"):
        return f"\"{data.get('text')}\" -> not understood: {data.get('error')}"
    score = data.get("score")
    score_text = f", score {float(score):.3f}" if score is not None else ""
    return (f"\"{data.get('text')}\" -> {format_tasks(data.get('tasks', ()))} "
            f"[template {data.get('template')}{score_text}]")


def _transition(data: Mapping[str, Any]) -> str:
    if data.get("to_state") is None:
        return f"{data.get('container')}/{data.get('from_state')} returned {data.get('outcome')}"
    if data.get("from_state") is None:
        return f"{data.get('active')}  (start)"
    return f"{data.get('active')}  ({data.get('from_state')}: {data.get('outcome')})"


def _machine(data: Mapping[str, Any]) -> str:
    graph = data.get("graph", {})
    states = [n for n in graph.get("nodes", ()) if n.get("kind") != "outcome"]
    return f"{graph.get('root')}: {len(states)} states, {len(graph.get('edges', ()))} transitions"


def describe(data: Mapping[str, Any]) -> str:
    """The readable line of one event (without time and label)."""
    kind = data.get("kind")
    if kind == "run":
        arena = f", arena {data['arena']}" if data.get("arena") else ""
        return f"{data.get('run_id')} ({data.get('application_id')}{arena})"
    if kind == "command":
        return f"\"{data.get('text')}\""
    if kind == "command_result":
        return _command_result(data)
    if kind == "interpretation":
        return _interpretation(data)
    if kind == "machine":
        return _machine(data)
    if kind == "transition":
        return _transition(data)
    if kind == "action_goal":
        return f"{data.get('skill')} goal {compact_json(data.get('goal', {}))}"
    if kind == "action_feedback":
        return f"{data.get('skill')} feedback {compact_json(data.get('feedback', {}))}"
    if kind == "action_result":
        return _result(data)
    if kind == "speech":
        return f"{data.get('speaker')}: \"{data.get('text')}\""
    if kind == "world_change":
        return _world(data)
    if kind == "pose":
        return f"({float(data['x']):.2f}, {float(data['y']):.2f}, {float(data['yaw']):.2f})"
    if kind == "camera_frame":
        return (f"{data.get('width')}x{data.get('height')} frame"
                f" (from {data.get('source_width')}x{data.get('source_height')})")
    return compact_json(dict(data))
