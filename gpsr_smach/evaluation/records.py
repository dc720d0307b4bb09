"""What the evaluation keeps of one command run: the command summary plus timings.

A ``CommandRecord`` is built from the executor's command summary (the
contract of DESIGN.md, with the extra ``attempts`` list of skill attempts), or,
when the run itself broke (a node died, the wall-clock cap hit), from the
reason the harness saw. Everything downstream (metrics, CSV, report) reads
only these records, so it can be tested from synthetic summaries.
"""

from __future__ import annotations

import enum
import json
from dataclasses import dataclass, field
from typing import Any

from world_model.reasons import Reason

from ..outcomes import CommandOutcome, TaskOutcome

#: Command outcomes of the command summary contract.
COMMAND_OUTCOMES = tuple(CommandOutcome)

#: Task outcomes of the command summary contract.
TASK_OUTCOMES = tuple(TaskOutcome)


class Judged(enum.StrEnum):
    """Why the evaluation counts a command as not solved although the executor may say
    otherwise (beside the task reasons of `world_model.reasons.Reason`)."""

    #: the line matched no structure of the command set: nothing to stage or judge against
    NO_TRUTH = "NO_TRUTH"
    #: the executor's task list differs from the truth: the command was not understood
    MISREAD = "MISREAD"
    #: the executor reported success, but the simulator's truth or its words say otherwise
    NOT_DONE = "NOT_DONE"


@dataclass(frozen=True)
class Attempt:
    """One attempt of one skill call, as the executor's summary lists it."""

    step: int
    skill: str
    success: bool
    reason: str
    #: What a release did ("place" or "handover") when the executor says; "" when it does not.
    mode: str = ""

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> Attempt:
        success = bool(data.get("success", False))
        return cls(
            step=int(data.get("step", 0) or 0),
            skill=str(data.get("skill", "")),
            success=success,
            reason=str(data.get("reason") or (Reason.OK if success else Reason.INTERNAL)),
            mode=str(data.get("mode") or data.get("target_kind") or ""),
        )


@dataclass(frozen=True)
class TaskResult:
    """The outcome of one task of a command."""

    step: int
    action_type: str
    outcome: str
    reason: str
    message: str = ""

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> TaskResult:
        return cls(
            step=int(data.get("step", 0) or 0),
            action_type=str(data.get("action_type", "")),
            outcome=str(data.get("outcome", TaskOutcome.FAILED)),
            reason=str(data.get("reason") or ""),
            message=str(data.get("message") or ""),
        )


@dataclass
class CommandRecord:
    """One command of an evaluation run, with its outcome and how long it took."""

    index: int
    recovery: bool
    text: str
    outcome: str
    #: Why the command did not succeed: the first failed task's reason, the harness's
    #: reason (INTERNAL, TIMEOUT), or "OK" when it succeeded.
    reason: str
    message: str = ""
    tasks: list[dict[str, Any]] = field(default_factory=list)
    outcomes: list[TaskResult] = field(default_factory=list)
    attempts: list[Attempt] = field(default_factory=list)
    #: Whether the summary carried an ``attempts`` list (False: skill figures are unknown).
    has_attempts: bool = False
    #: Whether the executor returned a summary (False: the harness recorded why it did not).
    from_executor: bool = True
    wall_s: float = 0.0
    sim_s: float = 0.0
    stage_wall_s: float = 0.0
    worker: int = 0
    #: What the simulator could not stage for this command ("" when all of it was staged).
    staging_problem: str = ""
    #: The generator's ground-truth task list (empty when unknown).
    truth_tasks: list[dict[str, Any]] = field(default_factory=list)
    summary: dict[str, Any] = field(default_factory=dict)
    #: What the judge found wrong against the simulator's truth and the robot's words (None:
    #: not judged, e.g. the run broke or the line had no truth).
    judged: tuple[str, ...] | None = None

    @property
    def succeeded(self) -> bool:
        """The executor reported success."""
        return self.outcome == CommandOutcome.SUCCEEDED

    @property
    def solved(self) -> bool:
        """Solved as a referee counts it: reported success, the task list the truth's (when it
        is known) and nothing the judge found wrong."""
        return (self.succeeded and self.interpreted_as_truth is not False and not self.judged
                and self.reason != Judged.NO_TRUTH)

    @property
    def verdict_reason(self) -> str:
        """Why the command is not solved ("OK" when it is)."""
        if self.solved:
            return Reason.OK
        if self.succeeded and self.interpreted_as_truth is False:
            return Judged.MISREAD
        if self.succeeded and self.judged:
            return Judged.NOT_DONE
        return self.reason

    @property
    def interpreted_as_truth(self) -> bool | None:
        """Whether the executor's task list is the ground truth's (None when either is unknown)."""
        if not self.truth_tasks or self.outcome == CommandOutcome.FAILED and not self.tasks:
            return None
        return _task_keys(self.tasks) == _task_keys(self.truth_tasks)


