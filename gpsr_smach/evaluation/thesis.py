"""The thesis's table 5-14 (per-skill attempt outcomes in its simulator and on Justina),
as the evaluation's reports read it.

The table itself is `world_model.thesis_rates`'s (package data of the bottom package, the
one source the simulator's fault profiles and the fake runner read too).
"""

from __future__ import annotations

from pathlib import Path

from world_model.thesis_rates import SKILL_ROWS, TABLE_PATH, ThesisRow, load_table

__all__ = ["SKILL_ROWS", "TABLE_PATH", "ThesisRow", "load_thesis_table"]


def load_thesis_table(path: Path = TABLE_PATH) -> dict[str, ThesisRow]:
    """Table 5-14 by skill row name, in the thesis's order."""
    return load_table(path)
