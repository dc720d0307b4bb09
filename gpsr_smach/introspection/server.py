"""ROS 2 introspection server: what smach_ros's IntrospectionServer is to smach.

For every container of a machine tree it publishes

* ``<prefix>/smach/container_structure`` (``gpsr_interfaces/SmachContainerStructure``):
  children, internal transitions and container outcomes — when the container
  starts and periodically;
* ``<prefix>/smach/container_status`` (``gpsr_interfaces/SmachContainerStatus``):
  initial and active states and the userdata as a JSON object (not a pickle:
  any client can read it; values JSON cannot hold are sent as repr strings)
  — on every start, transition and termination, and periodically;

and serves ``<prefix>/smach/set_initial_state`` (``gpsr_interfaces/SetInitialState``)
to choose a container's initial state and seed its userdata before it runs.

It uses only smach's public API, so it serves either backend. The server
does not spin: the node's executor runs its timer and service; the machine's
own callbacks publish from the machine's threads (rclpy publishers are
thread-safe).
"""

from __future__ import annotations

import dataclasses
import json
import math
import threading
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import rclpy.node
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile

import smach_compat as smach

# mypy sees the source tree's gpsr_interfaces/ (no Python in it), not the built package.
from gpsr_interfaces.msg import (  # type: ignore[attr-defined]
    SmachContainerStatus,
    SmachContainerStructure,
)
from gpsr_interfaces.srv import SetInitialState  # type: ignore[attr-defined]

from .tree import edges_of, outcomes_of, walk

__all__ = ["IntrospectionServer", "userdata_to_json", "to_jsonable"]

STRUCTURE_TOPIC = "smach/container_structure"
STATUS_TOPIC = "smach/container_status"
SET_INITIAL_STATE_SERVICE = "smach/set_initial_state"


def to_jsonable(value: Any, depth: int = 0) -> Any:
    """``value`` as plain JSON data; what JSON cannot hold becomes its repr."""
    if value is None or isinstance(value, bool | int | str):
        return value
    if isinstance(value, float):
        return value if math.isfinite(value) else repr(value)
    if depth < 16:
        if dataclasses.is_dataclass(value) and not isinstance(value, type):
            # plan data (a pose, an object search) reads better as its fields than as a repr
            return {f.name: to_jsonable(getattr(value, f.name), depth + 1) for f in dataclasses.fields(value)}
        if isinstance(value, Mapping):
            return {str(k): to_jsonable(v, depth + 1) for k, v in value.items()}
        if isinstance(value, list | tuple):
            return [to_jsonable(v, depth + 1) for v in value]
    return repr(value)


def userdata_to_json(userdata: Any) -> str:
    """A container's userdata as one JSON object (read while it may be running)."""
    data: dict[str, Any] = {}
    for key in list(userdata.keys()):
        try:
            data[str(key)] = to_jsonable(userdata[key])
        except Exception as ex:  # noqa: BLE001 - a key removed meanwhile, a failing repr
            data[str(key)] = f"<unreadable: {ex!r}>"
    return json.dumps(data, sort_keys=True)


def _running(container: Any) -> bool:
    """Whether a container runs now. Upstream smach has ``is_running`` on state machines
    only; for its other containers, active states tell."""
    is_running = getattr(container, "is_running", None)
    if callable(is_running):
        return bool(is_running())
    return any(str(s) != "None" for s in container.get_active_states())


def _join(prefix: str, name: str) -> str:
    prefix = prefix.rstrip("/")
    return f"{prefix}/{name}" if prefix else name


@dataclass
class _ContainerReporter:
    """Callbacks registered on one container; inert once ``server`` is None (set under the
    server's lock by :meth:`IntrospectionServer.detach`, so nothing is published after it)."""

    path: str
    server: IntrospectionServer | None

    def on_start(self, ud: Any, initial_states: Any, *args: Any) -> None:
        server = self.server
        if server is not None:
            server._report(self, "started", structure=True)

    def on_transition(self, ud: Any, active_states: Any, *args: Any) -> None:
        server = self.server
        if server is not None:
            server._report(self, f"transition to {list(active_states)}")

    def on_termination(self, ud: Any, terminal_states: Any, outcome: Any, *args: Any) -> None:
        server = self.server
        if server is not None:
            server._report(self, f"terminated with '{outcome}'")


