"""Plain rclpy clients for the simulator's actions, services and topics (bounded waits), and the
simulator node as a child process."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import threading
import time
from typing import Any

import rclpy
from rclpy.executors import MultiThreadedExecutor
from rclpy.node import Node
from sensor_msgs.msg import Image
from std_msgs.msg import String

from gpsr_interfaces.srv import GetGroundTruth, Stage
from gpsr_smach.node.service_calls import call_again
from sim_bridge.skills.servers import ACTION_TYPES, fill
from sim_bridge.topics import OPERATOR_SPEECH_TOPIC, ROBOT_SPEECH_TOPIC, speech_qos
from states.action_client import GoalSafeActionClient


class SimulatorProcess:
    """The `simulator` node in a child process."""

    def __init__(self, args: list[str]):
        self.args = args
        self.start()

    def start(self) -> None:
        env = dict(os.environ)
        self.proc = subprocess.Popen([sys.executable, "-m", "sim_bridge.simulator_node", "--ros-args", *self.args],
                                     env=env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)

    def stop(self, bound: float = 10.0) -> int:
        if self.proc.poll() is None:
            self.proc.send_signal(signal.SIGINT)
            try:
                self.proc.wait(timeout=bound)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait(timeout=5)
        return self.proc.returncode


class SimClient:
    """An rclpy node with one action client per skill, the two services, and speech/camera logs."""

    def __init__(self) -> None:
        if not rclpy.ok():
            rclpy.init()
        self.node = Node(f"sim_test_client_{os.getpid()}")
        self.actions = {name: GoalSafeActionClient(self.node, t, f"/gpsr/skills/{name}") for name, t in ACTION_TYPES.items()}
        self.truth_cli = self.node.create_client(GetGroundTruth, "/gpsr/sim/ground_truth")
        self.stage_cli = self.node.create_client(Stage, "/gpsr/sim/stage")
        self.speech: list[dict[str, Any]] = []
        self.frames = 0
        self.node.create_subscription(String, ROBOT_SPEECH_TOPIC, self._speech, speech_qos())
        self.node.create_subscription(String, OPERATOR_SPEECH_TOPIC, self._speech, speech_qos())
        self.node.create_subscription(Image, "/gpsr/camera/image", self._frame, 5)
        self.executor = MultiThreadedExecutor(num_threads=4)
        self.executor.add_node(self.node)
        self.thread = threading.Thread(target=self.executor.spin, daemon=True)
        self.thread.start()

    def _speech(self, msg: String) -> None:
        self.speech.append(json.loads(msg.data))

    def _frame(self, msg: Image) -> None:
        self.frames += 1

    def wait_ready(self, timeout: float) -> bool:
        end = time.monotonic() + timeout
        for client in [*self.actions.values()]:
            if not client.wait_for_server(timeout_sec=max(0.1, end - time.monotonic())):
                return False
        return self.stage_cli.wait_for_service(timeout_sec=max(0.1, end - time.monotonic())) and \
            self.truth_cli.wait_for_service(timeout_sec=max(0.1, end - time.monotonic()))

    @staticmethod
    def _wait(future: Any, timeout: float) -> Any:
        end = time.monotonic() + timeout
        while not future.done():
            if time.monotonic() > end:
                raise TimeoutError("no answer in time")
            time.sleep(0.002)
        return future.result()

    def send(self, skill: str, **fields: Any) -> Any:
        """Send a goal; returns the accepted goal handle."""
        goal = fill(ACTION_TYPES[skill].Goal(), fields)
        handle = self._wait(self.actions[skill].send_goal_async(goal), 10.0)
        assert handle.accepted
        return handle

    def result(self, handle: Any, timeout: float = 30.0) -> Any:
        return self._wait(handle.get_result_async(), timeout).result

    def call(self, skill: str, timeout: float = 30.0, **fields: Any) -> Any:
        return self.result(self.send(skill, **fields), timeout)

    def cancel(self, handle: Any) -> None:
        self._wait(handle.cancel_goal_async(), 10.0)

    def stage(self, **fields: Any) -> tuple[bool, str]:
        req = Stage.Request()
        for k, v in fields.items():
            setattr(req, k, v)
        res = call_again(self.stage_cli, req, self._wait, 8.0)
        return res.success, res.message

    def truth(self) -> Any:
        return call_again(self.truth_cli, GetGroundTruth.Request(), self._wait, 8.0)

    def entity(self, name: str) -> Any:
        for e in self.truth().entities:
            if e.name == name:
                return e
        return None

    def close(self) -> None:
        self.executor.shutdown(timeout_sec=2.0)
        self.node.destroy_node()
        rclpy.try_shutdown()
