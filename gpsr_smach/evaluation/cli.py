"""``scripts/evaluate``: generate commands, run them with recovery on and/or off, write outputs."""

from __future__ import annotations

import sys
import threading
import time

from .config import EvaluationConfig, parse_config
from .fake import FakeRunner
from .jobs import generate_jobs
from .outputs import write_outputs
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
        f"find_objects/find_people attempts; command success {100 * (m.command_success_rate or 0):.0f} %",
    ]


def run(config: EvaluationConfig) -> EvaluationResult:
    jobs = generate_jobs(config.grammar, config.arena, config.commands, config.seed)
    factory = make_factory(config)
    modes = [run_mode(jobs, recovery, config.workers, factory, config.progress)
             for recovery in config.recovery_modes]
    return EvaluationResult(config=config, modes=modes)


def main(argv: list[str] | None = None) -> int:
    config = parse_config(argv)
    from world_model.arena import ArenaError

    started = time.monotonic()
    try:
        result = run(config)
    except ArenaError as exc:
        print(f"evaluate: {exc}", file=sys.stderr)
        return 2
    except ValueError as exc:
        print(f"evaluate: cannot generate commands: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("evaluate: interrupted", file=sys.stderr)
        return 130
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
