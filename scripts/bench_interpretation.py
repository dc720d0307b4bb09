"""Interpretation benchmark: commands per second and per-command latency (p50/p99).

Runs the interpreter in one process over generated command sets (2015 thesis
grammar and 2016 Category I, Leipzig vocabulary). The interpreter is built
once (that compiles the phrase matcher); only interpretation is timed.
``--json`` prints one object: commands_per_second, p50_ms, p99_ms (and the
set sizes and how many commands gave exactly their ground truth).
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from interpretation.generate import generate  # noqa: E402
from interpretation.interpreter import Interpreter  # noqa: E402
from world_model.arena import load_arena  # noqa: E402


def percentile(sorted_values: list[float], q: float) -> float:
    if not sorted_values:
        return 0.0
    k = min(len(sorted_values) - 1, max(0, round(q * (len(sorted_values) - 1))))
    return sorted_values[k]


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--json", action="store_true")
    parser.add_argument("--count", type=int, default=2000, help="commands per grammar")
    parser.add_argument("--arena", default="leipzig_2016")
    parser.add_argument("--rounds", type=int, default=3, help="passes over the sets")
    args = parser.parse_args()

    arena = load_arena(args.arena)
    t0 = time.perf_counter()
    interpreter = Interpreter(arena)
    build_s = time.perf_counter() - t0
    commands = []
    for grammar in ("thesis", "2016-cat1"):
        commands.extend(generate(grammar, arena, args.count, seed=12345))
    texts = [c.text for c in commands]
    for text in texts[:200]:  # warm-up
        interpreter.interpret(text)

    latencies: list[float] = []
    clock = time.perf_counter
    start = clock()
    for _ in range(args.rounds):
        for text in texts:
            t = clock()
            interpreter.interpret(text)
            latencies.append(clock() - t)
    total = clock() - start
    exact = sum(
        1 for c in commands
        if (r := interpreter.interpret(c.text)).ok and r.tasks.compact() == c.tasks.compact()
    )
    latencies.sort()
    figures = {
        "commands_per_second": round(len(latencies) / total, 1),
        "p50_ms": round(percentile(latencies, 0.50) * 1000, 4),
        "p99_ms": round(percentile(latencies, 0.99) * 1000, 4),
        "max_ms": round(latencies[-1] * 1000, 4),
        "commands": len(texts),
        "rounds": args.rounds,
        "exact": exact,
        "build_s": round(build_s, 3),
    }
    if args.json:
        print(json.dumps(figures))
    else:
        print("interpretation benchmark (one process, generated thesis + 2016 Cat I sets, "
              f"arena {arena.name})")
        for key, value in figures.items():
            print(f"  {key:<22} {value}")
        print("  target                 >= 5000 commands/s, p99 < 2 ms")
    return 0


if __name__ == "__main__":
    sys.exit(main())
