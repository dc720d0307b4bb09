"""A ROS-free stand-in for a worker: plausible command summaries drawn from a profile's rates.

It lets the pipeline (generation, staging, aggregation, report, charts) run and
be tested without the simulator and the executor. It is not a model of the
robot: each task becomes a fixed list of skill calls, each attempt succeeds with
the profile's per-attempt rate, and with recovery on a call is retried up to the
attempts budget. Figures from it say nothing about the real system.
"""

from __future__ import annotations

import random
from dataclasses import dataclass
from typing import Any

from .jobs import CommandJob
from .records import CommandRecord, record_from_summary

#: Per-attempt success rates by executor skill (table 5-14's rows, as the simulator's profiles).
FAKE_RATES: dict[str, dict[str, float]] = {
    "ideal": {},
    "thesis_sim": {"navigate": 0.80, "find_objects": 0.83, "find_people": 0.79, "grasp": 0.88,
                   "release": 0.92, "listen": 0.95},
    "thesis_real": {"navigate": 0.75, "find_objects": 0.59, "find_people": 0.72, "grasp": 0.37,
                    "release": 0.42, "listen": 0.82},
}

#: The skill calls each action type makes in the fake (a rough decomposition).
FAKE_DECOMPOSITION: dict[str, tuple[str, ...]] = {
    "update_object_location": ("navigate",),
    "get_object": ("find_objects", "attend", "move_arm", "grasp"),
    "put_object_in_location": ("navigate", "release"),
    "find_person_in_room": ("navigate", "find_people", "navigate"),
    "handover_object": ("move_arm", "release"),
    "save_position": ("navigate",),
    "deliver_in_position": ("move_arm", "release"),
    "wait_for_user_instruction": ("say", "listen", "say"),
    "go_to_location": ("navigate",),
}

_RELEASE_MODE = {"handover_object": "handover", "deliver_in_position": "handover",
                 "put_object_in_location": "place"}


@dataclass
class FakeRunner:
    """Runs jobs by drawing outcomes; deterministic in (seed, job index, recovery)."""

    profile: str
    seed: int
    recovery: bool
    attempts_budget: int = 4
    worker: int = 0

    def run(self, job: CommandJob) -> CommandRecord:
        rng = random.Random(f"{self.seed}/{job.index}")
        rates = FAKE_RATES.get(self.profile, {})
        budget = self.attempts_budget if self.recovery else 1
        attempts: list[dict[str, Any]] = []
        outcomes: list[dict[str, Any]] = []
        holding = True
        for task in job.tasks:
            step, action = int(task["step"]), str(task["action_type"])
            reason = "OK"
            if action in ("handover_object", "deliver_in_position", "put_object_in_location") \
                    and not holding:
                outcomes.append({"step": step, "action_type": action, "outcome": "skipped",
                                 "reason": "NOT_HOLDING", "message": "nothing to hand over"})
                continue
            for skill in FAKE_DECOMPOSITION.get(action, ("navigate",)):
                ok = False
                for _ in range(budget):
                    ok = rng.random() < rates.get(skill, 1.0)
                    attempt = {"step": step, "skill": skill, "success": ok,
                               "reason": "OK" if ok else _failure_reason(skill)}
                    if skill == "release":
                        attempt["mode"] = _RELEASE_MODE.get(action, "place")
                    attempts.append(attempt)
                    if ok:
                        break
                if not ok:
                    reason = attempts[-1]["reason"]
                    break
            if action == "get_object":
                holding = reason == "OK"
            outcomes.append({"step": step, "action_type": action,
                             "outcome": "succeeded" if reason == "OK" else "failed",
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
    return {"navigate": "BLOCKED", "find_objects": "NOT_FOUND", "find_people": "NOT_FOUND",
            "grasp": "SLIPPED", "release": "OUT_OF_REACH", "listen": "NO_SPEECH"}.get(skill,
                                                                                    "INTERNAL")
