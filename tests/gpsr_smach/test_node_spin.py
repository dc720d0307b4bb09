"""The executor's and the simulator's spin loops outlive a callback that raises: rclpy's own
spin ends at the first exception, and a node whose spin thread ended answers nothing more."""

from __future__ import annotations

import threading
from collections.abc import Callable
from typing import Any

import pytest

rclpy = pytest.importorskip("rclpy")
from rclpy.executors import MultiThreadedExecutor  # noqa: E402

from gpsr_smach.node.executor_node import spin as executor_spin  # noqa: E402
from sim_bridge.simulator_node import spin as simulator_spin  # noqa: E402

SPINS: dict[str, Callable[[MultiThreadedExecutor, Any], None]] = {
    "executor": lambda executor, _node: executor_spin(executor),
    "simulator": simulator_spin,
}


@pytest.mark.parametrize("which", sorted(SPINS))
def test_spin_goes_on_after_a_callback_raises(which: str) -> None:
    context = rclpy.Context()
    rclpy.init(context=context)
    node = rclpy.create_node(f"spin_test_{which}", context=context)
    executor = MultiThreadedExecutor(num_threads=2, context=context)
    executor.add_node(node)
    calls: list[int] = []
    later = threading.Event()

    def tick() -> None:
        calls.append(1)
        if len(calls) == 1:
            raise RuntimeError("a broken callback")
        later.set()
    node.create_timer(0.05, tick)
    spinner = threading.Thread(target=SPINS[which], args=(executor, node), daemon=True)
    spinner.start()
    try:
        assert later.wait(10.0), "the node stopped spinning after the callback raised"
        assert spinner.is_alive()
    finally:
        executor.shutdown(timeout_sec=2.0)
        spinner.join(5.0)
        node.destroy_node()
        rclpy.try_shutdown(context=context)
    assert not spinner.is_alive(), "the spin loop did not end with its executor"
