"""Behaviour switches reach the executor however they are given: on the command line or in
a parameter file (a launch file passes one); a behaviour left unset follows `recovery`."""

from __future__ import annotations

import re
import subprocess
import sys
import time
from pathlib import Path

import pytest

pytest.importorskip("rclpy")

from .nodes import ROOT, ros_env  # noqa: E402


def behaviours_of(*ros_args: str) -> str:
    """The executor's "executor ready" line, for the ROS arguments given (bounded wait)."""
    proc = subprocess.Popen([sys.executable, "-m", "gpsr_smach.node.executor_node", "--ros-args", *ros_args],
                            cwd=ROOT, env=ros_env(), stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    try:
        assert proc.stdout is not None
        deadline = time.monotonic() + 60.0
        lines = []
        while time.monotonic() < deadline:
            line = proc.stdout.readline()
            if not line:
                break
            lines.append(line)
            found = re.search(r"behaviours (Behaviours\(.*?\))", line)
            if found:
                return found.group(1)
        raise AssertionError("no 'executor ready' line:\n" + "".join(lines[-30:]))
    finally:
        proc.terminate()
        try:
            proc.wait(10)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait(5)


def test_a_parameter_file_sets_behaviours(tmp_path: Path) -> None:
    params = tmp_path / "executor.yaml"
    params.write_text("gpsr_executor:\n  ros__parameters:\n    ask_for: false\n    attempts: 2\n"
                      "    trace_enabled: false\n")
    got = behaviours_of("--params-file", str(params))
    assert "ask_for=False" in got and "attempts=2" in got and "retries=True" in got, got


def test_recovery_off_with_one_behaviour_back_on() -> None:
    got = behaviours_of("-p", "recovery:=false", "-p", "retries:=true", "-p", "trace_enabled:=false")
    assert "retries=True" in got and "ask_for=False" in got and "viewpoints=False" in got, got
