"""The errors the state-machine core raises.

All of them derive from :class:`SmachError`, so a caller can catch every
construction or run-time error of a machine with one ``except`` clause.
"""

from __future__ import annotations

__all__ = [
    "SmachError",
    "InvalidStateError",
    "InvalidTransitionError",
    "InvalidUserCodeError",
    "InvalidConstructionError",
]


class SmachError(Exception):
    """Base class of every error raised by the core."""


class InvalidStateError(SmachError):
    """A state or container is used in a way its definition does not allow."""


class InvalidTransitionError(SmachError):
    """An outcome is unregistered, unmapped, or mapped to nothing that exists."""


class InvalidUserCodeError(SmachError):
    """User code (a state's ``execute``, a callback) failed or misused userdata.

    When it wraps another exception, ``traceback`` holds the original
    traceback text (it is also part of the message and ``__cause__``).
    """

    def __init__(self, message: str, traceback: str | None = None) -> None:
        super().__init__(message)
        self.traceback = traceback


class InvalidConstructionError(SmachError):
    """A container was built in a way that can never run (e.g. it is empty)."""
