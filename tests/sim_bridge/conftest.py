"""Fixtures for the simulator tests: ROS kept on loopback in a domain of its own, the simulator
node in a child process (ended with SIGINT, then SIGKILL), and an rclpy client."""

from __future__ import annotations

import os

from gpsr_smach.node.ros_env import use_local_ros_env

use_local_ros_env()
os.environ.setdefault("ROS_DOMAIN_ID", str(60 + os.getpid() % 10))

import sys  # noqa: E402
from collections.abc import Iterator  # noqa: E402
from pathlib import Path  # noqa: E402

import pytest  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parent))

from sim_rosclient import SimClient, SimulatorProcess  # noqa: E402


# Module scope, not session: a simulator left running serves /gpsr/skills/* in this ROS
# domain and answers the goals of later test packages' fake servers too.
@pytest.fixture(scope="module")
def simulator() -> Iterator[SimulatorProcess]:
    proc = SimulatorProcess(["-p", "seed:=3"])
    try:
        yield proc
    finally:
        proc.stop()


@pytest.fixture(scope="module")
def client(simulator: SimulatorProcess) -> Iterator[SimClient]:
    c = SimClient()
    try:
        assert c.wait_ready(30.0), "the simulator's servers did not come up"
        yield c
    finally:
        c.close()


@pytest.fixture
def sim(client: SimClient) -> SimClient:
    """The client, with the world reset and faults cleared before the test."""
    ok, message = client.stage(reset=True, clear_faults=True, scripts_yaml="{operator: {}}")
    assert ok, message
    return client
