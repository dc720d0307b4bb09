"""The ROS 2 introspection server, seen by a real rclpy subscriber and service client."""

from __future__ import annotations

import json
import threading
import time
from collections.abc import Callable, Iterator
from dataclasses import dataclass, field
from typing import Any

import pytest

rclpy = pytest.importorskip("rclpy")
from rclpy.executors import MultiThreadedExecutor  # noqa: E402
from rclpy.qos import DurabilityPolicy, QoSProfile  # noqa: E402

import smach_compat as smach  # noqa: E402
from gpsr_interfaces.msg import SmachContainerStatus, SmachContainerStructure  # noqa: E402
from gpsr_interfaces.srv import SetInitialState  # noqa: E402
from gpsr_smach.introspection.server import IntrospectionServer, to_jsonable  # noqa: E402

PREFIX = "/test_introspection"
WAIT_S = 20.0  # bound on every wait (discovery can take seconds)


class Opaque:
    def __repr__(self) -> str:
        return "<Opaque thing>"


class Gate(smach.State):
    """Blocks (bounded) until released, so a status can be seen while it runs."""

    def __init__(self) -> None:
        smach.State.__init__(self, outcomes=["done"], io_keys=["count"])
        self.entered = threading.Event()
        self.release = threading.Event()

    def execute(self, ud: Any) -> str:
        ud.count = ud.count + 1
        self.entered.set()
        self.release.wait(WAIT_S)
        return "done"


class Step(smach.State):
    def __init__(self) -> None:
        smach.State.__init__(self, outcomes=["next"])

    def execute(self, ud: Any) -> str:
        return "next"


@dataclass
class Listener:
    structures: list[Any] = field(default_factory=list)
    statuses: list[Any] = field(default_factory=list)
    lock: threading.Lock = field(default_factory=threading.Lock)

    def keep(self, store: list[Any]) -> Callable[[Any], None]:
        """A subscription callback that appends to ``store`` under the lock."""
        def cb(msg: Any) -> None:
            with self.lock:
                store.append(msg)
        return cb

    def wait_for(self, what: Callable[[], bool]) -> bool:
        deadline = time.monotonic() + WAIT_S
        while time.monotonic() < deadline:
            with self.lock:
                if what():
                    return True
            time.sleep(0.02)
        return False


@pytest.fixture()
def ros() -> Iterator[tuple[Any, Any, MultiThreadedExecutor]]:
    context = rclpy.Context()
    rclpy.init(context=context)
    server_node = rclpy.create_node("introspection_server_test", context=context)
    client_node = rclpy.create_node("introspection_client_test", context=context)
    executor = MultiThreadedExecutor(context=context)
    executor.add_node(server_node)
    executor.add_node(client_node)
    spin = threading.Thread(target=executor.spin, daemon=True)
    spin.start()
    try:
        yield server_node, client_node, executor
    finally:
        executor.shutdown()
        spin.join(10)
        server_node.destroy_node()
        client_node.destroy_node()
        rclpy.try_shutdown(context=context)


def machine() -> tuple[smach.StateMachine, Gate]:
    gate = Gate()
    root = smach.StateMachine(outcomes=["done"])
    root.userdata.count = 0
    root.userdata.opaque = Opaque()
    with root:
        smach.StateMachine.add("FIRST", Step(), {"next": "TASK"})
        task = smach.StateMachine(outcomes=["done"], input_keys=["count"], output_keys=["count"])
        with task:
            smach.StateMachine.add("GATE", gate)
        smach.StateMachine.add("TASK", task)
    return root, gate


def test_jsonable_keeps_json_and_reprs_the_rest() -> None:
    assert to_jsonable({"a": [1, 2.5, None, True], "b": (1,)}) == {"a": [1, 2.5, None, True],
                                                                 "b": [1]}
    assert to_jsonable(Opaque()) == "<Opaque thing>"
    assert to_jsonable(float("nan")) == "nan"
    # plan data: dataclasses by their fields
    from gpsr_smach.recovery import ObjectSearch
    from world_model.arena import Pose2D
    assert to_jsonable(Pose2D(1.0, 2.0, 0.5)) == {"x": 1.0, "y": 2.0, "yaw": 0.5}
    assert to_jsonable(ObjectSearch(["desk", "bed"], 1)) == {"candidates": ["desk", "bed"], "index": 1}


