"""Figures of an evaluation run: table 5-14 per skill, task and command success, failure reasons.

Pure functions of ``CommandRecord`` lists, so the exact tables can be checked
from synthetic summaries without ROS.
"""

from __future__ import annotations

from collections import Counter
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

from world_model.thesis_rates import ROW_OF_SKILL

from ..outcomes import CommandOutcome, TaskOutcome
from .points import PointsSummary, summarise
from .records import Attempt, CommandRecord
from .thesis import SKILL_ROWS

#: Executor skill -> row of table 5-14. Skills not listed (look, attend, move_arm, say,
#: follow, guide, wait_for_door) have no row in the thesis's table and are not counted there.
SKILL_TO_ROW: Mapping[str, str] = ROW_OF_SKILL

#: Release modes that hand an object to a person: not "place_object" in the thesis's sense.
HANDOVER_MODES = frozenset({"handover", "person", "hand", "give"})


def row_of(attempt: Attempt) -> str | None:
    """The row of table 5-14 an attempt counts in, or None."""
    if attempt.skill == "release" and attempt.mode.lower() in HANDOVER_MODES:
        return None
    return SKILL_TO_ROW.get(attempt.skill)


@dataclass
class Tally:
    """Successes and failures of something counted."""

    success: int = 0
    failure: int = 0

    @property
    def total(self) -> int:
        return self.success + self.failure

    @property
    def rate(self) -> float | None:
        return self.success / self.total if self.total else None

    def add(self, ok: bool) -> None:
        if ok:
            self.success += 1
        else:
            self.failure += 1

    def to_dict(self) -> dict[str, Any]:
        return {"success": self.success, "failure": self.failure, "total": self.total,
                "rate": self.rate}


@dataclass
class RunMetrics:
    """All figures of one run (one recovery mode)."""

    recovery: bool
    commands: int = 0
    command_outcomes: Counter[str] = field(default_factory=Counter)
    #: Table 5-14 rows, in the thesis's order.
    skills: dict[str, Tally] = field(default_factory=lambda: {row: Tally() for row in SKILL_ROWS})
    #: Every skill the executor called, table row or not.
    all_skills: dict[str, Tally] = field(default_factory=dict)
    tasks: dict[str, Tally] = field(default_factory=dict)
    task_outcomes: Counter[str] = field(default_factory=Counter)
    #: Why commands failed (first failed task's reason, or the harness's).
    command_failure_reasons: Counter[str] = field(default_factory=Counter)
    #: Why tasks failed: "action_type: REASON".
    task_failure_reasons: Counter[str] = field(default_factory=Counter)
    #: Why skill attempts failed, by table row: "row: REASON".
    attempt_failure_reasons: Counter[str] = field(default_factory=Counter)
    #: Commands whose executor summary carried no attempts list (harness failures not counted).
    commands_without_attempts: int = 0
    #: Commands whose world could not be staged in full (the simulator's or our reason).
    staging_problems: int = 0
    #: Commands whose interpreted task list equals the generator's ground truth, of those known.
    interpreted_as_truth: Tally = field(default_factory=Tally)
    #: Commands solved as a referee counts them (`CommandRecord.solved`), and why the others not.
    solved: int = 0
    verdict_reasons: Counter[str] = field(default_factory=Counter)
    #: Commands the judge checked against the simulator's truth and the robot's words.
    judged: int = 0
    points: PointsSummary | None = None
    wall_s: float = 0.0
    sim_s: float = 0.0

    @property
    def command_success_rate(self) -> float | None:
        return self.command_outcomes[CommandOutcome.SUCCEEDED] / self.commands if self.commands else None

    @property
    def solved_rate(self) -> float | None:
        return self.solved / self.commands if self.commands else None

    @property
    def task_total(self) -> int:
        return sum(self.task_outcomes.values())

    @property
    def task_success_rate(self) -> float | None:
        total = self.task_total
        return self.task_outcomes[TaskOutcome.SUCCEEDED] / total if total else None

    def to_dict(self) -> dict[str, Any]:
        return {
            "recovery": "on" if self.recovery else "off",
            "commands": self.commands,
            "command_outcomes": dict(self.command_outcomes),
            "command_success_rate": self.command_success_rate,
            "task_outcomes": dict(self.task_outcomes),
            "task_success_rate": self.task_success_rate,
            "skills": {k: v.to_dict() for k, v in self.skills.items()},
            "all_skills": {k: v.to_dict() for k, v in sorted(self.all_skills.items())},
            "tasks": {k: v.to_dict() for k, v in sorted(self.tasks.items())},
            "command_failure_reasons": dict(self.command_failure_reasons.most_common()),
            "task_failure_reasons": dict(self.task_failure_reasons.most_common()),
            "attempt_failure_reasons": dict(self.attempt_failure_reasons.most_common()),
            "commands_without_attempts": self.commands_without_attempts,
            "staging_problems": self.staging_problems,
            "interpreted_as_truth": self.interpreted_as_truth.to_dict(),
            "solved": self.solved,
            "solved_rate": self.solved_rate,
            "judged": self.judged,
            "verdict_reasons": dict(self.verdict_reasons.most_common()),
            "points": self.points.to_dict() if self.points is not None else None,
            "wall_s": self.wall_s,
            "sim_s": self.sim_s,
        }


def aggregate(records: list[CommandRecord], recovery: bool) -> RunMetrics:
    """The figures of a run from its command records."""
    m = RunMetrics(recovery=recovery)
    for rec in records:
        m.commands += 1
        m.command_outcomes[rec.outcome] += 1
        m.wall_s += rec.wall_s
        m.sim_s += rec.sim_s
        if not rec.succeeded:
            m.command_failure_reasons[rec.reason] += 1
        m.solved += rec.solved
        m.judged += rec.judged is not None
        if not rec.solved:
            m.verdict_reasons[rec.verdict_reason] += 1
        for task in rec.outcomes:
            m.task_outcomes[task.outcome] += 1
            tally = m.tasks.setdefault(task.action_type, Tally())
            # skipped and cancelled tasks did not succeed: they count as failures of the task
            tally.add(task.outcome == TaskOutcome.SUCCEEDED)
            if task.outcome != TaskOutcome.SUCCEEDED:
                m.task_failure_reasons[f"{task.action_type}: {task.reason or task.outcome.upper()}"] += 1
        if rec.interpreted_as_truth is not None:
            m.interpreted_as_truth.add(rec.interpreted_as_truth)
        if rec.staging_problem:
            m.staging_problems += 1
        if rec.from_executor and not rec.has_attempts:
            m.commands_without_attempts += 1
        for attempt in rec.attempts:
            m.all_skills.setdefault(attempt.skill, Tally()).add(attempt.success)
            row = row_of(attempt)
            if row is None:
                continue
            m.skills[row].add(attempt.success)
            if not attempt.success:
                m.attempt_failure_reasons[f"{row}: {attempt.reason}"] += 1
    m.points = summarise(records)
    return m
