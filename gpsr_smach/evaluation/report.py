"""The markdown report of an evaluation: table 5-14 side by side, success rates, failure reasons."""

from __future__ import annotations

from collections import Counter

from .metrics import RunMetrics, Tally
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
    return lines + [""]


def command_table(result: EvaluationResult) -> list[str]:
    lines = ["| recovery | commands | succeeded | failed | not understood | cancelled | "
             "command success | task success | wall time | sim time |",
             "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|"]
    for mode in result.modes:
        m = mode.metrics
        o = m.command_outcomes
        lines.append(
            f"| {'on' if m.recovery else 'off'} | {m.commands} | {o['succeeded']} | {o['failed']} | "
            f"{o['not_understood']} | {o['cancelled']} | {_pct(m.command_success_rate)} | "
            f"{_pct(m.task_success_rate)} | {mode.wall_s:.0f} s | {m.sim_s:.0f} s |")
    return lines + [""]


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
    lines = [
        "# GPSR evaluation: table 5-14 in simulation", "",
        f"Command: `{cfg.command_line()}`", "",
        f"{cfg.commands} commands of the `{cfg.grammar}` grammar on arena `{cfg.arena}`, "
        f"fault profile `{cfg.profile}`, seed {cfg.seed}, {cfg.workers} worker(s), "
        f"runner `{cfg.runner}`, attempts budget {cfg.attempts}.", "",
    ]
    if cfg.runner == "fake":
        lines += ["**These figures come from the fake runner: drawn outcomes, not the robot.**", ""]
    lines += ["## Commands and tasks", ""] + command_table(result)
    for r in runs:
        it = r.interpreted_as_truth
        if it.total:
            lines += [f"Interpretation (recovery {'on' if r.recovery else 'off'}): {it.success} of "
                      f"{it.total} task lists equal the generator's ground truth "
                      f"({_pct(it.rate)}).", ""]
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
        lines += [f"### Recovery {tag}: tasks", ""] + _reasons(r.task_failure_reasons)
        lines += [f"### Recovery {tag}: skill attempts", ""] + _reasons(r.attempt_failure_reasons)
    if charts:
        lines += ["## Charts", ""] + [f"![{c}]({c})" for c in charts] + [""]
    return "\n".join(lines)
