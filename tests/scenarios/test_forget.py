"""``/gpsr/executor/forget``: after the world is staged anew, the robot drops the last
command's beliefs. Without it the robot still believes it holds the coke it took before, so
taking it again is "already done" and nothing is grasped (the evaluation's stale-belief
failures); with it the same command runs again."""

from __future__ import annotations

from pathlib import Path

import pytest

pytest.importorskip("rclpy")
pytest.importorskip("pybullet")

from .nodes import running  # noqa: E402
from .rosclient import ExecutorClient  # noqa: E402

HERE = Path(__file__).parent
pytestmark = pytest.mark.timeout(300)
TAKE = "take the coke from the kitchen table"


def test_forget_after_staging() -> None:
    sim = {"scenario": str(HERE / "sim_fetch_coke.yaml"), "use_sim_time": False}
    exe = {"use_sim_time": True, "introspection": False}
    with running(("sim_bridge.simulator_node", sim), ("gpsr_smach.node.executor_node", exe)) as nodes:
        client = ExecutorClient("forget_client")
        try:
            assert client.wait_ready(60.0), nodes[1].output()[-3000:]
            assert nodes[1].wait_pose_belief(0), "the executor never heard the robot's pose"
            first = client.execute(TAKE, timeout=120.0)
            assert first.summary["outcome"] == "succeeded", first.summary
            assert client.ground_truth().robot_holding == "coke"

            restage = {"reset": True, "objects": ["coke=kitchen_table"], "robot_place": "waiting_pose"}
            assert client.stage(**restage).success
            stale = client.execute(TAKE, timeout=120.0)
            # it believes it holds the coke: the task is already done, and nothing is grasped
            assert client.ground_truth().robot_holding == "", stale.summary

            assert client.stage(**restage).success
            # the staging moved the robot: the executor must hear it, or "already there"
            # skips the drive from a pose it no longer has
            x, y, _ = client.robot_pose()
            assert nodes[1].wait_pose_belief_at(x, y)
            reply = client.forget()
            assert reply.success, reply.message
            again = client.execute(TAKE, timeout=120.0)
            assert again.summary["outcome"] == "succeeded", again.summary
            assert client.ground_truth().robot_holding == "coke"
        finally:
            client.close()
