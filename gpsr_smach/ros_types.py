"""The gpsr_interfaces messages and actions the executor node uses, imported in one place.

mypy sees the interface sources of the checkout rather than the generated package, so the
generated classes are imported here once and typed as ``Any``.
"""

from __future__ import annotations

from typing import Any

from gpsr_interfaces import action as _action  # type: ignore[attr-defined]
from gpsr_interfaces import msg as _msg  # type: ignore[attr-defined]

ExecuteCommand: Any = _action.ExecuteCommand  # type: ignore[attr-defined]
ExecutorStatus: Any = _msg.ExecutorStatus  # type: ignore[attr-defined]
RobotPose: Any = _msg.RobotPose  # type: ignore[attr-defined]
TaskMsg: Any = _msg.Task  # type: ignore[attr-defined]
TaskOutcomeMsg: Any = _msg.TaskOutcome  # type: ignore[attr-defined]
