"""`scripts/demo` end to end (its Python entry point, which starts both nodes): one command
staged from what it presumes, and the session made for an arena file the project does not
ship; each run exits 0 only when every step was dealt with, and its trace passes replay's
check."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

pytest.importorskip("rclpy")
pytest.importorskip("pybullet")

from .nodes import ROOT, ros_env  # noqa: E402

pytestmark = pytest.mark.timeout(900)


def run_demo(tmp_path: Path, *args: str) -> tuple[int, dict, str, Path]:
    out, trace = tmp_path / "summary.json", tmp_path / "demo.rrd"
    proc = subprocess.run([sys.executable, "-m", "gpsr_smach.demo", "--json", str(out), "--trace", str(trace),
                           *args], cwd=tmp_path, env=ros_env(), capture_output=True, text=True, timeout=840)
    summary = json.loads(out.read_text()) if out.exists() else {}
    return proc.returncode, summary, proc.stdout + proc.stderr, trace


def replay_check(trace: Path) -> subprocess.CompletedProcess[str]:
    return subprocess.run([str(ROOT / "scripts" / "replay"), str(trace), "--check"], env=ros_env(),
                          capture_output=True, text=True, timeout=300)


def test_one_command_is_staged_and_runs(tmp_path: Path) -> None:
    # the coke starts on the kitchen table: the demo stages it where the command says
    code, summary, output, trace = run_demo(tmp_path, "--command", "take the coke from the desk and bring it to me")
    assert code == 0, output[-4000:]
    commands = summary["commands"]
    assert [c["outcome"] for c in commands] == ["succeeded"], output[-4000:]
    check = replay_check(trace)
    assert check.returncode == 0, check.stdout + check.stderr


def test_an_arena_written_elsewhere_gets_its_own_session(tmp_path: Path) -> None:
    arena = yaml.safe_load((ROOT / "world_model" / "arenas" / "leipzig_2016.yaml").read_text())
    arena["name"] = "my_flat"
    path = tmp_path / "my_flat.yaml"
    path.write_text(yaml.safe_dump(arena, sort_keys=False))
    code, summary, output, _trace = run_demo(tmp_path, "--arena", "my_flat.yaml")  # relative to the caller
    assert code == 0, output[-4000:]
    assert "arena my_flat" in output
    assert "belief check" in output and "go and check" in output, output[-4000:]
    assert [c["outcome"] for c in summary["commands"]] == ["succeeded"] * 3, output[-4000:]
