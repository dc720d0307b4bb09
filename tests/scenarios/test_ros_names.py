"""The README's table of ROS names is what the running simulator and executor offer: every
documented topic, service and action is in the graph with the documented type."""

from __future__ import annotations

import re
import time
from pathlib import Path

import pytest

rclpy = pytest.importorskip("rclpy")
pytest.importorskip("pybullet")

from .nodes import report, running  # noqa: E402

README = Path(__file__).resolve().parents[2] / "README.md"
ROW = re.compile(r"^\| `(/[^`]+)` \| (topic|service|action) \| ([^|]+) \| ([^|]+) \|$")


def documented() -> list[tuple[str, str, str, str]]:
    """(name, kind, type, served by) of every row of the README's ROS names table."""
    rows = [m.groups() for m in map(ROW.match, README.read_text().splitlines()) if m]
    return [(n, k, t.strip(), s.strip()) for n, k, t, s in rows]


def type_name(cell: str) -> str:
    """The bare type name a README cell gives ("`std_msgs/String` (JSON)" → "String")."""
    found = re.search(r"`([^`]+)`", cell)
    assert found, f"no type in {cell!r}"
    return found.group(1).split("/")[-1]


def test_the_table_is_there() -> None:
    rows = documented()
    assert len(rows) >= 20
    assert {k for _, k, _, _ in rows} == {"topic", "service", "action"}


def test_the_graph_offers_every_documented_name() -> None:
    # the session topic exists in session mode only
    wanted = [r for r in documented() if "session mode" not in r[3]]
    sim = {"arena": "leipzig_2016", "use_sim_time": False}
    exe = {"arena": "leipzig_2016", "use_sim_time": True, "trace_enabled": False}
    with running(("sim_bridge.simulator_node", sim), ("gpsr_smach.node.executor_node", exe)) as nodes:
        context = rclpy.Context()
        rclpy.init(context=context)
        node = rclpy.create_node("ros_names_test", context=context)
        try:
            missing: list[str] = []
            deadline = time.monotonic() + 60.0
            while time.monotonic() < deadline:
                topics = {n: {t.split("/")[-1] for t in ts} for n, ts in node.get_topic_names_and_types()}
                services = {n: {t.split("/")[-1] for t in ts} for n, ts in node.get_service_names_and_types()}
                missing = []
                for name, kind, cell, _ in wanted:
                    want = type_name(cell)
                    if kind == "topic":
                        ok = want in topics.get(name, set())
                    elif kind == "service":
                        ok = want in services.get(name, set())
                    else:  # an action is its goal service (and the rest) under _action/
                        ok = f"{want}_SendGoal" in services.get(f"{name}/_action/send_goal", set())
                    if not ok:
                        missing.append(f"{kind} {name} ({want})")
                if not missing:
                    break
                time.sleep(0.5)
            assert not missing, "not in the graph: " + ", ".join(missing) + "\n" + report(nodes)
        finally:
            node.destroy_node()
            rclpy.try_shutdown(context=context)