def _task_keys(tasks: list[dict[str, Any]]) -> list[tuple[str, tuple[str, ...]]]:
    return [(str(t.get("action_type")), tuple(map(str, t.get("params", [])))) for t in tasks]


def first_failure_reason(outcomes: list[TaskResult]) -> str:
    """The reason of the first task that did not succeed, or "" if all did."""
    for task in outcomes:
        if task.outcome != TaskOutcome.SUCCEEDED:
            return task.reason or task.outcome.upper()
    return ""


def record_from_summary(index: int, recovery: bool, summary: dict[str, Any], *,
                        wall_s: float = 0.0, sim_s: float = 0.0, stage_wall_s: float = 0.0,
                        worker: int = 0) -> CommandRecord:
    """A record from a command summary (the executor's ``summary_json``, parsed)."""
    outcomes = [TaskResult.from_dict(o) for o in summary.get("outcomes") or []]
    raw_attempts = summary.get("attempts")
    attempts = [Attempt.from_dict(a) for a in raw_attempts or []]
    outcome = str(summary.get("outcome", CommandOutcome.FAILED))
    reason: str
    if outcome == CommandOutcome.SUCCEEDED:
        reason = Reason.OK
    elif outcome == CommandOutcome.NOT_UNDERSTOOD:
        reason = Reason.NOT_UNDERSTOOD
    else:
        reason = first_failure_reason(outcomes) or str(summary.get("reason") or outcome.upper())
    return CommandRecord(
        index=index,
        recovery=recovery,
        text=str(summary.get("text", "")),
        outcome=outcome,
        reason=reason,
        message=str(summary.get("message") or ""),
        tasks=list(summary.get("tasks") or []),
        outcomes=outcomes,
        attempts=attempts,
        has_attempts=isinstance(raw_attempts, list),
        wall_s=wall_s,
        sim_s=sim_s,
        stage_wall_s=stage_wall_s,
        worker=worker,
        summary=summary,
    )


def broken_record(index: int, recovery: bool, text: str, tasks: list[dict[str, Any]],
                  reason: str, message: str, *, wall_s: float = 0.0, worker: int = 0
                  ) -> CommandRecord:
    """A record of a command the harness could not run to its end (node died, cap hit);
    ``tasks`` are the ground truth's (what the executor made of the text is unknown)."""
    summary = {"text": text, "tasks": [], "outcomes": [], "outcome": CommandOutcome.FAILED,
               "reason": reason, "message": message}
    return CommandRecord(index=index, recovery=recovery, text=text, outcome=CommandOutcome.FAILED,
                         reason=reason, message=message, tasks=[], truth_tasks=list(tasks),
                         from_executor=False,
                         wall_s=wall_s, worker=worker, summary=summary)


def unmatched_record(index: int, recovery: bool, text: str, why: str, worker: int = 0) -> CommandRecord:
    """A record of a commands-file line no structure reads: not staged, not run, failed."""
    return broken_record(index, recovery, text, [], Judged.NO_TRUTH,
                         f"no structure of the command set reads this line: {why}", worker=worker)


def parse_summary_json(text: str) -> dict[str, Any] | None:
    """The summary from ``summary_json``, or None when it is empty or not a JSON object."""
    if not text:
        return None
    try:
        data = json.loads(text)
    except ValueError:
        return None
    return data if isinstance(data, dict) else None
