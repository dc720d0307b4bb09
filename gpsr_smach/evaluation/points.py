"""Points as the referees count them, from the 2026 GPSR score sheet (RoboCupAtHome/RuleBook,
scoresheets/GPSR.tex; the figures are in the header of ``data/gpsr2024/command_set.yaml``).

Per command: understanding it (earned only when the robot's confirmation comes from a task
list equal to the ground truth), showing a plan for it (the executor's plan explanation, of
that same task list), solving it (the judge's verdict). The operator gives three commands a
round, within the test's time limit: a command that ends after the limit (counted in
simulated seconds from the round's start) earns nothing. Interleaving the three commands
earns a bonus this executor does not claim yet (it runs one command after the other).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from .records import CommandRecord

UNDERSTANDING = 80
SHOWING_THE_PLAN = 100
SOLVING = 250
INTERLEAVING = 200
COMMANDS_PER_ROUND = 3
#: The test's time limit (7 minutes), in simulated seconds.
TIME_LIMIT_S = 420.0
COMMAND_MAX = UNDERSTANDING + SHOWING_THE_PLAN + SOLVING
ROUND_MAX = COMMANDS_PER_ROUND * COMMAND_MAX + INTERLEAVING


@dataclass(frozen=True)
class CommandPoints:
    """One command's points, part by part."""

    understood: int = 0
    plan: int = 0
    solved: int = 0

    @property
    def total(self) -> int:
        return self.understood + self.plan + self.solved


@dataclass(frozen=True)
class RoundPoints:
    """One round of three commands: each command's points (zero past the time limit), the
    interleaving bonus, and the simulated seconds the round took."""

    commands: tuple[CommandPoints, ...]
    interleaving: int
    sim_s: float
    #: commands that had earned points but ended past the time limit
    late: int = 0

    @property
    def total(self) -> int:
        return sum(c.total for c in self.commands) + self.interleaving


def command_points(rec: CommandRecord) -> CommandPoints:
    """What a command earned, before the round's time limit is applied."""
    understood = rec.interpreted_as_truth is True
    shown = understood and bool(rec.summary.get("explanation"))
    return CommandPoints(UNDERSTANDING if understood else 0, SHOWING_THE_PLAN if shown else 0,
                         SOLVING if rec.solved else 0)


def rounds(records: Sequence[CommandRecord]) -> list[RoundPoints]:
    """The records (in command order) three by three; the last round may be shorter."""
    ordered = sorted(records, key=lambda r: r.index)
    out: list[RoundPoints] = []
    for start in range(0, len(ordered), COMMANDS_PER_ROUND):
        elapsed, earned, late = 0.0, [], 0
        for rec in ordered[start:start + COMMANDS_PER_ROUND]:
            elapsed += rec.sim_s
            points = command_points(rec)
            in_time = elapsed <= TIME_LIMIT_S
            late += 0 if in_time or points == CommandPoints() else 1
            earned.append(points if in_time else CommandPoints())
        out.append(RoundPoints(tuple(earned), interleaving=0, sim_s=elapsed, late=late))
    return out


@dataclass(frozen=True)
class PointsSummary:
    """A run's points: per command and per round, on average, and of the most possible."""

    commands: int
    understood: int
    plan: int
    solved: int
    rounds: int
    total: int
    late: int

    @property
    def per_command(self) -> float:
        return self.total / self.commands if self.commands else 0.0

    @property
    def per_round(self) -> float:
        return self.total / self.rounds if self.rounds else 0.0

    @property
    def of_most(self) -> float:
        return self.total / (self.rounds * ROUND_MAX) if self.rounds else 0.0

    def to_dict(self) -> dict[str, float | int]:
        return {"commands": self.commands, "understanding": self.understood, "showing_the_plan": self.plan,
                "solving": self.solved, "rounds": self.rounds, "total": self.total,
                "per_command": round(self.per_command, 1), "per_round": round(self.per_round, 1),
                "of_most": round(self.of_most, 4), "late_commands": self.late}


def summarise(records: Sequence[CommandRecord]) -> PointsSummary:
    """The points of a run's records (a command past its round's time limit is ``late``)."""
    played = rounds(records)
    earned = [c for r in played for c in r.commands]
    return PointsSummary(commands=len(records), understood=sum(c.understood for c in earned),
                         plan=sum(c.plan for c in earned), solved=sum(c.solved for c in earned),
                         rounds=len(played), total=sum(r.total for r in played),
                         late=sum(r.late for r in played))
