"""Start the simulator and executor nodes as child processes for scenario tests, with the
test session's ROS domain, discovery on loopback, and SIGINT-then-SIGKILL on the way out."""

from __future__ import annotations

import math
import os
import signal
import subprocess
import sys
import tempfile
import time
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any

from gpsr_smach.node.ros_env import local_ros_env
from gpsr_smach.tracing.executor_bridge import last_pose_belief, pose_beliefs

ROOT = Path(__file__).resolve().parents[2]


def ros_env() -> dict[str, str]:
    env = local_ros_env()
    env.setdefault("ROS_DOMAIN_ID", str(70 + os.getpid() % 10))
    env["PYTHONUNBUFFERED"] = "1"
    return env


def _args(params: dict[str, Any]) -> list[str]:
    out = ["--ros-args"]
    for k, v in params.items():
        value = str(v).lower() if isinstance(v, bool) else str(v)
        out += ["-p", f"{k}:={value}"]
    return out



class Node:
    """One child process, its output in a temporary file (read by `output`)."""

    def __init__(self, module: str, params: dict[str, Any]) -> None:
        self.module = module
        self.log = tempfile.NamedTemporaryFile("w+", prefix=module.split(".")[-1] + "_", suffix=".log",
                                               delete=False)
        # the files this harness chose, removed by `remove_files` (a test that names its own
        # trace or events file keeps it)
        self._made = [self.log.name]
        base = Path(self.log.name)
        if module == "gpsr_smach.node.executor_node" and not {"trace", "trace_enabled"} & set(params):
            # tracing is on by default: the trace goes beside the log, not into the checkout
            params = {**params, "trace": str(base.with_suffix(".rrd"))}
            self._made.append(params["trace"])
        if module == "gpsr_smach.node.executor_node" and not params.get("events_log"):
            # the executor's events (JSON lines) beside the log: the runner reads its pose beliefs
            params = {**params, "events_log": str(base.with_suffix(".events.jsonl"))}
            self._made.append(params["events_log"])
        self.trace = params.get("trace")
        self.events = str(params.get("events_log") or "")
        self.proc = subprocess.Popen([sys.executable, "-m", module, *_args(params)], cwd=ROOT, env=ros_env(),
                                     stdout=self.log, stderr=subprocess.STDOUT, text=True)

    def output(self) -> str:
        return Path(self.log.name).read_text(errors="replace")

    def pose_beliefs(self) -> int:
        """How many times the executor's belief of the robot's pose changed (0 for other nodes,
        or before its events log exists)."""
        return pose_beliefs(self.events) if self.events else 0

    def wait_pose_belief(self, before: int, timeout: float = 60.0) -> bool:
        """Wait (bounded) until the executor's belief of the robot's pose changed more often
        than ``before`` times; whether it did."""
        deadline = time.monotonic() + timeout
        while self.pose_beliefs() <= before:
            if time.monotonic() >= deadline or not self.alive():
                return False
            time.sleep(0.02)
        return True

    def wait_pose_belief_at(self, x: float, y: float, timeout: float = 60.0, tolerance: float = 0.1) -> bool:
        """Wait (bounded) until the executor believes the robot within ``tolerance`` metres of
        (x, y) (where a staging put it); whether it does."""
        deadline = time.monotonic() + timeout
        while True:
            belief = last_pose_belief(self.events) if self.events else None
            if belief is not None and math.dist(belief, (x, y)) <= tolerance:
                return True
            if time.monotonic() >= deadline or not self.alive():
                return False
            time.sleep(0.02)

    def alive(self) -> bool:
        return self.proc.poll() is None

    def dump_stacks(self) -> None:
        """Ask the node to print every thread's stack into its log (it registers SIGUSR1)."""
        if self.alive():
            self.proc.send_signal(signal.SIGUSR1)

    @property
    def name(self) -> str:
        return self.module.split(".")[-1]

    def stop(self, timeout: float = 30.0) -> int | None:
        """SIGINT, and the exit status once the node has shut down. A node still running after
        ``timeout`` (a bound for a machine under load: a clean stop takes about a second idle)
        prints its threads' stacks into its log, so the log shows where it hung, and is killed."""
        if self.proc.poll() is None:
            self.proc.send_signal(signal.SIGINT)
            try:
                self.proc.wait(timeout=timeout)
            except subprocess.TimeoutExpired:
                self.dump_stacks()
                try:
                    self.proc.wait(timeout=2.0)  # the dump's time to reach the log
                except subprocess.TimeoutExpired:
                    pass
                self.proc.kill()
                self.proc.wait(timeout=5.0)
        return self.proc.returncode

    def remove_files(self) -> None:
        """Delete the log (and trace, events) this harness made for the node."""
        self.log.close()
        for name in self._made:
            Path(name).unlink(missing_ok=True)

    def kill(self) -> None:
        if self.proc.poll() is None:
            self.proc.kill()
            self.proc.wait(timeout=5.0)


def report(nodes: list[Node], stacks: bool = False, tail: int = 6000) -> str:
    """Why a run went wrong, for an assertion message: each node's state and the end of its
    log, after a dump of its threads' stacks when ``stacks`` (a node that stopped answering)."""
    if stacks:
        for node in nodes:
            node.dump_stacks()
        time.sleep(1.0)  # let the dumps reach the logs
    parts = []
    for node in nodes:
        state = "running" if node.alive() else f"exited with code {node.proc.returncode}"
        parts.append(f"--- {node.name} ({state}), end of {node.log.name} ---\n{node.output()[-tail:]}")
    return "\n".join(parts)


@contextmanager
def running(*nodes: tuple[str, dict[str, Any]]) -> Iterator[list[Node]]:
    """The nodes, started in order and stopped in reverse; their files are removed when the
    body ends without an error (a failing test's logs stay for a look)."""
    started: list[Node] = []
    passed = False
    try:
        for module, params in nodes:
            started.append(Node(module, params))
        yield started
        passed = True
    finally:
        for node in reversed(started):
            node.stop()
        if passed:
            for node in started:
                node.remove_files()
        subprocess.run([str(ROOT / ".venv" / "bin" / "fastdds"), "shm", "clean"], capture_output=True,
                       timeout=20, check=False)
