"""``scripts/evaluate``: generate commands, run them with recovery on and/or off, write outputs;
with ``--arenas``, the same in each arena and a report across them."""

from __future__ import annotations

import sys
import threading
import time
from dataclasses import replace

from .config import EvaluationConfig, parse_config, random_seed
from .fake import FakeRunner
from .jobs import arena_file, arena_label, generate_jobs, jobs_from_file
from .outputs import write_outputs, write_sweep_outputs
from .report import ArenaRun, SweepResult
from .result import EvaluationResult, ModeResult
from .runner import Worker, WorkerFactory, run_mode


def make_factory(config: EvaluationConfig) -> WorkerFactory:
    """Workers of the configured runner: the real nodes, or the ROS-free fake."""
    if config.runner == "fake":
        def fake(index: int, recovery: bool, stop: threading.Event) -> Worker:
            return FakeRunner(config.profile, config.seed, recovery, config.attempts, index)
        return fake
    from .ros_worker import RosWorkerFactory

    return RosWorkerFactory(config)


def benchmark_lines(mode: ModeResult) -> list[str]:
    """What the run did, as a benchmark: wall time, sim time, and that the robot moved."""
    m = mode.metrics
    nav = m.all_skills.get("navigate")
    seen = [m.all_skills.get(s) for s in ("find_objects", "find_people")]
    perceived = sum(t.total for t in seen if t is not None)
    rate = m.sim_s / mode.wall_s if mode.wall_s > 0 else 0.0
    return [
        f"{mode.label}: {m.commands} commands in {mode.wall_s:.1f} s wall "
        f"({mode.wall_s / max(m.commands, 1):.2f} s per command), {m.sim_s:.0f} s simulated "
        f"(x{rate:.1f} real time over all workers)",
        f"  robot drove: {nav.total if nav else 0} navigate attempts; perceived: {perceived} "
        f"find_objects/find_people attempts; command success {100 * (m.command_success_rate or 0):.0f} %, "
        f"solved (judged) {100 * (m.solved_rate or 0):.0f} %",
    ]


def run(config: EvaluationConfig, arena: str | None = None) -> EvaluationResult:
    """One arena's run. `arena` is what to load for ``config.arena`` (default: the arena
    itself, or for ``random:N`` the generated file under ``config.out``); the workers load
    that, the result keeps ``config`` as given."""
    loadable = arena if arena is not None else arena_file(config.arena, config.out)
    if config.commands_file is not None:
        jobs = jobs_from_file(config.commands_file, config.grammar, loadable)
        config = replace(config, commands=len(jobs))
    else:
        jobs = generate_jobs(config.grammar, loadable, config.commands, config.seed)
    factory = make_factory(config if loadable == config.arena else replace(config, arena=loadable))
    modes = [run_mode(jobs, recovery, config.workers, factory, config.progress)
             for recovery in config.recovery_modes]
    return EvaluationResult(config=config, modes=modes)


def _sweep_arenas(config: EvaluationConfig) -> list[ArenaRun]:
    """Every arena of ``--arenas``, loaded (no results yet): named arenas and files are
    checked first, then the random homes generated (under ``config.out/arenas/``), so a bad
    name stops the sweep before any work."""
    from world_model.arena import load_arena

    loaded = {}
    for arena in sorted(config.arenas, key=lambda a: random_seed(a) is not None):
        path = arena_file(arena, config.out)
        loaded[arena] = (path, load_arena(path))
    out: list[ArenaRun] = []
    labels: set[str] = set()
    for arena in config.arenas:
        label = arena_label(arena)
        while label in labels:
            label += "_"
        labels.add(label)
        path, a = loaded[arena]
        out.append(ArenaRun(arena=arena, label=label, file=path, rooms=len(a.rooms),
                            furniture=len(a.locations), people=len(a.people)))
    return out


def run_sweep(config: EvaluationConfig) -> SweepResult:
    """The same command set (count, grammar, seed; each arena's own words) in every arena of
    ``config.arenas``, one after the other; each arena's outputs go to ``config.out/<label>/``."""
    runs = _sweep_arenas(config)
    for i, entry in enumerate(runs, start=1):
        if config.progress:
            print(f"arena {entry.label} ({i} of {len(runs)})", flush=True)
        sub = replace(config, arena=entry.arena, arenas=(), out=config.out / entry.label)
        entry.result = run(sub, entry.file)
        write_outputs(entry.result, sub.out)
    return SweepResult(config=config, runs=runs)


def _sweep_main(config: EvaluationConfig, started: float) -> int:
    sweep = run_sweep(config)
    write_sweep_outputs(sweep, config.out)
    for entry in sweep.runs:
        for mode in entry.result.modes if entry.result is not None else []:
            print(f"[{entry.label}] {benchmark_lines(mode)[0]}")
    for line in sweep.summary_lines():
        print(line)
    print(f"total {time.monotonic() - started:.1f} s; report: {config.out / 'report.md'}")
    return 0


def main(argv: list[str] | None = None) -> int:
    config = parse_config(argv)
    from world_model.arena import ArenaError
    from world_model.generate import GenerationError

    started = time.monotonic()
    try:
        if config.arenas:
            return _sweep_main(config, started)
        result = run(config)
    except ArenaError as exc:
        print(f"evaluate: {exc}", file=sys.stderr)
        return 2
    except GenerationError as exc:
        print(f"evaluate: cannot generate the arena: {exc}", file=sys.stderr)
        return 2
    except ValueError as exc:
        print(f"evaluate: cannot generate commands: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("evaluate: interrupted", file=sys.stderr)
        return 130
    except OSError as exc:
        print(f"evaluate: {exc}", file=sys.stderr)
        return 1
    try:
        write_outputs(result, config.out)
    except OSError as exc:
        print(f"evaluate: cannot write to {config.out}: {exc}", file=sys.stderr)
        return 1
    for mode in result.modes:
        for line in benchmark_lines(mode):
            print(line)
    print(f"total {time.monotonic() - started:.1f} s; report: {config.out / 'report.md'}")
    return 0
