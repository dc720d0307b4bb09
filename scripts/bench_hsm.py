#!/usr/bin/env python3
"""Benchmark the state-machine core: transitions and leaf runs per second.

Two workloads, each measured in a fresh subprocess so neither warms the
other's caches or allocator:

* flat: one StateMachine chaining 2,000 states, each reading and writing one
  userdata key; the figure counts state executions (transitions) per second.
* nested: a binary tree of StateMachines 8 levels deep whose 256 leaves are
  10-state chains (2,560 leaf runs per execution); the figure counts leaf
  runs per second.

``--json`` prints one JSON object of the figures instead of a table. The
backend is whatever ``import smach_compat`` gives (``GPSR_SMACH_BACKEND``).
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import time
from pathlib import Path
from typing import Any

FLAT_STATES = 2_000
NESTED_DEPTH = 8
LEAF_CHAIN = 10
MIN_SECONDS = 1.0  # run each workload repeatedly for at least this long
REPEATS = 5  # best of this many timed batches


def _silence(smach: Any) -> None:
    def drop(msg: str) -> None:
        pass

    smach.set_loggers(drop, drop, drop, drop)


def _build_flat(smach: Any) -> Any:
    class Step(smach.State):
        def __init__(self) -> None:
            smach.State.__init__(self, outcomes=["next"], input_keys=["n"], output_keys=["n"])

        def execute(self, ud: Any) -> str:
            ud.n = ud.n + 1
            return "next"

    sm = smach.StateMachine(outcomes=["done"])
    sm.userdata.n = 0
    with sm:
        for i in range(FLAT_STATES):
            target = f"S{i + 1}" if i + 1 < FLAT_STATES else "done"
            smach.StateMachine.add(f"S{i}", Step(), transitions={"next": target})
    return sm


def _build_nested(smach: Any) -> Any:
    class Leaf(smach.State):
        def __init__(self) -> None:
            smach.State.__init__(self, outcomes=["next"])

        def execute(self, ud: Any) -> str:
            return "next"

    def build(depth: int) -> Any:
        sm = smach.StateMachine(outcomes=["done"])
        with sm:
            if depth == 0:
                for i in range(LEAF_CHAIN):
                    target = f"L{i + 1}" if i + 1 < LEAF_CHAIN else "done"
                    smach.StateMachine.add(f"L{i}", Leaf(), transitions={"next": target})
            else:
                smach.StateMachine.add("A", build(depth - 1), transitions={"done": "B"})
                smach.StateMachine.add("B", build(depth - 1), transitions={"done": "done"})
        return sm

    return build(NESTED_DEPTH)


def _measure(workload: str) -> float:
    """Units per second of one workload, in this process."""
    import smach_compat as smach

    _silence(smach)
    if workload == "flat":
        sm, units = _build_flat(smach), FLAT_STATES
    else:
        sm, units = _build_nested(smach), LEAF_CHAIN * 2**NESTED_DEPTH
    assert sm.execute() == "done"
    runs = 1
    while True:  # size a batch to take about MIN_SECONDS / REPEATS
        start = time.perf_counter()
        for _ in range(runs):
            sm.execute()
        if time.perf_counter() - start >= MIN_SECONDS / REPEATS:
            break
        runs *= 2
    best = float("inf")
    for _ in range(REPEATS):
        start = time.perf_counter()
        for _ in range(runs):
            sm.execute()
        best = min(best, time.perf_counter() - start)
    return units * runs / best


def _in_subprocess(workload: str) -> float:
    root = Path(__file__).resolve().parent.parent
    env = dict(os.environ)
    env["PYTHONPATH"] = str(root) + os.pathsep + env.get("PYTHONPATH", "")
    out = subprocess.run(
        [sys.executable, str(Path(__file__).resolve()), "--worker", workload],
        capture_output=True, text=True, env=env, timeout=600,
    )
    if out.returncode != 0:
        last = (out.stderr.strip().splitlines() or ["(no output)"])[-1]
        raise SystemExit(f"bench_hsm: the {workload} workload failed: {last}")
    return float(out.stdout.strip().splitlines()[-1])


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--json", action="store_true", help="print one JSON object")
    parser.add_argument("--worker", choices=["flat", "nested"], help=argparse.SUPPRESS)
    args = parser.parse_args(argv)
    if args.worker:
        print(_measure(args.worker))
        return 0
    figures = {
        "flat_transitions_per_s": round(_in_subprocess("flat")),
        "nested_leaf_runs_per_s": round(_in_subprocess("nested")),
    }
    if args.json:
        print(json.dumps(figures))
        return 0
    backend = os.environ.get("GPSR_SMACH_BACKEND") or "builtin"
    print(f"HSM benchmark (backend: {backend})")
    print(f"{'workload':<52} {'per second':>12}")
    print(f"{f'flat chain, {FLAT_STATES} states, 1 key read+write (transitions)':<52} "
          f"{figures['flat_transitions_per_s']:>12,}")
    print(f"{f'binary nesting {NESTED_DEPTH} deep, {LEAF_CHAIN}-state leaf chains (leaf runs)':<52} "
          f"{figures['nested_leaf_runs_per_s']:>12,}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
