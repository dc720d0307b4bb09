"""Writes every output file of an evaluation into its folder.

- ``commands.csv``   one row per command (and recovery mode): the summary flattened, timings
- ``skills.csv``     table 5-14's layout, ours next to the thesis's
- ``metrics.json``   every figure, per recovery mode
- ``summaries.jsonl`` the command summaries as the executor returned them
- ``report.md``      the markdown report; ``skills.png``, ``recovery.png`` its charts

A sweep across arenas (``--arenas``) writes those into a folder per arena and, at the top,
``report.md`` (a row per arena, the mean and the worst), ``arenas.csv`` and ``metrics.json``.
"""

from __future__ import annotations

import csv
import json
from pathlib import Path
from typing import Any

from .charts import write_charts
from .csv_out import write_commands_csv, write_skills_csv
from .report import SweepResult, render_report, render_sweep_report
from .result import EvaluationResult
from .thesis import load_thesis_table

OUTPUT_FILES = ("commands.csv", "skills.csv", "metrics.json", "summaries.jsonl", "report.md",
                "skills.png", "recovery.png")
SWEEP_FILES = ("arenas.csv", "metrics.json", "report.md")
ARENA_COLUMNS = ("arena", "label", "file", "rooms", "furniture", "people", "recovery", "commands",
                 "succeeded", "command_success", "task_success", "wall_s", "sim_s")


def write_outputs(result: EvaluationResult, folder: Path) -> list[Path]:
    """All outputs; the paths written."""
    folder.mkdir(parents=True, exist_ok=True)
    thesis = load_thesis_table()
    write_commands_csv(folder / "commands.csv", result.records)
    write_skills_csv(folder / "skills.csv", [m.metrics for m in result.modes], thesis)
    figures = {
        "command_line": result.config.command_line(),
        "config": _config(result.config),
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


def _config(config: Any) -> dict[str, str]:
    """The settings as text (``arenas`` only for a sweep, so a single run's file is as before)."""
    return {k: str(v) for k, v in vars(config).items() if k != "arenas" or v}


def _rate(rate: float | None) -> str:
    return "" if rate is None else f"{rate:.4f}"


def write_sweep_outputs(sweep: SweepResult, folder: Path) -> list[Path]:
    """The sweep's own files (each arena's are written by the run); the paths written."""
    folder.mkdir(parents=True, exist_ok=True)
    rows: list[dict[str, Any]] = []
    for run in sweep.runs:
        for recovery in sweep.config.recovery_modes:
            m = run.metrics(recovery)
            mode = run.result.mode(recovery) if run.result is not None else None
            rows.append({
                "arena": run.arena, "label": run.label, "file": run.file, "rooms": run.rooms,
                "furniture": run.furniture, "people": run.people, "recovery": "on" if recovery else "off",
                "commands": m.commands if m else 0, "succeeded": m.command_outcomes["succeeded"] if m else 0,
                "command_success": _rate(m.command_success_rate if m else None),
                "task_success": _rate(m.task_success_rate if m else None),
                "wall_s": f"{mode.wall_s:.3f}" if mode else "", "sim_s": f"{m.sim_s:.3f}" if m else "",
            })
    with open(folder / "arenas.csv", "w", newline="", encoding="utf-8") as fh:
        writer = csv.DictWriter(fh, fieldnames=ARENA_COLUMNS)
        writer.writeheader()
        writer.writerows(rows)
    across = {}
    for recovery in sweep.config.recovery_modes:
        figures: dict[str, Any] = {}
        for what in ("command", "task"):
            worst = sweep.worst(recovery, what)
            figures[f"{what}_success_mean"] = sweep.mean(recovery, what)
            figures[f"{what}_success_worst"] = worst[1] if worst else None
            figures[f"{what}_success_worst_arena"] = worst[0].arena if worst else None
        across["on" if recovery else "off"] = figures
    figures_json = {"command_line": sweep.config.command_line(), "config": _config(sweep.config),
                    "arenas": rows, "across_arenas": across}
    (folder / "metrics.json").write_text(json.dumps(figures_json, indent=2) + "\n", encoding="utf-8")
    (folder / "report.md").write_text(render_sweep_report(sweep), encoding="utf-8")
    return [folder / name for name in SWEEP_FILES]
