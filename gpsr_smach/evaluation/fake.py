"""A ROS-free stand-in for a worker: plausible command summaries drawn from a profile's rates.

It lets the pipeline (generation, staging, aggregation, report, charts) run and
be tested without the simulator and the executor. It is not a model of the
robot: each task becomes a fixed list of skill calls (its record's ``evaluation``
in ``interpretation/actions/``; one naming a skill the robot does not have is skipped, as the
executor skips a task that requires it), each attempt succeeds with the profile's
per-attempt rate (table 5-14's, `world_model.thesis_rates`), and with recovery on
a call is retried up to the attempts budget. Figures from it say nothing about
the real system.
"""

from __future__ import annotations

import random
from dataclasses import dataclass, field
from typing import Any

from interpretation.actions import Catalogue, Evaluation, Role, default_catalogue
from world_model.reasons import Reason
from world_model.skills import DEFAULT_ATTEMPTS, SKILLS
from world_model.thesis_rates import PROFILES, per_attempt_rates

from .jobs import CommandJob
from .records import CommandRecord, record_from_summary, unmatched_record

#: The skill calls of a task whose action type has no record.
UNKNOWN_TASK_SKILLS: tuple[str, ...] = ("navigate",)


@dataclass
class FakeRunner:
    """Runs jobs by drawing outcomes; deterministic in (seed, job index, recovery)."""

    profile: str
    seed: int
    recovery: bool
    attempts_budget: int = DEFAULT_ATTEMPTS
    worker: int = 0
    #: Each task's skill calls come from its record's ``evaluation`` (a rough decomposition).
    catalogue: Catalogue = field(default_factory=default_catalogue)

    def run(self, job: CommandJob) -> CommandRecord:
        if job.unmatched:
            return unmatched_record(job.index, self.recovery, job.text, job.unmatched, self.worker)
        rng = random.Random(f"{self.seed}/{job.index}")
        rates = per_attempt_rates(self.profile) if self.profile in PROFILES else {}
        budget = self.attempts_budget if self.recovery else 1
        attempts: list[dict[str, Any]] = []
        outcomes: list[dict[str, Any]] = []
        holding = True
        for task in job.tasks:
            step, action = int(task["step"]), str(task["action_type"])
            known = self.catalogue.get(action)
            evaluation = known.evaluation if known is not None else Evaluation(UNKNOWN_TASK_SKILLS)
            reason: str = Reason.OK
            if known is not None and known.needs_holding and not holding:
                outcomes.append({"step": step, "action_type": action, "outcome": "skipped",
                                 "reason": Reason.NOT_HOLDING, "message": "nothing to hand over"})
                continue
            missing = [s for s in evaluation.skills if s not in SKILLS]
            if missing:
                lacking = missing[0].replace("_", " ")
                outcomes.append({"step": step, "action_type": action, "outcome": "skipped",
                                 "reason": Reason.INVALID_GOAL, "message": f"I have no skill to {lacking}"})
                continue
            for skill in evaluation.skills:
                ok = False
                for _ in range(budget):
                    ok = rng.random() < rates.get(skill, 1.0)
                    attempt = {"step": step, "skill": skill, "success": ok,
                               "reason": Reason.OK if ok else _failure_reason(skill)}
                    if skill == "release":
                        attempt["mode"] = evaluation.release
                    attempts.append(attempt)
                    if ok:
                        break
                if not ok:
                    reason = attempts[-1]["reason"]
                    break
            if self.catalogue.has_role(action, Role.TAKE_OBJECT):
                holding = reason == Reason.OK
            outcomes.append({"step": step, "action_type": action,
                             "outcome": "succeeded" if reason == Reason.OK else "failed",
                             "reason": reason, "message": ""})
        outcome = "succeeded" if all(o["outcome"] == "succeeded" for o in outcomes) else "failed"
        summary = {"text": job.text, "tasks": job.tasks, "outcomes": outcomes,
                   "outcome": outcome, "attempts": attempts}
        record = record_from_summary(job.index, self.recovery, summary,
                                     wall_s=0.001, sim_s=10.0 * len(attempts), worker=self.worker)
        record.truth_tasks = job.tasks
        return record

    def close(self) -> None:
        """Nothing to stop."""


def _failure_reason(skill: str) -> str:
    return {"navigate": Reason.BLOCKED, "find_objects": Reason.NOT_FOUND, "find_people": Reason.NOT_FOUND,
            "grasp": Reason.SLIPPED, "release": Reason.OUT_OF_REACH, "listen": Reason.NO_SPEECH}.get(
                skill, Reason.INTERNAL)
