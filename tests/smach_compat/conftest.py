"""Shared helpers for the core's tests: log capture, small states, and the backend marks.

These tests run on the built-in core (the main pass of scripts/test) and again on upstream
smach (``GPSR_SMACH_BACKEND=upstream``, the second pass). A test of a behaviour only the
core has (one of its fixes of upstream's behaviour, or a point where standalone-smach
differs: README, "SMACH backend") is marked :func:`builtin_only`, which skips it with the
reason on upstream.
"""

from __future__ import annotations

import threading
from collections.abc import Callable, Iterator
from dataclasses import dataclass, field
from typing import Any

import pytest

import smach_compat as smach

#: True when these tests run on upstream smach.
UPSTREAM = smach.BACKEND == "upstream"


def builtin_only(reason: str) -> pytest.MarkDecorator:
    """Mark a test of the core's own behaviour: skipped on upstream smach, saying why."""
    return pytest.mark.skipif(UPSTREAM, reason=f"built-in core only: {reason}")


@dataclass
class Logs:
    info: list[str] = field(default_factory=list)
    warn: list[str] = field(default_factory=list)
    debug: list[str] = field(default_factory=list)
    error: list[str] = field(default_factory=list)


Loggers = tuple[Callable[[str], None], Callable[[str], None], Callable[[str], None],
                Callable[[str], None]]


def current_loggers() -> Loggers:
    """The loggers set now, in set_loggers' order (info, warn, debug, error)."""
    if UPSTREAM:
        import smach as upstream  # smach's set_loggers rebinds these module attributes

        return upstream.loginfo, upstream.logwarn, upstream.logdebug, upstream.logerr
    from smach_compat import log as smach_log

    hooks = smach_log._hooks
    return hooks.info, hooks.warn, hooks.debug, hooks.error


@pytest.fixture
def logs() -> Iterator[Logs]:
    """Capture the backend's log output for one test, then restore the loggers."""
    saved = current_loggers()
    captured = Logs()
    smach.set_loggers(captured.info.append, captured.warn.append, captured.debug.append,
                      captured.error.append)
    yield captured
    smach.set_loggers(*saved)


def close_open_containers() -> None:
    """Forget containers a failed construction left open (test hygiene only)."""
    if UPSTREAM:
        # upstream keeps them on a class-wide stack, each holding the construction lock
        stack, lock = smach.Container._construction_stack, smach.Container._construction_lock
        while stack:
            stack.pop()
            lock.release()
        return
    from smach_compat.container import _open_stack

    _open_stack().clear()


@pytest.fixture(autouse=True)
def _quiet_and_no_shutdown() -> Iterator[None]:
    """Every test starts with no shutdown check, and no container left open."""
    yield
    smach.set_shutdown_check(lambda: False)
    close_open_containers()


class Returns(smach.State):
    """Returns the given outcome; records each run in ``runs``."""

    def __init__(self, outcome: str = "done", outcomes: list[str] | None = None,
                 runs: list[str] | None = None, name: str = "", **keys: Any) -> None:
        smach.State.__init__(self, outcomes=outcomes or [outcome], **keys)
        self.outcome, self.runs, self.name = outcome, runs, name

    def execute(self, ud: Any) -> str:
        if self.runs is not None:
            self.runs.append(self.name)
        return self.outcome


class WaitsForPreempt(smach.State):
    """Blocks (bounded) until preempted, then services it; signals when started."""

    def __init__(self, service: bool = True, outcome_if_not: str = "done") -> None:
        smach.State.__init__(self, outcomes=["preempted", "done"])
        self.started = threading.Event()
        self.service = service
        self.outcome_if_not = outcome_if_not

    def execute(self, ud: Any) -> str:
        self.started.set()
        for _ in range(500):  # at most 5 s: never hang the suite
            if self.preempt_requested():
                if self.service:
                    self.service_preempt()
                    return "preempted"
                return self.outcome_if_not
            threading.Event().wait(0.01)
        return "done"
