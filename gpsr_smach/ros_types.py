"""The gpsr_interfaces messages and actions the executor node uses, imported in one place.

mypy treats the generated ``gpsr_interfaces`` package as untyped (pyproject.toml),
so these names are ``Any`` to it.
"""

from __future__ import annotations

from gpsr_interfaces.action import ExecuteCommand
from gpsr_interfaces.msg import ExecutorStatus, RobotPose
from gpsr_interfaces.msg import Task as TaskMsg
from gpsr_interfaces.msg import TaskOutcome as TaskOutcomeMsg

__all__ = ["ExecuteCommand", "ExecutorStatus", "RobotPose", "TaskMsg", "TaskOutcomeMsg"]
