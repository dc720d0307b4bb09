"""PNG charts of an evaluation (matplotlib, Agg backend: no display needed).

- ``skills.png``: per-skill attempt success rate, ours next to the thesis's
  simulator and real-robot columns of table 5-14;
- ``recovery.png``: command and task success with recovery on against off.
"""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from .result import EvaluationResult  # noqa: E402
from .thesis import SKILL_ROWS, ThesisRow  # noqa: E402


def _rate(value: float | None) -> float:
    return 0.0 if value is None else 100.0 * value


def skills_chart(result: EvaluationResult, thesis: dict[str, ThesisRow], path: Path) -> None:
    series: list[tuple[str, list[float]]] = [
        (f"ours, {mode.label}", [_rate(mode.metrics.skills[s].rate) for s in SKILL_ROWS])
        for mode in result.modes
    ]
    series.append(("thesis simulator", [100 * thesis[s].sim_rate for s in SKILL_ROWS]))
    series.append(("thesis real robot", [100 * thesis[s].real_rate for s in SKILL_ROWS]))
    fig, ax = plt.subplots(figsize=(10, 4.8))
    width = 0.8 / len(series)
    for i, (label, values) in enumerate(series):
        xs = [x + (i - (len(series) - 1) / 2) * width for x in range(len(SKILL_ROWS))]
        ax.bar(xs, values, width, label=label)
    ax.set_xticks(range(len(SKILL_ROWS)))
    ax.set_xticklabels([s.replace("_", "\n") for s in SKILL_ROWS])
    ax.set_ylabel("attempt success (%)")
    ax.set_ylim(0, 105)
    ax.set_title(f"Skill attempts, profile {result.config.profile} (table 5-14)")
    ax.legend(fontsize="small", loc="lower left")
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def recovery_chart(result: EvaluationResult, path: Path) -> None:
    labels = [mode.label for mode in result.modes]
    commands = [_rate(mode.metrics.command_success_rate) for mode in result.modes]
    tasks = [_rate(mode.metrics.task_success_rate) for mode in result.modes]
    fig, ax = plt.subplots(figsize=(6, 4.5))
    xs = list(range(len(labels)))
    ax.bar([x - 0.2 for x in xs], commands, 0.4, label="commands")
    ax.bar([x + 0.2 for x in xs], tasks, 0.4, label="tasks")
    for x, c, t in zip(xs, commands, tasks, strict=True):
        ax.text(x - 0.2, c + 1, f"{c:.0f}", ha="center", fontsize="small")
        ax.text(x + 0.2, t + 1, f"{t:.0f}", ha="center", fontsize="small")
    ax.set_xticks(xs)
    ax.set_xticklabels(labels)
    ax.set_ylabel("success (%)")
    ax.set_ylim(0, 110)
    ax.set_title(f"Recovery on vs off, profile {result.config.profile}")
    ax.legend(fontsize="small")
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def write_charts(result: EvaluationResult, thesis: dict[str, ThesisRow], folder: Path) -> list[str]:
    """Write the charts into ``folder``; their file names, relative to it."""
    skills_chart(result, thesis, folder / "skills.png")
    recovery_chart(result, folder / "recovery.png")
    return ["skills.png", "recovery.png"]
