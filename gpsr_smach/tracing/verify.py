"""Checking a trace file: rerun's own verifier, then our documented entity paths.

rerun's CLI writes analytics settings under $HOME and may look up its
analytics server, so it always runs here with a temporary HOME (and XDG
directories) in which analytics have been switched off first.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
import tempfile
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path

from gpsr_smach.tracing import entity_paths as ep
from gpsr_smach.tracing.reader import TraceReadError, read_trace

#: Paths every trace has, whatever the run did.
REQUIRED_PATHS = (ep.RUN,)


def rerun_cli() -> str | None:
    """The `rerun` CLI beside this Python (the venv's), else the one on PATH."""
    beside = Path(sys.executable).parent / "rerun"
    if beside.exists():
        return str(beside)
    return shutil.which("rerun")


@contextmanager
def sandboxed_env() -> Iterator[dict[str, str]]:
    """An environment for the rerun CLI with a temporary HOME and analytics disabled."""
    with tempfile.TemporaryDirectory(prefix="gpsr-rerun-home-") as home:
        env = dict(os.environ)
        env.update(HOME=home, XDG_CONFIG_HOME=os.path.join(home, ".config"),
                   XDG_DATA_HOME=os.path.join(home, ".local", "share"),
                   XDG_CACHE_HOME=os.path.join(home, ".cache"))
        cli = rerun_cli()
        if cli:
            subprocess.run([cli, "analytics", "disable"], env=env, capture_output=True,
                           timeout=60, check=False)
        yield env


@dataclass
class CheckResult:
    """The verdict on one file, with every problem found."""

    path: str
    problems: list[str] = field(default_factory=list)
    entity_paths: list[str] = field(default_factory=list)
    events: int = 0

    @property
    def ok(self) -> bool:
        return not self.problems


def rerun_verify(path: str, timeout: float = 120.0) -> str | None:
    """None when `rerun rrd verify` accepts the file, else what it said."""
    cli = rerun_cli()
    if cli is None:
        return "the rerun CLI is not installed"
    with sandboxed_env() as env:
        try:
            done = subprocess.run([cli, "rrd", "verify", path], env=env, capture_output=True,
                                  text=True, timeout=timeout, check=False)
        except subprocess.TimeoutExpired:
            return f"rerun rrd verify took longer than {timeout:.0f} s"
    if done.returncode != 0:
        said = (done.stderr.strip() or done.stdout.strip()).splitlines()
        return "rerun rrd verify failed: " + (said[-1] if said else f"exit {done.returncode}")
    return None


def check_trace(path: str) -> CheckResult:
    """Verify `path` with rerun's verifier and check its entity paths against the documented ones."""
    result = CheckResult(path)
    if not os.path.isfile(path):
        result.problems.append(f"{path}: no such file")
        return result
    verdict = rerun_verify(path)
    if verdict:
        result.problems.append(verdict)
    try:
        trace = read_trace(path)
    except TraceReadError as exc:
        result.problems.append(str(exc))
        return result
    result.entity_paths = sorted(trace.entity_paths)
    result.events = len(trace.events)
    for bad in ep.undocumented(trace.entity_paths):
        result.problems.append(f"entity path /{bad} is not a documented one (ENTITY_PATHS.md)")
    for required in REQUIRED_PATHS:
        if required not in trace.entity_paths:
            result.problems.append(f"entity path /{required} is missing")
    for event in trace.events:
        entry = ep.documented(event.entity)
        if entry is not None and event.kind not in entry.kinds:
            result.problems.append(f"event of kind {event.kind!r} at /{event.entity} "
                                   f"(step {event.step}) is not documented there")
            break
    return result
