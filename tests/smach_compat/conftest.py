"""Shared helpers for the core's tests: log capture and small states."""

from __future__ import annotations

import threading
from collections.abc import Iterator
from dataclasses import dataclass, field
from typing import Any

import pytest

import smach_compat as smach
from smach_compat import log as smach_log


@dataclass
class Logs:
    info: list[str] = field(default_factory=list)
    warn: list[str] = field(default_factory=list)
    debug: list[str] = field(default_factory=list)
    error: list[str] = field(default_factory=list)


@pytest.fixture
def logs() -> Iterator[Logs]:
    """Capture the core's log output for one test, then restore the loggers."""
    saved = (smach_log._hooks.info, smach_log._hooks.warn, smach_log._hooks.debug,
             smach_log._hooks.error)
    captured = Logs()
    smach.set_loggers(captured.info.append, captured.warn.append, captured.debug.append,
                      captured.error.append)
    yield captured
    smach.set_loggers(*saved)


@pytest.fixture(autouse=True)
def _quiet_and_no_shutdown() -> Iterator[None]:
    """Every test starts with no shutdown check, and no container left open."""
    yield
    smach.set_shutdown_check(lambda: False)
    from smach_compat.container import _open_stack

    _open_stack().clear()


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
