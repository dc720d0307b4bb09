"""Step mode: pause before each state of a plan, go on one step or run freely on request.

The thesis's rule engine could be run step by step to debug a plan; this is that for SMACH
machines. `StepController` is the gate (thread-safe; the `/gpsr/executor/step` service of the
executor node calls `command`). `enable_stepping` puts the gate in front of every state of a
tree by wrapping each state's ``execute`` on the instance — public smach API only, as the
introspection events do — so the tree keeps its structure and works on both backends.

While paused, a state waits at the gate until "step" (run exactly one more state, then pause
again) or "run" (go on freely). A preempt request on the waiting state, or `release`, lets it go,
so a paused plan can always be cancelled.
"""

from __future__ import annotations

import threading
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

from gpsr_smach.introspection.tree import child_path, walk
from gpsr_smach.introspection.wrapping import Execute, ExecuteWrappers

COMMANDS = ("pause", "step", "run", "status")


@dataclass(frozen=True)
class StepReply:
    """The answer to a step command (the fields of StepControl.srv's response)."""

    success: bool
    paused: bool
    next_state: str
    message: str


@dataclass
class StepController:
    """The gate states pass before they run. Starts running freely unless `paused`."""

    paused: bool = False
    poll: float = 0.05
    on_change: Callable[[StepReply], None] | None = None
    _lock: threading.Condition = field(default_factory=threading.Condition)
    _steps: int = 0
    _waiting: str = ""
    _released: bool = False
    history: list[str] = field(default_factory=list)

    def command(self, command: str) -> StepReply:
        """Apply "pause", "step", "run" or "status"; unknown commands change nothing."""
        cmd = command.strip().lower()
        with self._lock:
            if cmd not in COMMANDS:
                return StepReply(False, self.paused, self._waiting,
                                 f"unknown command '{command}' (use {', '.join(COMMANDS)})")
            if cmd == "pause":
                self.paused, self._steps = True, 0
                msg = "paused before the next state"
            elif cmd == "step":
                if not self.paused:
                    self.paused, self._steps = True, 0
                    msg = "paused; step again to run one state"
                else:
                    self._steps += 1
                    msg = f"running one state ({self._waiting or 'the next one'})"
            elif cmd == "run":
                self.paused, self._steps = False, 0
                msg = "running freely"
            else:
                msg = f"waiting before {self._waiting}" if self._waiting else (
                    "paused" if self.paused else "running freely")
            self._lock.notify_all()
            reply = StepReply(True, self.paused, self._waiting, msg)
        self._changed(reply)
        return reply

    def release(self) -> None:
        """Let every waiting state go and stop pausing (shutdown)."""
        with self._lock:
            self._released, self.paused = True, False
            self._lock.notify_all()

    @property
    def waiting_at(self) -> str:
        """The path of the state waiting at the gate ("" when none is)."""
        with self._lock:
            return self._waiting

    def gate(self, path: str, preempted: Callable[[], bool] = lambda: False) -> None:
        """Called before the state at `path` runs: returns when it may run."""
        with self._lock:
            if not self.paused or self._released:
                self.history.append(path)
                return
            self._waiting = path
        self._changed(StepReply(True, True, path, f"waiting before {path}"))
        with self._lock:
            while self.paused and self._steps == 0 and not self._released and not preempted():
                self._lock.wait(self.poll)
            if self.paused and self._steps > 0:
                self._steps -= 1
            self._waiting = ""
            self.history.append(path)

    def _changed(self, reply: StepReply) -> None:
        if self.on_change is not None:
            try:
                self.on_change(reply)
            except Exception:  # noqa: BLE001 - an observer never stops the plan
                pass


class Stepping(ExecuteWrappers):
    """The wrappers `enable_stepping` installed; `remove` restores every state's own execute."""


def enable_stepping(machine: Any, controller: StepController, root_path: str = "SM_ROOT") -> Stepping:
    """Put the controller's gate before every state of the tree (containers and leaves)."""
    stepping = Stepping()
    for node in walk(machine, root_path):
        for label, child in node.container.get_children().items():
            _wrap(stepping, controller, child_path(node.path, str(label)), child)
    return stepping


def _wrap(stepping: Stepping, controller: StepController, path: str, state: Any) -> None:
    def make(original: Execute) -> Execute:
        def execute(ud: Any, *args: Any, **kwargs: Any) -> Any:
            controller.gate(path, getattr(state, "preempt_requested", lambda: False))
            return original(ud, *args, **kwargs)
        return execute

    stepping.wrap(state, make)
