"""The seams of the plan core, as protocols: a skill context, an interpreter, a task.

The compiler, the builders and the executor core are written against these, not against
ROS classes, so a plan compiles without rclpy (`gpsr_smach.compiler_cli` does, on a
stand-in context) and tests can hand in fakes. The skill context's protocol lives with the
leaf states that need it (`states.skill_context`); it is re-exported here.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING, Protocol

from states.skill_context import SkillContextProtocol

if TYPE_CHECKING:  # the interpreter's results bring in spaCy: only for the type checker
    from interpretation.results import Interpretation

__all__ = ["InterpreterProtocol", "SkillContextProtocol", "TaskProtocol"]


class TaskProtocol(Protocol):
    """One high-level task of a plan (`interpretation.tasks.Task` is one)."""

    @property
    def action_type(self) -> str: ...

    @property
    def params(self) -> Sequence[str]: ...

    @property
    def step(self) -> int: ...

    @property
    def plan(self) -> str: ...


class InterpreterProtocol(Protocol):
    """Understands a command (`interpretation.interpreter.Interpreter` is one): a task list
    with how it was found, or an error with a reason; never an exception for bad input."""

    def interpret(self, text: str) -> Interpretation: ...
