"""Step mode over ROS: an executor started with ``step_mode:=true`` pauses its plan before the
first state; ``/gpsr/executor/step`` steps one state at a time (the waiting state changes) and
"run" lets the plan go on to its end."""

from __future__ import annotations

import time
from pathlib import Path
from typing import Any

import pytest

pytest.importorskip("rclpy")
pytest.importorskip("pybullet")

from .nodes import running  # noqa: E402
from .rosclient import ExecutorClient  # noqa: E402

HERE = Path(__file__).parent
pytestmark = pytest.mark.timeout(300)


def step(client: ExecutorClient, srv: Any, command: str) -> Any:
    from gpsr_interfaces.srv import StepControl  # type: ignore[attr-defined]

    return client._wait(srv.call_async(StepControl.Request(command=command)), 10.0)


def wait_waiting(client: ExecutorClient, srv: Any, not_this: str = "", timeout: float = 30.0) -> str:
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        reply = step(client, srv, "status")
        if reply.next_state and reply.next_state != not_this:
            return str(reply.next_state)
        time.sleep(0.05)
    raise AssertionError(f"no state waited after {not_this!r}")


def test_pause_step_and_run() -> None:
    from gpsr_interfaces.srv import StepControl  # type: ignore[attr-defined]

    sim = {"scenario": str(HERE / "sim_fetch_coke.yaml"), "use_sim_time": False}
    exe = {"use_sim_time": True, "step_mode": True, "introspection": False}
    with running(("sim_bridge.simulator_node", sim), ("gpsr_smach.node.executor_node", exe)) as nodes:
        client = ExecutorClient("step_client")
        try:
            srv = client.node.create_client(StepControl, "/gpsr/executor/step")
            assert client.wait_ready(60.0) and srv.wait_for_service(timeout_sec=30.0), nodes[1].output()[-3000:]
            handle, run = client.send("go to the kitchen")
            assert run.accepted
            first = wait_waiting(client, srv)
            assert first.startswith("PLAN/")
            time.sleep(1.0)
            assert step(client, srv, "status").next_state == first  # paused: nothing moves on its own
            seen = [first]
            for _ in range(3):
                reply = step(client, srv, "step")
                assert reply.success and reply.paused
                seen.append(wait_waiting(client, srv, not_this=seen[-1]))
            assert len(set(seen)) == len(seen), seen
            reply = step(client, srv, "run")
            assert reply.success and not reply.paused
            client.result(handle, run, timeout=120.0)
            assert run.summary.get("outcome") == "succeeded", run.summary
            assert not step(client, srv, "jump").success
        finally:
            client.close()
