"""The executor's errors (one base class)."""

from __future__ import annotations


class ExecutorError(Exception):
    """Base class of the plan compiler's and executor's errors."""


class DecompositionError(ExecutorError):
    """The decomposition data is malformed (names the action_type and the entry)."""


class CompileError(ExecutorError):
    """A task cannot be compiled: an unknown action_type, or params no variant accepts."""


class BusyError(ExecutorError):
    """A command was given while another one runs."""
