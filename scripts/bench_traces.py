"""Tracing overhead on a real scenario: the same commands with tracing on and off, in one run.

Run by ``scripts/bench traces [--json]``. A simulator node and, in turn, executor nodes with
tracing on (a ``.rrd`` in a temporary directory) and off (``trace:=off``) run as child
processes (`tests/scenarios/nodes.py`); each executor runs the four-task delivery ("take the
coke from the kitchen table and deliver it to anna in the kitchen") `--commands` times, each
from a freshly staged world (robot at the waiting pose, the coke on the kitchen table, anna in
the kitchen). The rounds alternate which mode goes first, so drift of a busy machine hits
both alike. The simulator runs as fast as it can (where tracing's CPU cost shows most) unless
told otherwise (``--real-time-factor``). A command's wall time is measured by the client, from sending the goal to its
result; the executor's CPU time is read from /proc between its being ready and its last
result, so startup (importing rerun) is reported apart.

Figures (``--json``: one object): ``overhead_percent`` (median command wall time on vs off),
``overhead_percent_min`` (fastest vs fastest), ``executor_cpu_overhead_percent`` (the
executor process's CPU time per command, rerun's writer threads included), ``wall_on_s`` /
``wall_off_s``, ``cpu_on_s`` / ``cpu_off_s`` (per command), ``startup_on_s`` /
``startup_off_s`` (executor start to its action server answering), ``commands`` (per mode),
``outcomes``, ``events`` / ``trace_bytes`` (of one traced executor's file), ``workload``.
With ``--synthetic``, also the figures of the synthetic command of
`gpsr_smach.tracing.synthetic` (in-process, no ROS), prefixed ``synthetic_``.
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
from typing import Any

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "tests"))
from gpsr_smach.node.ros_env import use_local_ros_env  # noqa: E402

use_local_ros_env()

COMMAND = "take the coke from the kitchen table and deliver it to anna in the kitchen"
SCENARIO = ROOT / "tests" / "scenarios" / "exec_cancel.yaml"  # robot at the waiting pose
STAGE = {"reset": True, "clear_faults": True, "objects": ["coke=kitchen_table"], "people": ["anna=kitchen"],
         "robot_place": "waiting_pose"}


def _cpu_seconds(pid: int) -> float:
    """User + system CPU seconds of a process (Linux /proc)."""
    fields = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")


def _percent(on: float, off: float) -> float:
    return round(100.0 * (on - off) / off, 2)


def run_executor(client: Any, params: dict[str, Any], commands: int) -> dict[str, Any]:
    """One executor process: start it, run the command `commands` times, stop it."""
    from scenarios.nodes import Node

    started = time.perf_counter()
    node = Node("gpsr_smach.node.executor_node", params)
    try:
        if not client.wait_ready(60.0, new_goal_server=True):
            raise SystemExit("bench_traces: the executor did not come up:\n" + node.output()[-3000:])
        startup = time.perf_counter() - started
        cpu_start = _cpu_seconds(node.proc.pid)
        walls, outcomes = [], []
        for _ in range(commands):
            reply = client.stage(**STAGE)
            if not reply.success:
                raise SystemExit(f"bench_traces: staging failed: {reply.message}")
            t0 = time.perf_counter()
            run = client.execute(COMMAND, timeout=300.0)
            walls.append(time.perf_counter() - t0)
            outcomes.append(run.summary.get("outcome", "rejected" if not run.accepted else "?"))
        cpu = _cpu_seconds(node.proc.pid) - cpu_start
    finally:
        code = node.stop()
    if code != 0:
        raise SystemExit(f"bench_traces: the executor exited {code}:\n" + node.output()[-3000:])
    if "tracing:" in node.output().replace("tracing to", "").replace("tracing off", ""):
        print("bench_traces: the executor reported a tracing problem:\n" + node.output()[-2000:],
              file=sys.stderr)
    return {"walls": walls, "cpu": cpu / commands, "startup": startup, "outcomes": outcomes}


def scenario_figures(rounds: int, commands: int, real_time_factor: float = 0.0) -> dict[str, Any]:
    from scenarios.nodes import running
    from scenarios.rosclient import ExecutorClient

    from gpsr_smach.tracing.reader import read_trace

    results: dict[str, list[dict[str, Any]]] = {"on": [], "off": []}
    with tempfile.TemporaryDirectory(prefix="gpsr-bench-traces-") as tmp, \
            running(("sim_bridge.simulator_node", {"scenario": str(SCENARIO),
                                                   "real_time_factor": real_time_factor})):
        client = ExecutorClient("bench_traces_client")
        try:
            deadline = time.monotonic() + 60
            while not (client.truth.service_is_ready() and client.stage_srv.service_is_ready()):
                if time.monotonic() > deadline:
                    raise SystemExit("bench_traces: the simulator did not come up")
                time.sleep(0.1)
            base = {"use_sim_time": True, "introspection": False}
            trace = os.path.join(tmp, "on.rrd")
            params = {"on": {**base, "trace": trace}, "off": {**base, "trace": "off"}}
            run_executor(client, params["off"], 1)  # warm-up: caches, the simulator's first plans
            for i in range(rounds):
                for mode in (("off", "on") if i % 2 == 0 else ("on", "off")):
                    results[mode].append(run_executor(client, params[mode], commands))
        finally:
            client.close()
        recorded = read_trace(trace)
        size = os.path.getsize(trace)
    walls = {m: [w for r in results[m] for w in r["walls"]] for m in results}
    cpu = {m: statistics.median(r["cpu"] for r in results[m]) for m in results}
    startup = {m: statistics.median(r["startup"] for r in results[m]) for m in results}
    wall_on, wall_off = statistics.median(walls["on"]), statistics.median(walls["off"])
    return {
        "workload": f"'{COMMAND}' in simulation "
                    f"({'as fast as it goes' if real_time_factor <= 0 else f'{real_time_factor:g}x real time'}), "
                    f"{commands} per executor process, {rounds} processes per mode, alternating",
        "overhead_percent": _percent(wall_on, wall_off),
        "overhead_percent_min": _percent(min(walls["on"]), min(walls["off"])),
        "executor_cpu_overhead_percent": _percent(cpu["on"], cpu["off"]),
        "wall_on_s": round(wall_on, 4),
        "wall_off_s": round(wall_off, 4),
        "cpu_on_s": round(cpu["on"], 4),
        "cpu_off_s": round(cpu["off"], 4),
        "startup_on_s": round(startup["on"], 3),
        "startup_off_s": round(startup["off"], 3),
        "commands": len(walls["on"]),
        "outcomes": sorted({o for m in results for r in results[m] for o in r["outcomes"]}),
        "events": len(recorded.events),
        "trace_bytes": size,
    }


def synthetic_figures(repeat: int = 3, speed: float = 20.0) -> dict[str, Any]:
    """The synthetic command with tracing on vs the no-op recorder, in this process."""
    from gpsr_smach.tracing import NullRecorder, TraceConfig, TraceRecorder
    from gpsr_smach.tracing.synthetic import TICK, calibrate_work, run_synthetic
    from world_model.arena import load_arena

    arena = load_arena("leipzig_2016")
    units = max(1, round(calibrate_work() * TICK / speed))

    def timed(recorder_factory: Any, work: int) -> float:
        start = time.perf_counter()
        recorder = recorder_factory()
        run_synthetic(recorder, work, arena, close=recorder.close)
        return time.perf_counter() - start

    with tempfile.TemporaryDirectory(prefix="gpsr-bench-synthetic-") as tmp:
        path = os.path.join(tmp, "bench.rrd")

        def on() -> Any:
            return TraceRecorder(TraceConfig(path=path, run_id="bench"))

        timed(NullRecorder, units)
        off_t, on_t = [], []
        for _ in range(repeat):
            off_t.append(timed(NullRecorder, units))
            on_t.append(timed(on, units))
        bare_on = statistics.median(timed(on, 0) for _ in range(10))
        bare_off = statistics.median(timed(NullRecorder, 0) for _ in range(10))
    wall_off = statistics.median(off_t)
    return {"synthetic_overhead_percent": _percent(statistics.median(on_t), wall_off),
            "synthetic_tracing_cost_s": round(bare_on - bare_off, 4),
            "synthetic_direct_overhead_percent": round(100.0 * (bare_on - bare_off) / wall_off, 2)}


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="scripts/bench traces", description=__doc__.split("\n")[0])
    parser.add_argument("--json", action="store_true", help="print one JSON object of figures")
    parser.add_argument("--rounds", type=int, default=3, help="executor processes per mode (default 3)")
    parser.add_argument("--commands", type=int, default=3, help="commands per executor process (default 3)")
    parser.add_argument("--real-time-factor", type=float, default=0.0,
                        help="the simulator's speed (0, the default: as fast as it goes, where tracing's "
                             "CPU cost shows most; 1: real time)")
    parser.add_argument("--synthetic", action="store_true",
                        help="also the synthetic in-process command's figures (synthetic_*)")
    args = parser.parse_args(argv)
    figures = scenario_figures(max(1, args.rounds), max(1, args.commands), args.real_time_factor)
    if args.synthetic:
        figures.update(synthetic_figures())
    if args.json:
        print(json.dumps(figures))
        return 0
    print(f"tracing overhead on a real scenario ({figures['commands']} commands per mode)")
    print(f"  workload             {figures['workload']}")
    print(f"  outcomes             {', '.join(figures['outcomes'])}")
    print(f"  wall, tracing off    {figures['wall_off_s']:8.3f} s per command (median)")
    print(f"  wall, tracing on     {figures['wall_on_s']:8.3f} s per command (median)")
    print(f"  overhead             {figures['overhead_percent']:8.2f} %   (target < 5 %)")
    print(f"  overhead, fastest    {figures['overhead_percent_min']:8.2f} %   (fastest command of each)")
    print(f"  executor CPU         {figures['cpu_off_s']:.3f} s off, {figures['cpu_on_s']:.3f} s on per command: "
          f"{figures['executor_cpu_overhead_percent']:.2f} %")
    print(f"  executor startup     {figures['startup_off_s']:.2f} s off, {figures['startup_on_s']:.2f} s on")
    print(f"  one traced executor  {figures['events']} events, {figures['trace_bytes'] / 1024:.1f} KiB")
    if args.synthetic:
        print(f"  synthetic command    {figures['synthetic_overhead_percent']:.2f} % overhead, tracing alone "
              f"{figures['synthetic_tracing_cost_s']:.3f} s = {figures['synthetic_direct_overhead_percent']:.2f} %")
    return 0


if __name__ == "__main__":
    sys.exit(main())