def test_server_publishes_structure_and_status_and_sets_initial_state(ros: Any) -> None:
    server_node, client_node, _ = ros
    root, gate = machine()
    server = IntrospectionServer(server_node, root, root_path="SM_ROOT", prefix=PREFIX,
                                 period_s=0.2)
    heard = Listener()

    latched = QoSProfile(depth=20, durability=DurabilityPolicy.TRANSIENT_LOCAL)
    client_node.create_subscription(SmachContainerStructure, f"{PREFIX}/smach/container_structure",
                                    heard.keep(heard.structures), latched)
    client_node.create_subscription(SmachContainerStatus, f"{PREFIX}/smach/container_status",
                                    heard.keep(heard.statuses), 20)
    server.start()
    try:
        # Structure of both containers, periodically.
        assert heard.wait_for(lambda: {m.path for m in heard.structures} >= {"SM_ROOT",
                                                                             "SM_ROOT/TASK"})
        with heard.lock:
            top = next(m for m in heard.structures if m.path == "SM_ROOT")
        assert list(top.children) == ["FIRST", "TASK"]
        assert sorted(zip(top.internal_outcomes, top.outcomes_from, top.outcomes_to,
                          strict=True)) == [("done", "TASK", "None"), ("next", "FIRST", "TASK")]
        assert list(top.container_outcomes) == ["done"]

        # Set the initial state and seed userdata through the service.
        client = client_node.create_client(SetInitialState, f"{PREFIX}/smach/set_initial_state")
        assert client.wait_for_service(timeout_sec=WAIT_S)

        def call(path: str, states: list[str], data: str) -> Any:
            future = client.call_async(SetInitialState.Request(path=path, initial_states=states,
                                                               local_data=data))
            done = threading.Event()
            future.add_done_callback(lambda _: done.set())
            assert done.wait(WAIT_S)
            return future.result()

        reply = call("SM_ROOT", ["TASK"], json.dumps({"count": 10}))
        assert reply.success, reply.message
        assert root.get_initial_states() == ["TASK"] and root.userdata.count == 10
        assert not call("SM_ROOT/NOPE", [], "").success
        assert not call("SM_ROOT", ["GHOST"], "").success
        assert not call("SM_ROOT", [], "{not json").success

        # Run it: the status shows the active path and the userdata as JSON.
        outcome: list[Any] = []
        run = threading.Thread(target=lambda: outcome.append(root.execute()), daemon=True)
        run.start()
        assert gate.entered.wait(WAIT_S)
        assert heard.wait_for(lambda: any(
            m.path == "SM_ROOT/TASK" and list(m.active_states) == ["GATE"]
            for m in heard.statuses))
        assert heard.wait_for(lambda: any(
            m.path == "SM_ROOT" and list(m.active_states) == ["TASK"] for m in heard.statuses))
        # The periodic status sees the write GATE made (11) while it is still active.
        assert heard.wait_for(lambda: any(
            m.path == "SM_ROOT/TASK" and list(m.active_states) == ["GATE"]
            and json.loads(m.local_data) == {"count": 11} for m in heard.statuses))
        gate.release.set()
        run.join(WAIT_S)
        assert outcome == ["done"]
        assert heard.wait_for(lambda: any(
            m.path == "SM_ROOT" and "terminated" in m.info for m in heard.statuses))
        with heard.lock:
            final = [m for m in heard.statuses if m.path == "SM_ROOT" and "terminated" in m.info]
        assert json.loads(final[-1].local_data) == {"count": 11, "opaque": "<Opaque thing>"}
    finally:
        server.stop()


def marker_machine() -> smach.StateMachine:
    """A plan told apart from :func:`machine` by its one child's name."""
    root = smach.StateMachine(outcomes=["next"])
    with root:
        smach.StateMachine.add("MARKER", Step())
    return root


def test_one_server_serves_plan_after_plan_and_keeps_its_entities(ros: Any) -> None:
    """The executor's way: one server for the node's life, each plan attached in turn; the
    publishers stay (destroying entities while the node spins is what rclpy cannot take)."""
    server_node, client_node, _ = ros
    server = IntrospectionServer(server_node, root_path="PLAN", prefix=PREFIX, period_s=0.1)
    heard = Listener()

    client_node.create_subscription(SmachContainerStructure, f"{PREFIX}/smach/container_structure",
                                    heard.keep(heard.structures),
                                    QoSProfile(depth=500, durability=DurabilityPolicy.TRANSIENT_LOCAL))
    client_node.create_subscription(SmachContainerStatus, f"{PREFIX}/smach/container_status",
                                    heard.keep(heard.statuses), QoSProfile(depth=500))
    server.start()
    try:
        assert server.paths == []
        publishers = list(server_node.publishers)
        # the subscriber hears the server before the plans run (status is not latched)
        assert heard.wait_for(lambda: server_node.count_subscribers(f"{PREFIX}/smach/container_status") > 0)
        for _ in range(2):
            root, gate = machine()
            server.attach(root)
            assert server.paths == ["PLAN", "PLAN/TASK"]
            gate.release.set()
            assert root.execute() == "done"
            server.detach()
            assert server.paths == []
        assert list(server_node.publishers) == publishers  # nothing created or destroyed per plan
        # once detached, the old plan's callbacks are inert: running it again publishes nothing
        assert root.execute() == "done"
        # A marker plan, attached last: every message published before it has arrived once its
        # own has (each topic delivers in order), so the counts below are final.
        server.attach(marker_machine())
        assert heard.wait_for(lambda: any(list(m.children) == ["MARKER"] for m in heard.structures))
        assert heard.wait_for(lambda: any(m.path == "PLAN" and list(m.initial_states) == ["MARKER"]
                                          for m in heard.statuses))
        with heard.lock:
            started = [m for m in heard.statuses if m.path == "PLAN" and m.info == "started"]
            ended = [m for m in heard.statuses if m.path == "PLAN" and m.info.startswith("terminated")]
        assert len(started) == 2 and len(ended) == 2, [m.info for m in heard.statuses]
    finally:
        server.stop()
