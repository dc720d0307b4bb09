"""Reading a trace back: every event of a ``.rrd`` file, in recording order.

Uses rerun's own reader (`rerun.chunk.RrdReader`) and iterates chunks (not a
dataframe view, which would merge events logged at the same index). Each
event comes back as the JSON object the recorder wrote, with its step, sim
time and entity path.
"""

from __future__ import annotations

import json
import warnings
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import pyarrow as pa
from rerun.chunk import RrdReader

from gpsr_smach.tracing import entity_paths as ep


class TraceReadError(ValueError):
    """The file is not a readable rerun recording."""


@dataclass(frozen=True)
class TraceEvent:
    """One recorded event: when (step, sim time), where (entity path) and what (its JSON object)."""

    step: int
    sim_time: float | None
    entity: str
    data: dict[str, Any]

    @property
    def kind(self) -> str:
        return str(self.data.get("kind", ""))

    def to_dict(self) -> dict[str, Any]:
        """The event as one flat JSON object (the ``--json`` line)."""
        return {"step": self.step, "sim_time": self.sim_time, "entity": self.entity, **self.data}


@dataclass(frozen=True)
class Trace:
    """A whole recording: its run header, its events in step order, and every entity path in it.

    `complete` is False when the file has no footer: its writer did not close it (it was
    killed, or is still writing); what it wrote so far is still read."""

    path: str
    run: dict[str, Any]
    events: tuple[TraceEvent, ...]
    entity_paths: frozenset[str] = field(default_factory=frozenset)
    complete: bool = True

    def of_kind(self, *kinds: str) -> list[TraceEvent]:
        return [e for e in self.events if e.kind in kinds]


def _column(batch: pa.RecordBatch, name: str) -> list[Any] | None:
    if name not in batch.schema.names:
        return None
    column = batch.column(name)
    if pa.types.is_duration(column.type) or pa.types.is_timestamp(column.type):
        column = column.cast(pa.int64())
    return column.to_pylist()


def read_trace(path: str | Path) -> Trace:
    """All events of the trace at `path`; raises `TraceReadError` when it cannot be read."""
    try:
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            store = RrdReader(str(path)).stream().collect()
        chunks = list(store.stream())
        complete = not any("no footer" in str(w.message) for w in caught)
    except Exception as exc:
        raise TraceReadError(f"{path}: not a readable rerun recording: {exc}") from exc
    events: list[TraceEvent] = []
    paths: set[str] = set()
    run: dict[str, Any] = {}
    for chunk in chunks:
        entity = ep.normalize(str(chunk.entity_path))
        paths.add(entity)
        batch = chunk.to_record_batch()
        payloads = _column(batch, ep.EVENT_COMPONENT)
        if payloads is None:
            continue
        steps = _column(batch, ep.STEP) or [0] * len(payloads)
        times = _column(batch, ep.SIM_TIME)
        for i, cell in enumerate(payloads):
            if not cell:
                continue
            data = json.loads(cell[0])
            if data.get("kind") == "run":
                run = data
                continue
            sim_time = None if times is None or times[i] is None else times[i] / 1e9
            events.append(TraceEvent(int(steps[i] or 0), sim_time, entity, data))
    events.sort(key=lambda e: e.step)
    return Trace(str(path), run, tuple(events), frozenset(paths), complete)
