"""Pluggable logging and shutdown check.

The core never imports a logging framework: a ROS node routes messages to its
own logger with :func:`set_loggers`, and makes run loops stop on shutdown with
:func:`set_shutdown_check`. Debug messages are dropped by default, and the
core builds debug strings only when a debug logger is set (see
:func:`debug_enabled`), so the per-transition hot path formats nothing.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

__all__ = [
    "set_loggers",
    "set_shutdown_check",
    "is_shutdown",
    "loginfo",
    "logwarn",
    "logerr",
    "logdebug",
    "debug_enabled",
]

LogFunction = Callable[[str], None]


def _printer(prefix: str) -> LogFunction:
    def log(msg: str) -> None:
        print(f"[{prefix}] : {msg}")

    return log


def _drop(msg: str) -> None:
    """Default debug logger: debug output is opt-in."""


def _never() -> bool:
    return False


@dataclass
class _Hooks:
    """The process-wide hooks (the one piece of shared state smach's API implies)."""

    info: LogFunction
    warn: LogFunction
    debug: LogFunction
    error: LogFunction
    shutdown_check: Callable[[], bool]


_hooks = _Hooks(
    info=_printer("  INFO "),
    warn=_printer(" WARN  "),
    debug=_drop,
    error=_printer(" ERROR "),
    shutdown_check=_never,
)


def set_loggers(
    info: LogFunction, warn: LogFunction, debug: LogFunction, error: LogFunction
) -> None:
    """Route the core's messages to the given functions (each takes one string)."""
    _hooks.info, _hooks.warn, _hooks.debug, _hooks.error = info, warn, debug, error


def set_shutdown_check(cb: Callable[[], bool]) -> None:
    """Replace the test run loops poll to stop when the process shuts down."""
    _hooks.shutdown_check = cb


def is_shutdown() -> bool:
    """Whether the process is shutting down (as told by the shutdown check)."""
    return bool(_hooks.shutdown_check())


def debug_enabled() -> bool:
    """True when a debug logger is set; guards building debug strings."""
    return _hooks.debug is not _drop


def loginfo(msg: str) -> None:
    _hooks.info(msg)


def logwarn(msg: str) -> None:
    _hooks.warn(msg)


def logerr(msg: str) -> None:
    _hooks.error(msg)


def logdebug(msg: str) -> None:
    _hooks.debug(msg)
