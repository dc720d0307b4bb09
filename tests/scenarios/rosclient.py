"""A test-side ROS client of the executor and simulator nodes: run a command (with feedback
and cancel), read the simulation truth, stage the world. Every wait is bounded."""

from __future__ import annotations

import json
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import rclpy
from rclpy.executors import MultiThreadedExecutor
from rclpy.qos import QoSProfile
from std_msgs.msg import String
from std_srvs.srv import Trigger

from gpsr_interfaces.action import ExecuteCommand  # type: ignore[attr-defined]
from gpsr_interfaces.msg import ExecutorStatus  # type: ignore[attr-defined]
from gpsr_interfaces.srv import GetGroundTruth, Stage  # type: ignore[attr-defined]
from gpsr_smach.node.executor_node import FEEDBACK_DEPTH
from gpsr_smach.node.service_calls import call_again
from sim_bridge.topics import ROBOT_SPEECH_TOPIC, speech_qos
from states.action_client import GoalSafeActionClient


@dataclass
class CommandRun:
    """What one command goal gave: accepted?, the summary, feedback paths, speech heard."""

    accepted: bool
    summary: dict[str, Any] = field(default_factory=dict)
    status: int = 0
    feedback: list[str] = field(default_factory=list)
    result: Any = None


class ExecutorClient:
    """One rclpy context with clients of /gpsr/execute_command and the simulator's services."""

    def __init__(self, name: str = "scenario_client") -> None:
        self.context = rclpy.Context()
        rclpy.init(context=self.context)
        self.node = rclpy.create_node(name, context=self.context)
        self.action = GoalSafeActionClient(self.node, ExecuteCommand, "/gpsr/execute_command",
                                           feedback_sub_qos_profile=QoSProfile(depth=FEEDBACK_DEPTH))
        self.truth = self.node.create_client(GetGroundTruth, "/gpsr/sim/ground_truth")
        self.stage_srv = self.node.create_client(Stage, "/gpsr/sim/stage")
        self.forget_srv = self.node.create_client(Trigger, "/gpsr/executor/forget")
        self.robot_speech: list[str] = []
        self.statuses: list[Any] = []
        self._speech_sub = self.node.create_subscription(String, ROBOT_SPEECH_TOPIC, self._on_speech, speech_qos())
        self.node.create_subscription(ExecutorStatus, "/gpsr/executor/status",
                                      lambda m: self.statuses.append(m), 50)
        self.executor = MultiThreadedExecutor(num_threads=4, context=self.context)
        self.executor.add_node(self.node)
        self._spinner = threading.Thread(target=self.executor.spin, daemon=True)
        self._spinner.start()

    def _on_speech(self, msg: Any) -> None:
        try:
            self.robot_speech.append(str(json.loads(msg.data).get("text", "")))
        except (ValueError, AttributeError):
            self.robot_speech.append(str(msg.data))

    def wait_ready(self, timeout: float = 30.0, new_goal_server: bool = False) -> bool:
        deadline = time.monotonic() + timeout
        if new_goal_server:  # the old executor's server may still be in the graph for a moment
            while self.action.server_is_ready() and time.monotonic() < deadline:
                time.sleep(0.05)
        while time.monotonic() < deadline:
            # and the robot's speech is heard: a command said at once must not be missed
            if self.action.server_is_ready() and self.truth.service_is_ready() and self.stage_srv.service_is_ready() \
                    and self._speech_sub.get_publisher_count() > 0:
                return True
            time.sleep(0.1)
        return False

    def _wait(self, future: Any, timeout: float, alive: Callable[[], bool] | None = None) -> Any:
        """The future's result within ``timeout`` wall seconds; gives up early (RuntimeError)
        when ``alive`` says a node the answer depends on has exited."""
        event = threading.Event()
        future.add_done_callback(lambda _f: event.set())
        deadline = time.monotonic() + timeout
        while not event.wait(min(1.0, max(0.0, deadline - time.monotonic()))):
            if alive is not None and not alive():
                raise RuntimeError("a node exited before it answered")
            if time.monotonic() >= deadline:
                raise TimeoutError(f"no answer within {timeout} s")
        return future.result()

    def send(self, text: str, timeout: float = 10.0,
             on_feedback: Callable[[str], None] | None = None,
             accept_unsure: bool = False) -> tuple[Any, CommandRun]:
        run = CommandRun(False)

        def fb(msg: Any) -> None:
            run.feedback.append(msg.feedback.active_path)
            if on_feedback is not None:
                on_feedback(msg.feedback.active_path)
        handle = self._wait(self.action.send_goal_async(ExecuteCommand.Goal(text=text, accept_unsure=accept_unsure),
                                                            feedback_callback=fb),
                            timeout)
        run.accepted = bool(handle.accepted)
        return handle, run

    def result(self, handle: Any, run: CommandRun, timeout: float = 600.0,
               alive: Callable[[], bool] | None = None) -> CommandRun:
        response = self._wait(handle.get_result_async(), timeout, alive)
        run.status = response.status
        run.result = response.result
        run.summary = json.loads(response.result.summary_json) if response.result.summary_json else {}
        return run

    def execute(self, text: str, timeout: float = 600.0, accept_unsure: bool = False) -> CommandRun:
        handle, run = self.send(text, accept_unsure=accept_unsure)
        if not run.accepted:
            return run
        return self.result(handle, run, timeout)

    def ground_truth(self, timeout: float = 15.0) -> Any:
        return call_again(self.truth, GetGroundTruth.Request(), self._wait, timeout / 3)

    def stage(self, timeout: float = 30.0, **fields: Any) -> Any:
        req = Stage.Request()
        for k, v in fields.items():
            setattr(req, k, v)
        return call_again(self.stage_srv, req, self._wait, timeout / 3)

    def forget(self, timeout: float = 30.0) -> Any:
        """The executor drops what it learnt (back to the arena's priors): a world staged anew
        is a new world to it, as to an executor just started."""
        if not self.forget_srv.wait_for_service(timeout_sec=timeout):
            raise TimeoutError(f"no /gpsr/executor/forget within {timeout} s")
        return self._wait(self.forget_srv.call_async(Trigger.Request()), timeout)

    def robot_pose(self) -> tuple[float, float, float]:
        """Where the simulated robot truly is: x, y, yaw."""
        truth = self.ground_truth()
        body = next(e for e in truth.entities if e.name == "robot")
        return float(body.x), float(body.y), float(body.yaw)

    def close(self) -> None:
        self.executor.shutdown(timeout_sec=2.0)
        self.action.destroy()
        self.node.destroy_node()
        rclpy.try_shutdown(context=self.context)
        self._spinner.join(timeout=2.0)
