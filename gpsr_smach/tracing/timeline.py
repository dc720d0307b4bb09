"""The headless views of a trace: a readable timeline, and JSON lines for programs.

Timeline: a header naming the run, then one line per event,
``  <sim time>s  <step>  <label>  <what happened>``; robot poses (ten a second)
and action feedback are summed up at the end instead of listed.
JSON lines: the run header first (``"kind": "run"``), then one object per
event in step order, each with ``step``, ``sim_time``, ``entity``, ``kind`` and
the event's own fields.
"""

from __future__ import annotations

import json
import math
from itertools import pairwise

from gpsr_smach.tracing.describe import LABELS, describe
from gpsr_smach.tracing.reader import Trace

#: Event kinds left out of the timeline's lines (summed up at the end instead).
SUMMED_UP = ("pose", "action_feedback")


def format_timeline(trace: Trace) -> str:
    """The readable timeline of `trace` (ends with a newline)."""
    header = describe({"kind": "run", **trace.run}) if trace.run else trace.path
    lines = [f"trace {header}"]
    if not trace.complete:
        lines.append("(incomplete: the writer did not close the file; shown as far as written)")
    lines.append(f"{'sim_time':>10}  {'step':>5}  {'event':<9}  what")
    poses = []
    feedback = 0
    for event in trace.events:
        if event.kind == "pose":
            poses.append(event.data)
        if event.kind == "action_feedback":
            feedback += 1
        if event.kind in SUMMED_UP:
            continue
        time_text = f"{event.sim_time:9.3f}s" if event.sim_time is not None else f"{'-':>10}"
        label = LABELS.get(event.kind, event.kind)
        lines.append(f"{time_text}  {event.step:5d}  {label:<9}  {describe(event.data)}")
    if poses:
        length = sum(math.hypot(b["x"] - a["x"], b["y"] - a["y"]) for a, b in pairwise(poses))
        last = poses[-1]
        lines.append(f"robot: {len(poses)} poses, travelled {length:.2f} m, "
                     f"last at ({last['x']:.2f}, {last['y']:.2f})")
    if feedback:
        lines.append(f"action feedback: {feedback} messages (see --json)")
    return "\n".join(lines) + "\n"


def format_jsonl(trace: Trace) -> str:
    """The trace as JSON lines: the run header, then every event (ends with a newline)."""
    rows = [{"step": 0, "sim_time": None, "entity": "run", "kind": "run", **trace.run}]
    rows += [event.to_dict() for event in trace.events]
    return "".join(json.dumps(row, ensure_ascii=False, default=str) + "\n" for row in rows)
