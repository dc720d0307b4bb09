"""The markdown report of an evaluation: table 5-14 side by side, success rates, failure reasons;
and the report of a sweep across arenas (``--arenas``): a row per arena, the mean and the worst."""

from __future__ import annotations

from collections import Counter
from dataclasses import dataclass, field

from .config import EvaluationConfig, random_seed
from .metrics import SKILL_TO_ROW, RunMetrics, Tally
from .points import (
    COMMANDS_PER_ROUND,
    INTERLEAVING,
    SHOWING_THE_PLAN,
    SOLVING,
    TIME_LIMIT_S,
    UNDERSTANDING,
)
from .result import EvaluationResult
from .thesis import SKILL_ROWS, ThesisRow


def _pct(rate: float | None) -> str:
    return "–" if rate is None else f"{100 * rate:.0f} %"


def _tally(t: Tally) -> str:
    return f"{t.success} / {t.failure} ({_pct(t.rate)})" if t.total else "0 / 0"


def _reasons(counter: Counter[str], limit: int = 12) -> list[str]:
    if not counter:
        return ["(none)", ""]
    lines = ["| reason | count |", "|---|---:|"]
    lines += [f"| {reason} | {count} |" for reason, count in counter.most_common(limit)]
    return lines + [""]


def skill_table(runs: list[RunMetrics], thesis: dict[str, ThesisRow]) -> list[str]:
    """Table 5-14's layout: attempt successes / failures (rate) per skill."""
    head = "| skill | " + " | ".join(
        f"ours, recovery {'on' if r.recovery else 'off'}" for r in runs
    ) + " | thesis simulator | thesis real robot |"
    lines = [head, "|---|" + "---:|" * (len(runs) + 2)]
    for skill in SKILL_ROWS:
        th = thesis[skill]
        cells = [_tally(r.skills[skill]) for r in runs]
        cells.append(f"{th.sim_success} / {th.sim_failure} ({_pct(th.sim_rate)})")
        cells.append(f"{th.real_success} / {th.real_failure} ({_pct(th.real_rate)})")
        lines.append(f"| {skill} | " + " | ".join(cells) + " |")
    # the skills the thesis's table has no row for (the 2024 set's counting, learning faces,
    # guiding; looking, speaking), beside it
    for skill in sorted({s for r in runs for s in r.all_skills if s not in SKILL_TO_ROW}):
        cells = [_tally(r.all_skills.get(skill, Tally())) for r in runs] + ["–", "–"]
        lines.append(f"| {skill} (no row in the thesis) | " + " | ".join(cells) + " |")
    return lines + [""]


def command_table(result: EvaluationResult) -> list[str]:
    lines = ["| recovery | commands | succeeded | failed | not understood | cancelled | "
             "reported success | solved (judged) | task success | wall time | sim time |",
             "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|"]
    for mode in result.modes:
        m = mode.metrics
        o = m.command_outcomes
        lines.append(
            f"| {'on' if m.recovery else 'off'} | {m.commands} | {o['succeeded']} | {o['failed']} | "
            f"{o['not_understood']} | {o['cancelled']} | {_pct(m.command_success_rate)} | "
            f"{_pct(m.solved_rate)} | {_pct(m.task_success_rate)} | {mode.wall_s:.0f} s | {m.sim_s:.0f} s |")
    lines += ["", "Reported success is the executor's word; solved is the referee's: the task list "
              "equal to the truth, and the simulator's truth and the robot's words showing every "
              "task done (`judge.py`; a line of a commands file no structure reads is not solved).", ""]
    return lines


def points_table(runs: list[RunMetrics]) -> list[str]:
    """The 2026 score sheet's figures (`points.py`)."""
    lines = ["| recovery | understanding | showing the plan | solving | interleaving | total | "
             "per command | per round of 3 | of the most possible | late |",
             "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|"]
    for r in runs:
        p = r.points
        if p is None:
            continue
        lines.append(f"| {'on' if r.recovery else 'off'} | {p.understood} | {p.plan} | {p.solved} | 0 | "
                     f"{p.total} | {p.per_command:.0f} | {p.per_round:.0f} | {_pct(p.of_most)} | {p.late} |")
    return lines + ["", f"Per command {UNDERSTANDING} for understanding (the confirmation from a task list "
                        f"equal to the truth), {SHOWING_THE_PLAN} for showing its plan, {SOLVING} for "
                        f"solving it; rounds of {COMMANDS_PER_ROUND} commands within "
                        f"{TIME_LIMIT_S / 60:.0f} simulated minutes (a command ending later earns "
                        f"nothing: late); the {INTERLEAVING} for interleaving a round's commands is "
                        "not claimed (they run one after the other).", ""]


