"""Benchmark of the executor (run by ``scripts/bench executor [--json]``).

1. Time per leaf action the executor adds above a raw rclpy action round trip, measured in
   the same run against the same in-process Say server: the raw loop sends a goal and waits
   for its result with futures (the floor any action client pays); the executor loop runs
   a compiled-style plan machine of N skill leaves (`ActionState`s inside task containers,
   instrumented for events as the executor does). ``added_ms_per_leaf`` = (median plan
   time / N) - median raw round trip.
2. Wall time of the thesis's four-task delivery command ("get the coke from the kitchen
   table and deliver it to anna in the kitchen") in simulation: a simulator node and an
   executor node as child processes, the command sent to /gpsr/execute_command.

Figures: ``added_ms_per_leaf``, ``raw_round_trip_ms``, ``delivery_command_wall_s``.
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import threading
import time
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "tests"))
from gpsr_smach.node.ros_env import use_local_ros_env  # noqa: E402
from world_model.reasons import Reason  # noqa: E402

use_local_ros_env()

LEAVES = 20
ROUNDS = 15
DELIVERY = "get the coke from the kitchen table and deliver it to anna in the kitchen"


def leaf_overhead() -> tuple[float, float]:
    import rclpy
    from rclpy.action import ActionServer
    from rclpy.callback_groups import ReentrantCallbackGroup
    from rclpy.executors import MultiThreadedExecutor

    import smach_compat as smach
    from gpsr_smach.introspection import instrument
    from states.action_state import ActionState
    from states.interfaces import Say
    from states.skill_context import SkillContext, skill_server_name
    from world_model.arena import load_arena
    from world_model.world import WorldModel

    context = rclpy.Context()
    rclpy.init(context=context)
    server_node = rclpy.create_node("bench_server", context=context)
    client_node = rclpy.create_node("bench_client", context=context)

    def execute(handle: Any) -> Any:
        handle.succeed()
        return Say.Result(success=True, reason=Reason.OK, message="said")
    server = ActionServer(server_node, Say, skill_server_name("say"), execute_callback=execute,
                          callback_group=ReentrantCallbackGroup())
    executor = MultiThreadedExecutor(num_threads=4, context=context)
    executor.add_node(server_node)
    executor.add_node(client_node)
    spinner = threading.Thread(target=executor.spin, daemon=True)
    spinner.start()
    ctx = SkillContext(client_node, WorldModel(load_arena("leipzig_2016")), skills={"say": Say})
    if ctx.wait_for_servers(10.0):
        raise SystemExit("the bench server did not appear")
    client = ctx.client("say")

    def raw_once() -> float:
        done = threading.Event()
        started = time.perf_counter()
        fut = client.send_goal_async(Say.Goal(text="x"))
        fut.add_done_callback(lambda _f: done.set())
        done.wait(5.0)
        done.clear()
        rfut = fut.result().get_result_async()
        rfut.add_done_callback(lambda _f: done.set())
        done.wait(5.0)
        return time.perf_counter() - started

    def plan_machine() -> Any:
        plan = smach.StateMachine(outcomes=["succeeded", "failed", "preempted"])
        with plan:
            for t in range(LEAVES // 4):
                task = smach.StateMachine(outcomes=["succeeded", "failed", "preempted"])
                with task:
                    for i in range(4):
                        nxt = f"LEAF_{i + 1}" if i < 3 else "succeeded"
                        state = ActionState(ctx, "say", Say.Goal(text="x"), attempts=4, label=f"LEAF_{i}")
                        smach.StateMachine.add(f"LEAF_{i}", state, transitions={
                            "succeeded": nxt, "preempted": "preempted", "aborted": "failed", "cancelled": "failed",
                            "rejected": "failed", "timeout": "failed", "unavailable": "failed"})
                nxt_task = f"STEP_{t + 2}" if t < LEAVES // 4 - 1 else "succeeded"
                smach.StateMachine.add(f"STEP_{t + 1}", task, transitions={
                    "succeeded": nxt_task, "failed": nxt_task, "preempted": "preempted"})
        return plan

    for _ in range(20):  # warm up
        raw_once()
    raw: list[float] = []
    plan_per_leaf: list[float] = []
    events: list[Any] = []
    for _ in range(ROUNDS):
        raw += [raw_once() for _ in range(LEAVES)]
        machine = plan_machine()
        inst = instrument(machine, events.append, root_path="PLAN")
        started = time.perf_counter()
        outcome = machine.execute(smach.UserData())
        plan_per_leaf.append((time.perf_counter() - started) / LEAVES)
        inst.remove()
        if outcome != "succeeded":
            raise SystemExit(f"the bench plan ended {outcome}")
    raw_ms = statistics.median(raw) * 1000
    leaf_ms = statistics.median(plan_per_leaf) * 1000
    executor.shutdown(timeout_sec=2.0)
    ctx.destroy()
    server.destroy()
    client_node.destroy_node()
    server_node.destroy_node()
    rclpy.try_shutdown(context=context)
    return leaf_ms - raw_ms, raw_ms


def delivery_wall() -> float:
    from scenarios.nodes import running
    from scenarios.rosclient import ExecutorClient

    scenario = ROOT / "tests" / "scenarios" / "exec_cancel.yaml"  # robot at the waiting pose, coke on the table
    with running(("sim_bridge.simulator_node", {"scenario": str(scenario)}),
                 ("gpsr_smach.node.executor_node", {"use_sim_time": True, "introspection": False})):
        client = ExecutorClient("bench_client")
        try:
            if not client.wait_ready(60.0):
                raise SystemExit("the simulator or executor node did not come up")
            client.stage(reset=True, clear_faults=True, objects=["coke=kitchen_table"], people=["anna=kitchen"],
                         robot_place="waiting_pose")
            started = time.perf_counter()
            run = client.execute(DELIVERY, timeout=600.0)
            wall = time.perf_counter() - started
            if run.summary.get("outcome") != "succeeded":
                print(f"warning: the delivery command ended {run.summary.get('outcome')}", file=sys.stderr)
            return wall
        finally:
            client.close()


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--json", action="store_true", help="print one JSON object of the figures")
    parser.add_argument("--no-sim", action="store_true", help="skip the simulated delivery command")
    args = parser.parse_args()
    added, raw = leaf_overhead()
    figures: dict[str, float | None] = {"added_ms_per_leaf": round(added, 3), "raw_round_trip_ms": round(raw, 3),
                                        "delivery_command_wall_s": None if args.no_sim else round(delivery_wall(), 3)}
    if args.json:
        print(json.dumps(figures))
    else:
        print(f"{'figure':<28}{'value':>10}")
        print(f"{'raw_round_trip_ms':<28}{figures['raw_round_trip_ms']:>10}")
        print(f"{'added_ms_per_leaf':<28}{figures['added_ms_per_leaf']:>10}   (target <= 1.5)")
        print(f"{'delivery_command_wall_s':<28}{str(figures['delivery_command_wall_s']):>10}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
