"""The thesis's table 5-14 (per-skill attempt outcomes in its simulator and on Justina).

Kept as package data so an evaluation report can put our figures next to the
thesis's without reaching outside the installed package.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import yaml

TABLE_PATH = Path(__file__).with_name("thesis_table_5_14.yaml")

#: The rows of table 5-14, in the thesis's order.
SKILL_ROWS: tuple[str, ...] = (
    "navigation", "object_recognition", "face_recognition",
    "grasp_object", "place_object", "speech_recognition",
)


@dataclass(frozen=True)
class ThesisRow:
    """One row of table 5-14: attempt successes and failures, simulator and real robot."""

    skill: str
    sim_success: int
    sim_failure: int
    real_success: int
    real_failure: int
    ratio: float

    @property
    def sim_rate(self) -> float:
        return self.sim_success / (self.sim_success + self.sim_failure)

    @property
    def real_rate(self) -> float:
        return self.real_success / (self.real_success + self.real_failure)


def load_thesis_table(path: Path = TABLE_PATH) -> dict[str, ThesisRow]:
    """Table 5-14 by skill row name, in the thesis's order."""
    with open(path, encoding="utf-8") as fh:
        data = yaml.safe_load(fh)
    return {
        skill: ThesisRow(
            skill=skill,
            sim_success=int(data[skill]["sim_success"]),
            sim_failure=int(data[skill]["sim_failure"]),
            real_success=int(data[skill]["real_success"]),
            real_failure=int(data[skill]["real_failure"]),
            ratio=float(data[skill]["ratio"]),
        )
        for skill in SKILL_ROWS
    }
