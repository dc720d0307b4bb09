"""A torn-down rig leaves the ROS graph: its fake skill servers must not outlive their test,
or later tests in the same process and domain meet skill servers that never answer."""

from __future__ import annotations

import time

import pytest

rclpy = pytest.importorskip("rclpy")

from .conftest import _rig_attempt  # noqa: E402

pytestmark = pytest.mark.timeout(90)
NAVIGATE_GOAL_SERVICE = "/gpsr/skills/navigate/_action/send_goal"


def _servers_seen(node: object) -> bool:
    return any(name == NAVIGATE_GOAL_SERVICE for name, _ in node.get_service_names_and_types())  # type: ignore[attr-defined]


def _wait(condition: object, bound: float) -> bool:
    deadline = time.monotonic() + bound
    while time.monotonic() < deadline:
        if condition():  # type: ignore[operator]
            return True
        time.sleep(0.1)
    return False


def test_a_torn_down_rig_leaves_no_skill_server_behind() -> None:
    context = rclpy.Context()
    rclpy.init(context=context)
    probe = rclpy.create_node("rig_teardown_probe", context=context)
    try:
        with _rig_attempt() as built:
            assert not isinstance(built, list), f"skill servers not discovered: {built}"
            # the probe sees the rig's servers first, so "gone" below is not "never seen"
            assert _wait(lambda: _servers_seen(probe), 30.0), "the probe never saw the rig's servers"
        assert _wait(lambda: not _servers_seen(probe), 30.0), \
            "the rig's navigate server is still in the graph after its teardown"
    finally:
        probe.destroy_node()
        rclpy.try_shutdown(context=context)
        context.destroy()
