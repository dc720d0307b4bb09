"""Writes every output file of an evaluation into its folder.

- ``commands.csv``   one row per command (and recovery mode): the summary flattened, timings
- ``skills.csv``     table 5-14's layout, ours next to the thesis's
- ``metrics.json``   every figure, per recovery mode
- ``summaries.jsonl`` the command summaries as the executor returned them
- ``report.md``      the markdown report; ``skills.png``, ``recovery.png`` its charts
"""

from __future__ import annotations

import json
from pathlib import Path

from .charts import write_charts
from .csv_out import write_commands_csv, write_skills_csv
from .report import render_report
from .result import EvaluationResult
from .thesis import load_thesis_table

OUTPUT_FILES = ("commands.csv", "skills.csv", "metrics.json", "summaries.jsonl", "report.md",
                "skills.png", "recovery.png")


def write_outputs(result: EvaluationResult, folder: Path) -> list[Path]:
    """All outputs; the paths written."""
    folder.mkdir(parents=True, exist_ok=True)
    thesis = load_thesis_table()
    write_commands_csv(folder / "commands.csv", result.records)
    write_skills_csv(folder / "skills.csv", [m.metrics for m in result.modes], thesis)
    figures = {
        "command_line": result.config.command_line(),
        "config": {k: str(v) for k, v in vars(result.config).items()},
        "modes": [dict(m.metrics.to_dict(), mode_wall_s=m.wall_s) for m in result.modes],
    }
    (folder / "metrics.json").write_text(json.dumps(figures, indent=2) + "\n", encoding="utf-8")
    with open(folder / "summaries.jsonl", "w", encoding="utf-8") as fh:
        for rec in sorted(result.records, key=lambda r: (not r.recovery, r.index)):
            fh.write(json.dumps({"index": rec.index, "recovery": rec.recovery,
                                 "wall_s": rec.wall_s, "sim_s": rec.sim_s,
                                 "summary": rec.summary}) + "\n")
    charts = write_charts(result, thesis, folder)
    (folder / "report.md").write_text(render_report(result, thesis, charts), encoding="utf-8")
    return [folder / name for name in OUTPUT_FILES]