class IntrospectionServer:
    """Publish a machine tree's structure and status over ROS 2.

    ``root_path`` names the root container in paths (``SM_ROOT/TASK/...``);
    ``prefix`` goes in front of the topic and service names (the executor node's
    ``/gpsr/executor`` gives ``/gpsr/executor/smach/container_status``). Construct it
    with a machine, call :meth:`start`, and :meth:`stop` before destroying the node.
    A node that runs one machine after another (the executor) starts one server with
    no machine and attaches each plan in turn (:meth:`attach`): its ROS entities are
    created once, because destroying entities while another thread spins the node
    is not safe in rclpy.
    """

    def __init__(
        self,
        node: rclpy.node.Node,
        machine: Any = None,
        root_path: str = "SM_ROOT",
        prefix: str = "",
        period_s: float = 2.0,
        depth: int = 100,
    ) -> None:
        self._node = node
        self._root_path = root_path
        self._machine = machine
        self._containers: dict[str, Any] = (
            {n.path: n.container for n in walk(machine, root_path)} if machine is not None else {})
        self._prefix = prefix
        self._period_s = period_s
        self._reporters: list[_ContainerReporter] = []
        # Held while publishing and while detaching: once detach() returns, nothing of the
        # detached plan is published any more (its callbacks may still run in its threads).
        self._lock = threading.RLock()
        self._started = False
        depth = max(depth, 2 * len(self._containers))
        # Structure is latched, as smach_ros's viewers expect to get it on joining.
        self._structure_qos = QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=depth,
                                         durability=DurabilityPolicy.TRANSIENT_LOCAL)
        self._status_qos = QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=depth)
        self._structure_pub: Any = None
        self._status_pub: Any = None
        self._service: Any = None
        self._timer: Any = None

    @property
    def paths(self) -> list[str]:
        """The container paths served, parents first."""
        return list(self._containers)

    @property
    def topics(self) -> tuple[str, str]:
        return _join(self._prefix, STRUCTURE_TOPIC), _join(self._prefix, STATUS_TOPIC)

    def start(self) -> None:
        """Create publishers, timer and service; serve the machine given at construction."""
        with self._lock:
            if self._started:
                return
            self._started = True
        structure_topic, status_topic = self.topics
        self._structure_pub = self._node.create_publisher(
            SmachContainerStructure, structure_topic, self._structure_qos)
        self._status_pub = self._node.create_publisher(
            SmachContainerStatus, status_topic, self._status_qos)
        self._service = self._node.create_service(
            SetInitialState, _join(self._prefix, SET_INITIAL_STATE_SERVICE),
            self._set_initial_state)
        self._timer = self._node.create_timer(self._period_s, self.publish_all)
        # which smach the node's machines run on (GPSR_SMACH_BACKEND): a log line to check
        self._node.get_logger().info(
            f"SMACH introspection on {structure_topic} and {status_topic}; "
            f"smach backend: {smach.describe_backend()}")
        if self._machine is not None:
            self.attach(self._machine)
        self.publish_all()

    def attach(self, machine: Any) -> None:
        """Serve ``machine`` (instead of the one served so far): hook every container's callbacks."""
        self.detach()
        containers = {n.path: n.container for n in walk(machine, self._root_path)}
        reporters = []
        for path, container in containers.items():
            reporter = _ContainerReporter(path, self)
            # smach cannot unregister callbacks: detach() makes the reporters inert.
            container.register_start_cb(reporter.on_start)
            container.register_transition_cb(reporter.on_transition)
            container.register_termination_cb(reporter.on_termination)
            reporters.append(reporter)
        with self._lock:
            self._machine = machine
            self._containers = containers
            self._reporters = reporters
        self.publish_all()

    def detach(self) -> None:
        """Stop serving the machine attached (the ROS entities stay); when it returns, nothing
        more of that machine is published."""
        with self._lock:
            reporters, self._reporters = self._reporters, []
            self._containers = {}
            self._machine = None
            for reporter in reporters:
                reporter.server = None

    def stop(self) -> None:
        """Stop publishing and destroy what :meth:`start` created."""
        with self._lock:
            if not self._started:
                return
            self._started = False
        self.detach()
        with self._lock:  # no publish is under way once the publishers are taken away
            entities = ((self._timer, self._node.destroy_timer),
                        (self._service, self._node.destroy_service),
                        (self._structure_pub, self._node.destroy_publisher),
                        (self._status_pub, self._node.destroy_publisher))
            self._timer = self._service = self._structure_pub = self._status_pub = None
        for entity, destroy in entities:
            if entity is not None:
                destroy(entity)

    # -- messages -------------------------------------------------------------------
    def _container(self, path: str) -> Any:
        container = self._containers.get(path)
        if container is None:
            raise KeyError(f"no container '{path}' is served")
        return container

    def structure_message(self, path: str) -> SmachContainerStructure:
        container = self._container(path)
        msg = SmachContainerStructure()
        msg.header.stamp = self._node.get_clock().now().to_msg()
        msg.path = path
        msg.children = [str(label) for label in container.get_children()]
        for outcome, source, target in edges_of(container):  # a stable order on either backend
            msg.internal_outcomes.append(outcome)
            msg.outcomes_from.append(source)
            msg.outcomes_to.append(str(target))  # 'None' for unmapped, as smach_ros
        msg.container_outcomes = outcomes_of(container)
        return msg

    def status_message(self, path: str, info: str = "") -> SmachContainerStatus:
        container = self._container(path)
        msg = SmachContainerStatus()
        msg.header.stamp = self._node.get_clock().now().to_msg()
        msg.path = path
        msg.initial_states = [str(s) for s in container.get_initial_states()]
        msg.active_states = [str(s) for s in container.get_active_states()]
        msg.local_data = userdata_to_json(container.userdata)
        msg.info = info
        return msg

    def publish_structure(self, path: str) -> None:
        with self._lock:
            pub = self._structure_pub
            if pub is not None:
                pub.publish(self.structure_message(path))

    def publish_status(self, path: str, info: str = "") -> None:
        with self._lock:
            pub = self._status_pub
            if pub is not None:
                pub.publish(self.status_message(path, info))

    def publish_all(self) -> None:
        """Structure and status of every container (the periodic update)."""
        with self._lock:
            for path in list(self._containers):
                try:
                    self.publish_structure(path)
                    self.publish_status(path, "periodic")
                except Exception as ex:  # noqa: BLE001 - a publish during shutdown must not kill the timer
                    smach.logwarn(f"Introspection publish for '{path}' failed: {ex!r}")

    def _report(self, reporter: _ContainerReporter, info: str, structure: bool = False) -> None:
        """A container callback's message, unless its plan was detached meanwhile. A failed
        publish is logged: it must not end the plan whose callback it runs in."""
        with self._lock:
            if reporter.server is not self:
                return
            try:
                if structure:
                    self.publish_structure(reporter.path)
                self.publish_status(reporter.path, info)
            except Exception as ex:  # noqa: BLE001
                smach.logwarn(f"Introspection publish for '{reporter.path}' failed: {ex!r}")

    # -- service ------------------------------------------------------------------------
    def _set_initial_state(self, request: Any, response: Any) -> Any:
        response.success, response.message = self.set_initial_state(
            request.path, list(request.initial_states), request.local_data)
        return response

    def set_initial_state(self, path: str, initial_states: list[str],
                          local_data: str = "") -> tuple[bool, str]:
        """Apply a set-initial-state request; (success, message) for the caller."""
        container = self._containers.get(path)
        if container is None:
            known = ", ".join(self._containers) or "none: no plan is running"
            return False, f"no container '{path}' (known: {known})"
        if _running(container):
            return False, f"container '{path}' is running; set its initial state before it starts"
        ud = smach.UserData()
        if local_data.strip():
            try:
                data = json.loads(local_data)
            except json.JSONDecodeError as ex:
                return False, f"local_data is not JSON: {ex}"
            if not isinstance(data, dict):
                return False, "local_data must be a JSON object"
            for key, value in data.items():
                ud[str(key)] = value
        children = container.get_children()
        unknown = [s for s in initial_states if s not in children]
        if unknown:
            return False, f"'{path}' has no states {unknown} (children: {list(children)})"
        try:
            container.set_initial_state(initial_states, ud)
        except Exception as ex:  # noqa: BLE001 - e.g. InvalidStateError: report, do not crash
            return False, f"{type(ex).__name__}: {ex}"
        self.publish_status(path, f"initial state set to {initial_states}")
        return True, f"'{path}' starts in {container.get_initial_states()}"
