"""Benchmark of the simulator: real-time factor of driving across the arena (physics at its
normal 240 Hz step, no rendering while driving) and wall time of one find-objects call
including rendering. `--json` prints {"real_time_factor": ..., "perception_ms": ...}.

Runs the simulation in this process without ROS (the skills are the ones the servers run).
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from sim_bridge import skills  # noqa: E402
from sim_bridge.scenario import Staging  # noqa: E402
from sim_bridge.simulation import Simulation, SkillContext  # noqa: E402
from world_model.arena import load_arena  # noqa: E402


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--json", action="store_true", help="print one JSON object of figures")
    parser.add_argument("--arena", default="leipzig_2016")
    parser.add_argument("--trips", type=int, default=4, help="drives across the arena")
    parser.add_argument("--finds", type=int, default=20, help="find-objects calls timed")
    args = parser.parse_args()
    sim = Simulation(load_arena(args.arena), profile="ideal", seed=0)
    ctx = SkillContext()
    try:
        sim.stage(Staging(robot="bed"))
        sim.step(3.0)  # let the objects settle and fall asleep
        sim_time = wall = distance = 0.0
        for i in range(args.trips):
            place = "cupboard" if i % 2 == 0 else "bed"
            t0, w0 = sim.now, time.perf_counter()
            r = skills.navigate(sim, ctx, place=place)
            wall += time.perf_counter() - w0
            sim_time += sim.now - t0
            distance += float(r.data["distance_travelled"])
            if not r.success:
                print(f"navigation failed: {r.message}", file=sys.stderr)
                return 1
        sim.stage(Staging(robot="kitchen_table", objects={"coke": "kitchen_table"}))
        times = []
        for _ in range(args.finds):
            w0 = time.perf_counter()
            r = skills.find_objects(sim, ctx, names=["coke"], location="kitchen_table")
            times.append(time.perf_counter() - w0)
        figures = {"real_time_factor": round(sim_time / wall, 1),
                   "perception_ms": round(statistics.median(times) * 1000.0, 1)}
        if args.json:
            print(json.dumps(figures))
        else:
            print(f"{'figure':<34}{'value':>10}  target")
            print(f"{'drive real-time factor':<34}{figures['real_time_factor']:>9.1f}x  >= 20x"
                  f"   ({args.trips} trips, {distance:.1f} m, {sim_time:.1f} s sim in {wall:.2f} s wall)")
            print(f"{'find_objects wall time (median)':<34}{figures['perception_ms']:>8.1f}ms  <= 100 ms"
                  f"   ({args.finds} calls, 160x120 TinyRenderer)")
        return 0
    finally:
        sim.close()


if __name__ == "__main__":
    sys.exit(main())
