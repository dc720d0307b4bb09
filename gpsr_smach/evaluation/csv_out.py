"""CSV files of an evaluation: one row per command, and table 5-14's layout per skill."""

from __future__ import annotations

import csv
import json
from pathlib import Path

from ..outcomes import TaskOutcome
from .metrics import RunMetrics
from .points import command_points
from .records import CommandRecord
from .thesis import SKILL_ROWS, ThesisRow

COMMAND_COLUMNS = (
    "index", "recovery", "worker", "text", "outcome", "reason", "message", "n_tasks",
    "tasks", "task_outcomes", "n_attempts", "n_failed_attempts", "attempts",
    "wall_s", "sim_s", "stage_wall_s", "staging_problem", "as_truth",
    "solved", "verdict", "judged", "points", "tasks_json", "truth_tasks_json", "outcomes_json",
)


def command_row(rec: CommandRecord) -> dict[str, object]:
    """The command summary flattened: readable columns plus the JSON of tasks and outcomes."""
    return {
        "index": rec.index,
        "recovery": "on" if rec.recovery else "off",
        "worker": rec.worker,
        "text": rec.text,
        "outcome": rec.outcome,
        "reason": rec.reason,
        "message": rec.message,
        "n_tasks": len(rec.tasks),
        "tasks": "; ".join(
            f"{t.get('step')}:{t.get('action_type')}({','.join(map(str, t.get('params', [])))})"
            for t in rec.tasks),
        "task_outcomes": "; ".join(
            f"{o.step}:{o.action_type}:{o.outcome}" + (f":{o.reason}" if o.outcome != TaskOutcome.SUCCEEDED
                                                       else "")
            for o in rec.outcomes),
        "n_attempts": len(rec.attempts),
        "n_failed_attempts": sum(1 for a in rec.attempts if not a.success),
        "attempts": " ".join(f"{a.step}:{a.skill}:{'ok' if a.success else a.reason}"
                             for a in rec.attempts),
        "wall_s": f"{rec.wall_s:.3f}",
        "sim_s": f"{rec.sim_s:.3f}",
        "stage_wall_s": f"{rec.stage_wall_s:.3f}",
        "staging_problem": rec.staging_problem,
        "as_truth": {None: "", True: "yes", False: "no"}[rec.interpreted_as_truth],
        "solved": "yes" if rec.solved else "no",
        "verdict": rec.verdict_reason,
        "judged": "" if rec.judged is None else "; ".join(rec.judged) or "ok",
        "points": command_points(rec).total,
        "tasks_json": json.dumps(rec.tasks),
        "truth_tasks_json": json.dumps(rec.truth_tasks),
        "outcomes_json": json.dumps(rec.summary.get("outcomes", [])),
    }


def write_commands_csv(path: Path, records: list[CommandRecord]) -> None:
    with open(path, "w", newline="", encoding="utf-8") as fh:
        writer = csv.DictWriter(fh, fieldnames=COMMAND_COLUMNS)
        writer.writeheader()
        for rec in sorted(records, key=lambda r: (not r.recovery, r.index)):
            writer.writerow(command_row(rec))


def write_skills_csv(path: Path, runs: list[RunMetrics], thesis: dict[str, ThesisRow]) -> None:
    """Table 5-14's rows: our attempt successes/failures per run, then the thesis's columns."""
    header = ["skill"]
    for run in runs:
        tag = "recovery_on" if run.recovery else "recovery_off"
        header += [f"{tag}_success", f"{tag}_failure", f"{tag}_rate"]
    header += ["thesis_sim_success", "thesis_sim_failure", "thesis_real_success",
               "thesis_real_failure", "thesis_ratio"]
    with open(path, "w", newline="", encoding="utf-8") as fh:
        writer = csv.writer(fh)
        writer.writerow(header)
        for skill in SKILL_ROWS:
            row: list[object] = [skill]
            for run in runs:
                t = run.skills[skill]
                row += [t.success, t.failure, "" if t.rate is None else f"{t.rate:.3f}"]
            th = thesis[skill]
            row += [th.sim_success, th.sim_failure, th.real_success, th.real_failure, th.ratio]
            writer.writerow(row)
