"""Node processes that a harness starts: the simulator and the executor, for the demo and for
each evaluation worker.

Each runs in a session of its own (so it and anything it spawns can be ended together, and a
Ctrl-C of the harness reaches them only through it), with the harness's ROS domain and
discovery on loopback, its output in a log file.
"""

from __future__ import annotations

import os
import shutil
import signal
import subprocess
import sys
from dataclasses import dataclass, field
from pathlib import Path

from gpsr_smach.node.ros_env import local_ros_env


def console_script(name: str) -> str:
    """The console script next to this Python (the venv's), else on PATH."""
    beside = Path(sys.executable).parent / name
    if beside.exists():
        return str(beside)
    found = shutil.which(name)
    if found is None:
        raise FileNotFoundError(f"console script {name!r} is not installed (run scripts/setup)")
    return found


def ros_env(domain_id: int) -> dict[str, str]:
    """The environment of a node in this domain, discovery on this machine only."""
    env = local_ros_env(domain_id=domain_id)
    env.setdefault("PYTHONUNBUFFERED", "1")
    return env


@dataclass
class NodeProcess:
    """One node process started with ``--ros-args -p name:=value ...``."""

    name: str
    argv: list[str]
    domain_id: int
    log_path: Path
    proc: subprocess.Popen[bytes] | None = field(default=None, init=False)

    def start(self) -> None:
        self.log_path.parent.mkdir(parents=True, exist_ok=True)
        with open(self.log_path, "ab") as log:
            self.proc = subprocess.Popen(self.argv, stdin=subprocess.DEVNULL, stdout=log,
                                         stderr=subprocess.STDOUT, env=ros_env(self.domain_id),
                                         start_new_session=True)

    @property
    def alive(self) -> bool:
        return self.proc is not None and self.proc.poll() is None

    @property
    def pid(self) -> int | None:
        return self.proc.pid if self.proc is not None else None

    def wait(self, timeout_s: float) -> bool:
        """Until it exits on its own (True) or ``timeout_s`` wall seconds pass (False)."""
        if self.proc is None:
            return True
        try:
            self.proc.wait(timeout=timeout_s)
        except subprocess.TimeoutExpired:
            return False
        return True

    def stop(self, grace_s: float = 5.0) -> None:
        """SIGINT (a clean ROS shutdown), then SIGTERM, then SIGKILL, to its session only."""
        proc, self.proc = self.proc, None
        if proc is None:
            return
        for sig, wait_s in ((signal.SIGINT, grace_s), (signal.SIGTERM, 2.0), (signal.SIGKILL, 2.0)):
            if proc.poll() is not None:
                break
            try:
                os.killpg(proc.pid, sig)
            except ProcessLookupError:
                break
            try:
                proc.wait(timeout=wait_s)
            except subprocess.TimeoutExpired:
                continue
        # anything it left in its session
        try:
            os.killpg(proc.pid, signal.SIGKILL)
        except (ProcessLookupError, PermissionError):
            pass


def clean_shared_memory() -> None:
    """Remove the Fast DDS shared-memory files that nodes killed hard leave in /dev/shm."""
    try:
        subprocess.run([console_script("fastdds"), "shm", "clean"], stdout=subprocess.DEVNULL,
                       stderr=subprocess.DEVNULL, check=False, timeout=30)
    except (FileNotFoundError, subprocess.TimeoutExpired):
        pass  # nothing to clean with, or nothing answered: the files stay, nothing else breaks