def task_table(runs: list[RunMetrics]) -> list[str]:
    actions = sorted({a for r in runs for a in r.tasks})
    head = "| action type | " + " | ".join(
        f"recovery {'on' if r.recovery else 'off'}: ok / not ok (rate)" for r in runs) + " |"
    lines = [head, "|---|" + "---:|" * len(runs)]
    for action in actions:
        cells = [_tally(r.tasks.get(action, Tally())) for r in runs]
        lines.append(f"| {action} | " + " | ".join(cells) + " |")
    return lines + [""]


def render_report(result: EvaluationResult, thesis: dict[str, ThesisRow],
                  charts: list[str] | None = None) -> str:
    """The whole report as markdown text."""
    cfg = result.config
    runs = [m.metrics for m in result.modes]
    source = (f"{cfg.commands} commands of `{cfg.commands_file}` (each line's truth from the "
              f"`{cfg.grammar}` reader)" if cfg.commands_file else
              f"{cfg.commands} commands of the `{cfg.grammar}` grammar")
    lines = [
        "# GPSR evaluation: table 5-14 in simulation", "",
        f"Command: `{cfg.command_line()}`", "",
        f"{source} on arena `{cfg.arena}`, "
        f"fault profile `{cfg.profile}`, seed {cfg.seed}, {cfg.workers} worker(s), "
        f"runner `{cfg.runner}`, attempts budget {cfg.attempts}.", "",
    ]
    seed = random_seed(cfg.arena)
    if seed is not None:
        lines += [f"Arena `{cfg.arena}` is the home `python -m world_model.generate --seed {seed}` "
                  f"draws, kept as `random_{seed}.yaml` in the run's `arenas/` folder.", ""]
    if cfg.runner == "fake":
        lines += ["**These figures come from the fake runner: drawn outcomes, not the robot.**", ""]
    lines += ["## Commands and tasks", ""] + command_table(result)
    for r in runs:
        it = r.interpreted_as_truth
        if it.total:
            lines += [f"Interpretation (recovery {'on' if r.recovery else 'off'}): {it.success} of "
                      f"{it.total} task lists equal the generator's ground truth "
                      f"({_pct(it.rate)}).", ""]
    lines += ["## Points (2026 score sheet)", ""] + points_table(runs)
    lines += ["## Skill attempts (table 5-14's layout: successes / failures)", ""]
    lines += skill_table(runs, thesis)
    lines += ["The thesis counted 100 attempts per skill; we count every attempt the executor "
              "made, so totals differ and the rates are what compare. Releases that hand an "
              "object to a person are not counted as place_object.", ""]
    missing = [r for r in runs if r.commands_without_attempts]
    for r in missing:
        lines += [f"**{r.commands_without_attempts} of {r.commands} commands (recovery "
                  f"{'on' if r.recovery else 'off'}) carried no attempts list; their skills are "
                  "not counted.**", ""]
    for r in runs:
        if r.staging_problems:
            lines += [f"{r.staging_problems} command(s) (recovery {'on' if r.recovery else 'off'}) "
                      "ran in a world not staged in full (see `staging_problem` in commands.csv).",
                      ""]
    lines += ["## Tasks by action type", ""] + task_table(runs)
    lines += ["## Why things failed", ""]
    for r in runs:
        tag = "on" if r.recovery else "off"
        lines += [f"### Recovery {tag}: commands (first failed task's reason)", ""]
        lines += _reasons(r.command_failure_reasons)
        lines += [f"### Recovery {tag}: commands not solved (the judge's reason)", ""]
        lines += _reasons(r.verdict_reasons)
        lines += [f"### Recovery {tag}: tasks", ""] + _reasons(r.task_failure_reasons)
        lines += [f"### Recovery {tag}: skill attempts", ""] + _reasons(r.attempt_failure_reasons)
    if charts:
        lines += ["## Charts", ""] + [f"![{c}]({c})" for c in charts] + [""]
    return "\n".join(lines)


@dataclass
class ArenaRun:
    """One arena of a sweep: its argument, its folder, the file loaded, its size, its result."""

    arena: str
    label: str
    file: str
    rooms: int
    furniture: int
    people: int
    result: EvaluationResult | None = None

    def metrics(self, recovery: bool) -> RunMetrics | None:
        mode = self.result.mode(recovery) if self.result is not None else None
        return mode.metrics if mode is not None else None


