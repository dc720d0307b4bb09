"""The backend switch: GPSR_SMACH_BACKEND selects the built-in core or upstream smach.

Run on both backends (scripts/test's two passes). The tests of the installed upstream smach
(standalone-smach, the ``upstream-smach`` extra) skip where it is not installed.
"""

from __future__ import annotations

import importlib.util
import os
import subprocess
import sys
import time
from pathlib import Path

import pytest

import smach_compat

ROOT = Path(__file__).resolve().parents[2]

FAKE_UPSTREAM = '''
"""Stands in for upstream smach: just enough names to see which one is handed out."""
class State: pass
class StateMachine(State): pass
def set_loggers(info, warn, debug, error): pass
UPSTREAM_MARKER = True
'''


def run_python(code: str, backend: str | None, extra_path: Path | None = None
               ) -> subprocess.CompletedProcess[str]:
    env = dict(os.environ)
    env.pop("GPSR_SMACH_BACKEND", None)
    if backend is not None:
        env["GPSR_SMACH_BACKEND"] = backend
    paths = [str(ROOT)] + ([str(extra_path)] if extra_path else [])
    env["PYTHONPATH"] = os.pathsep.join(paths)
    return subprocess.run([sys.executable, "-c", code], env=env, capture_output=True,
                          text=True, timeout=60)


@pytest.mark.parametrize("backend", [None, "builtin", "", "BUILTIN"])
def test_default_and_builtin_give_the_core(backend: str | None) -> None:
    out = run_python("import smach_compat as smach; print(smach.BACKEND, "
                     "smach.StateMachine.__module__)", backend)
    assert out.returncode == 0, out.stderr
    assert out.stdout.split() == ["builtin", "smach_compat.state_machine"]


def test_upstream_hands_out_the_installed_smach(tmp_path: Path) -> None:
    (tmp_path / "smach").mkdir()
    (tmp_path / "smach" / "__init__.py").write_text(FAKE_UPSTREAM)
    out = run_python(
        "import smach, smach_compat\n"
        "assert smach_compat.StateMachine is smach.StateMachine\n"
        "assert smach_compat.UPSTREAM_MARKER and smach_compat.BACKEND == 'upstream'\n"
        "print('ok')", "upstream", tmp_path)
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == "ok"


def test_upstream_missing_gives_a_clear_import_error(tmp_path: Path) -> None:
    # None in sys.modules makes ``import smach`` fail even where standalone-smach is installed
    out = run_python("import sys; sys.modules['smach'] = None; import smach_compat", "upstream",
                     tmp_path)
    assert out.returncode != 0
    assert "ImportError" in out.stderr and "GPSR_SMACH_BACKEND=upstream" in out.stderr


def test_unknown_backend_gives_a_clear_import_error() -> None:
    out = run_python("import smach_compat", "bogus")
    assert out.returncode != 0
    assert "ImportError" in out.stderr and "'bogus'" in out.stderr and "builtin" in out.stderr


needs_upstream = pytest.mark.skipif(
    importlib.util.find_spec("smach") is None,
    reason="upstream smach is not installed: pip install '.[upstream-smach]' (scripts/setup does)")

UPSTREAM_RUN = """
import smach, smach_compat
assert smach_compat.StateMachine is smach.StateMachine and smach_compat.BACKEND == "upstream"
assert smach_compat.describe_backend().startswith("upstream smach (standalone-smach ")

class Go(smach_compat.State):
    def __init__(self):
        smach_compat.State.__init__(self, outcomes=["next"], input_keys=["n"], output_keys=["n"])
    def execute(self, ud):
        ud.n = ud.n + 1
        return "next"

def machine():
    sm = smach_compat.StateMachine(outcomes=["done"])
    sm.userdata.n = 0
    with sm:
        smach_compat.StateMachine.add("A", Go(), {"next": "B"})
        smach_compat.StateMachine.add("B", Go(), {"next": "done"})
    return sm

assert machine().execute() == "done"   # quiet by default: prints nothing
seen = []
smach_compat.set_loggers(seen.append, seen.append, seen.append, seen.append)
sm = machine()
assert sm.execute() == "done" and sm.userdata.n == 2
assert any("transitioning 'A':'next'-->'B'" in m for m in seen), seen
smach_compat.logerr("forwarded")       # follows set_loggers, as smach.logerr does
assert seen[-1] == "forwarded"
smach_compat.set_shutdown_check(lambda: True)
assert smach_compat.is_shutdown()
print("ok")
"""


@needs_upstream
def test_upstream_runs_machines_quietly_and_forwards_its_hooks() -> None:
    out = run_python(UPSTREAM_RUN, "upstream")
    assert out.returncode == 0, out.stderr
    assert out.stdout == "ok\n"  # standalone-smach's own defaults print every add and transition


def test_nodes_the_tests_start_inherit_the_backend(monkeypatch: pytest.MonkeyPatch) -> None:
    from tests.scenarios.nodes import ros_env

    monkeypatch.setenv("GPSR_SMACH_BACKEND", "upstream")
    assert ros_env()["GPSR_SMACH_BACKEND"] == "upstream"


def test_an_executor_node_runs_the_backend_of_the_test_run() -> None:
    """The executor that scenario tests start logs the backend it runs: the test run's."""
    pytest.importorskip("rclpy")
    from tests.scenarios.nodes import running

    expected = smach_compat.describe_backend().split(" (")[0]
    params = {"use_sim_time": True, "trace_enabled": False}
    with running(("gpsr_smach.node.executor_node", params)) as (node,):
        deadline = time.monotonic() + 90.0
        line = ""
        while not line and time.monotonic() < deadline and node.alive():
            line = next((x for x in node.output().splitlines() if "smach backend:" in x), "")
            time.sleep(0.1)
        assert line, f"no 'smach backend:' line in the executor's log:\n{node.output()[-3000:]}"
    assert f"smach backend: {expected}" in line, line
