"""Wrapping a state's ``execute`` in place, and undoing it.

Tracing events and step mode both need to run code around every state of a
tree without changing the tree's structure (upstream smach offers no hook
that sees a child's outcome). They set an instance attribute ``execute`` that
calls the original; removing restores whatever the instance had before.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

Execute = Callable[..., Any]


@dataclass
class ExecuteWrappers:
    """The wrappers installed so far; `remove` restores every state's own ``execute``."""

    _wrapped: list[tuple[Any, Any]] = field(default_factory=list)  # (state, previous attribute)

    def wrap(self, state: Any, make: Callable[[Execute], Execute]) -> None:
        """Replace ``state.execute`` by ``make(original execute)``."""
        previous = state.__dict__.get("execute")
        state.execute = make(state.execute)
        self._wrapped.append((state, previous))

    def remove(self) -> None:
        for state, previous in reversed(self._wrapped):
            if previous is None:
                state.__dict__.pop("execute", None)
            else:
                state.execute = previous
        self._wrapped.clear()
