"""What one run of a plan keeps beside its machine: per-task records and failures.

Leaf states report through callbacks (`TaskRun.note`), the compiler's announcement states
read the failure back, and the executor turns the records into the command summary.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

from gpsr_smach.outcomes import TaskOutcome
from gpsr_smach.protocols import TaskProtocol
from states.action_state import PREEMPTED, SUCCEEDED, ActionRecord

# Task outcomes (the command summary's words) by their older names.
TASK_SUCCEEDED = TaskOutcome.SUCCEEDED
TASK_FAILED = TaskOutcome.FAILED
TASK_SKIPPED = TaskOutcome.SKIPPED
TASK_CANCELLED = TaskOutcome.CANCELLED


@dataclass
class Failure:
    """Why a subtask failed: the state's label, a reason code and the skill's message."""

    label: str
    reason: str
    message: str
    outcome: str = "aborted"


@dataclass
class TaskRun:
    """One task's run: its label, the phrase of each subtask state, its failure and outcome."""

    task: TaskProtocol
    label: str
    phrases: dict[str, str] = field(default_factory=dict)
    aliases: dict[str, str] = field(default_factory=dict)  # inner state label -> subtask label
    failure: Failure | None = None
    outcome: str = ""
    reason: str = ""
    message: str = ""
    records: list[ActionRecord] = field(default_factory=list)

    @property
    def step(self) -> int:
        return int(self.task.step)

    @property
    def action_type(self) -> str:
        return str(self.task.action_type)

    def note(self, record: ActionRecord) -> None:
        """A leaf state's callback: keep its record, and the failure if it failed."""
        self.records.append(record)
        if record.outcome not in (SUCCEEDED, PREEMPTED):
            label = self.aliases.get(record.label, record.label)
            self.failure = Failure(label, record.reason, record.message, record.outcome)

    def fail(self, label: str, reason: str, message: str) -> None:
        self.failure = Failure(self.aliases.get(label, label), reason, message)

    def reset(self) -> None:
        self.failure, self.outcome, self.reason, self.message = None, "", "", ""
        self.records.clear()

    def to_dict(self) -> dict[str, Any]:
        return {"step": self.step, "action_type": self.action_type, "outcome": self.outcome or TASK_CANCELLED,
                "reason": self.reason, "message": self.message}


class PlanContext:
    """The records of one plan run, one `TaskRun` per step. What the tasks hand each other
    (the person found, the words heard) is not here: it is the plan machine's userdata."""

    def __init__(self, tasks: Sequence[TaskProtocol]) -> None:
        self.tasks = list(tasks)
        self.runs: dict[int, TaskRun] = {}

    def reset(self) -> None:
        for run in self.runs.values():
            run.reset()
