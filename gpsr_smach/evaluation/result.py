"""The result of an evaluation: its settings, the records and figures of each recovery mode."""

from __future__ import annotations

from dataclasses import dataclass, field

from .config import EvaluationConfig
from .metrics import RunMetrics, aggregate
from .records import CommandRecord


@dataclass
class ModeResult:
    """One recovery mode's commands, their figures, and the wall time the mode took."""

    recovery: bool
    records: list[CommandRecord]
    wall_s: float
    metrics: RunMetrics = field(init=False)

    def __post_init__(self) -> None:
        self.records = sorted(self.records, key=lambda r: r.index)
        self.metrics = aggregate(self.records, self.recovery)

    @property
    def label(self) -> str:
        return "recovery on" if self.recovery else "recovery off"


@dataclass
class EvaluationResult:
    """Everything the output writers need."""

    config: EvaluationConfig
    modes: list[ModeResult]

    @property
    def records(self) -> list[CommandRecord]:
        return [r for m in self.modes for r in m.records]

    def mode(self, recovery: bool) -> ModeResult | None:
        return next((m for m in self.modes if m.recovery == recovery), None)
