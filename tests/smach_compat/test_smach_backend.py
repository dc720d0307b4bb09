"""The backend switch: GPSR_SMACH_BACKEND selects the built-in core or upstream smach."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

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
    out = run_python("import smach_compat", "upstream", tmp_path)
    assert out.returncode != 0
    assert "ImportError" in out.stderr and "GPSR_SMACH_BACKEND=upstream" in out.stderr


def test_unknown_backend_gives_a_clear_import_error() -> None:
    out = run_python("import smach_compat", "bogus")
    assert out.returncode != 0
    assert "ImportError" in out.stderr and "'bogus'" in out.stderr and "builtin" in out.stderr
