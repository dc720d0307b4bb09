"""Tracing overhead: wall time of one command run with tracing on and off, in the same process.

Run by ``scripts/bench traces [--json]``. Until the executor and simulator can
run a scenario from here, the workload is the synthetic command of
`gpsr_smach.tracing.synthetic` — the event mix of a real GPSR command
(interpretation, a compiled two-task machine with instrumented transitions,
nine skill goals with feedback and results, robot poses at 10 Hz, three
320×240 camera frames, speech, world-model changes) — with a fixed amount of
CPU work per 0.1 s sim tick standing in for the executor and the simulator,
sized so the run goes `--speed` times faster than real time. Tracing off uses
the no-op recorder (`NullRecorder`); on, a `TraceRecorder` writing a file,
timed from opening the recorder to closing the file.

Figures (``--json``: one object): ``overhead_percent`` (median on vs median
off), ``overhead_percent_min`` (fastest vs fastest), ``caller_cpu_overhead_percent``
(CPU time of the running thread, which is what tracing adds to the executor's
own thread; rerun encodes and writes on threads of its own),
``process_cpu_overhead_percent`` (CPU time of the whole process, rerun's threads
included), ``tracing_cost_s`` / ``direct_overhead_percent`` (the same run
without the stand-in work, traced minus untraced, median of 10: what tracing
itself costs, free of the workload's noise, as a share of the untraced run),
``wall_off_s``, ``wall_on_s``, ``events``, ``trace_bytes``,
``us_per_event`` (extra wall time per recorded event), ``workload``.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from gpsr_smach.tracing import NullRecorder, TraceConfig, TraceRecorder  # noqa: E402
from gpsr_smach.tracing.reader import read_trace  # noqa: E402
from gpsr_smach.tracing.synthetic import TICK, calibrate_work, run_synthetic  # noqa: E402
from world_model.arena import load_arena  # noqa: E402

Timing = tuple[float, float, float]  # wall s, CPU s of the calling thread, CPU s of the process


def _timed_off(units: int, arena: object) -> Timing:
    """Timing of one run with the no-op recorder."""
    start, cpu, proc = time.perf_counter(), time.thread_time(), time.process_time()
    recorder = NullRecorder()
    run_synthetic(recorder, units, arena, close=recorder.close)
    return (time.perf_counter() - start, time.thread_time() - cpu,
            time.process_time() - proc)


def _timed_on(units: int, arena: object, path: str) -> Timing:
    """Timing of one traced run, from opening the recorder to closing the file."""
    start, cpu, proc = time.perf_counter(), time.thread_time(), time.process_time()
    recorder = TraceRecorder(TraceConfig(path=path, run_id="bench"))
    run_synthetic(recorder, units, arena, close=recorder.close)
    elapsed = (time.perf_counter() - start, time.thread_time() - cpu,
               time.process_time() - proc)
    if recorder.failures:
        raise SystemExit(f"bench_traces: tracing failed: {recorder.failures}")
    return elapsed


def _percent(on: float, off: float) -> float:
    return round(100.0 * (on - off) / off, 2)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="scripts/bench traces", description=__doc__.split("\n")[0])
    parser.add_argument("--json", action="store_true", help="print one JSON object of figures")
    parser.add_argument("--speed", type=float, default=20.0,
                        help="sim seconds per wall second of the stand-in workload (default 20)")
    parser.add_argument("--repeat", type=int, default=3, help="runs of each mode (default 3)")
    args = parser.parse_args(argv)

    arena = load_arena("leipzig_2016")
    units = max(1, round(calibrate_work() * TICK / args.speed))
    off: list[Timing] = []
    on: list[Timing] = []
    with tempfile.TemporaryDirectory(prefix="gpsr-bench-traces-") as tmp:
        path = os.path.join(tmp, "bench.rrd")
        _timed_off(units, arena)  # warm-up: imports, caches
        for i in range(args.repeat):
            # Alternate which mode goes first, so drift of the machine hits both alike.
            if i % 2 == 0:
                off.append(_timed_off(units, arena))
                on.append(_timed_on(units, arena, path))
            else:
                on.append(_timed_on(units, arena, path))
                off.append(_timed_off(units, arena))
        # The tracing work alone: the same run without the stand-in work, many times.
        bare_on = statistics.median(_timed_on(0, arena, path)[0] for _ in range(10))
        bare_off = statistics.median(_timed_off(0, arena)[0] for _ in range(10))
        trace = read_trace(path)
        size = os.path.getsize(path)
    wall_off = statistics.median(t[0] for t in off)
    wall_on = statistics.median(t[0] for t in on)
    cpu_off = statistics.median(t[1] for t in off)
    cpu_on = statistics.median(t[1] for t in on)
    proc_off = statistics.median(t[2] for t in off)
    proc_on = statistics.median(t[2] for t in on)
    events = len(trace.events)
    figures = {
        "workload": "synthetic command (no executor/simulator yet), "
                    f"{trace.events[-1].sim_time:.1f} sim s at {args.speed:g}x real time",
        "overhead_percent": _percent(wall_on, wall_off),
        "overhead_percent_min": _percent(min(t[0] for t in on), min(t[0] for t in off)),
        "caller_cpu_overhead_percent": _percent(cpu_on, cpu_off),
        "process_cpu_overhead_percent": _percent(proc_on, proc_off),
        "tracing_cost_s": round(bare_on - bare_off, 4),
        "direct_overhead_percent": round(100.0 * (bare_on - bare_off) / wall_off, 2),
        "wall_off_s": round(wall_off, 4),
        "wall_on_s": round(wall_on, 4),
        "events": events,
        "trace_bytes": size,
        "us_per_event": round(1e6 * (wall_on - wall_off) / events, 2),
        "repeat": args.repeat,
    }
    if args.json:
        print(json.dumps(figures))
        return 0
    print(f"tracing overhead (median of {args.repeat} runs each)")
    print(f"  workload           {figures['workload']}")
    print(f"  wall, tracing off  {wall_off:8.3f} s")
    print(f"  wall, tracing on   {wall_on:8.3f} s")
    print(f"  overhead           {figures['overhead_percent']:8.2f} %   (target < 5 %)")
    print(f"  overhead, fastest  {figures['overhead_percent_min']:8.2f} %   (fastest run of each)")
    print(f"  caller's CPU       {figures['caller_cpu_overhead_percent']:8.2f} %   "
          "(CPU time of the executing thread only: less noisy)")
    print(f"  process CPU        {figures['process_cpu_overhead_percent']:8.2f} %   "
          "(all threads, rerun's writer included)")
    print(f"  tracing alone      {figures['tracing_cost_s']:8.3f} s = "
          f"{figures['direct_overhead_percent']:.2f} % of the untraced run "
          "(the run without stand-in work, traced minus untraced)")
    print(f"  events recorded    {events:8d}   ({figures['us_per_event']} us extra per event)")
    print(f"  trace file         {size / 1024:8.1f} KiB")
    return 0


if __name__ == "__main__":
    sys.exit(main())