@dataclass
class SweepResult:
    """A sweep: its settings and each arena's run, in the order given."""

    config: EvaluationConfig
    runs: list[ArenaRun] = field(default_factory=list)

    def rates(self, recovery: bool, what: str = "command") -> list[tuple[ArenaRun, float]]:
        """(arena, rate) of every arena with a figure: ``what`` is "command" or "task"."""
        out = []
        for run in self.runs:
            m = run.metrics(recovery)
            rate = None if m is None else (m.command_success_rate if what == "command" else m.task_success_rate)
            if rate is not None:
                out.append((run, rate))
        return out

    def mean(self, recovery: bool, what: str = "command") -> float | None:
        rates = [r for _, r in self.rates(recovery, what)]
        return sum(rates) / len(rates) if rates else None

    def worst(self, recovery: bool, what: str = "command") -> tuple[ArenaRun, float] | None:
        rates = self.rates(recovery, what)
        return min(rates, key=lambda x: x[1]) if rates else None

    def summary_lines(self) -> list[str]:
        """One line per recovery mode: mean and worst command success across the arenas."""
        lines = []
        for recovery in self.config.recovery_modes:
            mean, worst = self.mean(recovery), self.worst(recovery)
            tail = f", worst {_pct(worst[1])} ({worst[0].arena})" if worst else ""
            lines.append(f"recovery {'on' if recovery else 'off'} across {len(self.runs)} arenas: "
                         f"command success mean {_pct(mean)}{tail}")
        return lines


def sweep_table(sweep: SweepResult) -> list[str]:
    """A row per arena (command and task success per recovery mode), then the mean and the
    worst arena."""
    modes = sweep.config.recovery_modes
    head = "| arena | rooms | furniture | people | " + " | ".join(
        f"recovery {'on' if r else 'off'}: command success | task success" for r in modes) + " | report |"
    lines = [head, "|---|---:|---:|---:|" + "---:|---:|" * len(modes) + "---|"]
    for run in sweep.runs:
        cells = []
        for recovery in modes:
            m = run.metrics(recovery)
            cells += [_pct(m.command_success_rate if m else None), _pct(m.task_success_rate if m else None)]
        lines.append(f"| `{run.arena}` | {run.rooms} | {run.furniture} | {run.people} | " + " | ".join(cells)
                     + f" | [{run.label}/report.md]({run.label}/report.md) |")
    for label, pick in (("mean", "mean"), ("worst", "worst")):
        cells = []
        for recovery in modes:
            for what in ("command", "task"):
                if pick == "mean":
                    cells.append(_pct(sweep.mean(recovery, what)))
                else:
                    worst = sweep.worst(recovery, what)
                    cells.append(f"{_pct(worst[1])} (`{worst[0].arena}`)" if worst else "–")
        lines.append(f"| **{label}** | | | | " + " | ".join(cells) + " | |")
    return lines + [""]


def render_sweep_report(sweep: SweepResult) -> str:
    """The sweep's report as markdown text."""
    cfg = sweep.config
    lines = [
        "# GPSR evaluation across arenas", "",
        f"Command: `{cfg.command_line()}`", "",
        f"{cfg.commands} commands of the `{cfg.grammar}` grammar in each of {len(sweep.runs)} arenas "
        f"(generated from seed {cfg.seed} with each arena's own words), fault profile "
        f"`{cfg.profile}`, {cfg.workers} worker(s), runner `{cfg.runner}`, attempts budget "
        f"{cfg.attempts}. Each arena's full report is in its folder; the generated homes "
        "(`random:N`) are kept in `arenas/`.", "",
    ]
    if cfg.runner == "fake":
        lines += ["**These figures come from the fake runner: drawn outcomes, not the robot.**", ""]
    lines += ["## Success per arena", ""] + sweep_table(sweep)
    lines += ["The mean is over arenas (each arena counts once); the worst is the arena with the "
              "lowest rate.", ""]
    lines += ["## Why commands failed, all arenas (first failed task's reason)", ""]
    for recovery in cfg.recovery_modes:
        counter: Counter[str] = Counter()
        for run in sweep.runs:
            m = run.metrics(recovery)
            if m is not None:
                counter.update(m.command_failure_reasons)
        lines += [f"### Recovery {'on' if recovery else 'off'}", ""] + _reasons(counter)
    return "\n".join(lines)
