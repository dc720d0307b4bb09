"""SMACH-compatible hierarchical state machines.

This package stands where the ``smach`` dependency would: it offers smach's
public API and behaviour (states, userdata with remapping, StateMachine,
Concurrence, Sequence, Iterator) and imports nothing of the project and no
ROS. Everything else imports it one way only::

    import smach_compat as smach

With ``GPSR_SMACH_BACKEND=upstream`` the installed upstream ``smach`` is
handed out instead, so the same machines run on it (``pip install
'.[upstream-smach]'`` installs standalone-smach, a ROS-free fork). Its public
names are handed out unchanged, with two adjustments: its default loggers are
set like the core's (warnings and errors printed; debug, and smach's own
per-transition info chatter, dropped), and ``loginfo``/``logwarn``/``logerr``/
``logdebug``/``is_shutdown`` here forward to whatever ``set_loggers`` and
``set_shutdown_check`` installed. ``BACKEND`` says which one runs,
:func:`describe_backend` says it for a log line. Where the two differ: the
README, "SMACH backend".
"""

from __future__ import annotations

import os as _os
from collections.abc import Callable

BACKEND_ENV = "GPSR_SMACH_BACKEND"
_BACKENDS = ("builtin", "upstream")
BACKEND: str = (_os.environ.get(BACKEND_ENV) or "builtin").strip().lower()

if BACKEND not in _BACKENDS:
    raise ImportError(
        f"smach_compat: unknown {BACKEND_ENV}={_os.environ.get(BACKEND_ENV)!r}; "
        f"use one of {', '.join(_BACKENDS)} (unset means builtin)"
    )


def describe_backend() -> str:
    """Which smach this process runs, for a log line: the built-in core, or upstream smach
    with where it comes from (its distribution and version when pip installed it)."""
    if BACKEND != "upstream":
        return "built-in core (smach_compat)"
    import importlib.metadata as metadata
    import sys

    upstream = sys.modules["smach"]
    try:
        dists = metadata.packages_distributions().get("smach") or []
        origin = ", ".join(f"{d} {metadata.version(d)}" for d in dists) or "not pip-installed"
    except Exception as error:  # noqa: BLE001 - a log line must not fail the caller
        origin = f"version unknown: {error!r}"
    return f"upstream smach ({origin}) from {_os.path.dirname(upstream.__file__ or '?')}"


if BACKEND == "upstream":
    try:
        import smach as _upstream
    except ImportError as _error:
        raise ImportError(
            f"smach_compat: {BACKEND_ENV}=upstream but the upstream 'smach' package cannot be "
            f"imported ({_error}); install executive_smach's smach, or unset {BACKEND_ENV} to "
            "use the built-in core"
        ) from _error
    # Hand out upstream's public names from this module, so that
    # ``import smach_compat as smach`` gives upstream's API unchanged.
    _public = getattr(_upstream, "__all__", None) or [
        name for name in dir(_upstream) if not name.startswith("_")
    ]
    globals().update({name: getattr(_upstream, name) for name in _public})
    __all__ = list(_public)
    del _public

    def _printer(prefix: str) -> Callable[[str], None]:
        def log(msg: str) -> None:
            print(f"[{prefix}] : {msg}")

        return log

    def _drop(msg: str) -> None:
        """Debug output is opt-in, as on the core."""

    # smach's set_loggers and set_shutdown_check rebind module attributes of ``smach``
    # (``smach.logerr``, ``smach.is_shutdown``), which smach's own code looks up at each
    # call: copies taken above would keep the old functions. Forward to whatever is set.
    def loginfo(msg: str) -> None:
        """Log ``msg`` at info through smach's current info logger (printed by default)."""
        hook = _upstream.loginfo
        (_print_info if hook is _fork_chatter else hook)(msg)

    def logwarn(msg: str) -> None:
        _upstream.logwarn(msg)

    def logerr(msg: str) -> None:
        _upstream.logerr(msg)

    def logdebug(msg: str) -> None:
        _upstream.logdebug(msg)

    def is_shutdown() -> bool:
        return bool(_upstream.is_shutdown())

    def _fork_chatter(msg: str) -> None:
        """smach's own info messages, dropped by default (the core logs them at debug)."""

    # The same defaults as the core's: warnings and errors printed, debug dropped, and
    # smach's own info chatter (a line per start, transition and termination, which the
    # core logs at debug) dropped too; smach.loginfo from other code still prints.
    # standalone-smach's defaults print all four to stdout. set_loggers replaces them.
    _print_info = _printer("  INFO ")
    _upstream.set_loggers(_fork_chatter, _printer(" WARN  "), _drop, _printer(" ERROR "))
else:
    from .concurrence import Concurrence
    from .container import Container
    from .exceptions import (
        InvalidConstructionError,
        InvalidStateError,
        InvalidTransitionError,
        InvalidUserCodeError,
        SmachError,
    )
    from .iterator import Iterator
    from .log import (
        is_shutdown,
        logdebug,
        logerr,
        loginfo,
        logwarn,
        set_loggers,
        set_shutdown_check,
    )
    from .sequence import Sequence
    from .state import CBInterface, CBState, State, cb_interface
    from .state_machine import StateMachine
    from .user_data import Const, Remapper, UserData

    __all__ = [
        "State",
        "CBState",
        "cb_interface",
        "CBInterface",
        "UserData",
        "Remapper",
        "Const",
        "Container",
        "StateMachine",
        "Concurrence",
        "Sequence",
        "Iterator",
        "SmachError",
        "InvalidStateError",
        "InvalidTransitionError",
        "InvalidUserCodeError",
        "InvalidConstructionError",
        "set_loggers",
        "set_shutdown_check",
        "is_shutdown",
        "loginfo",
        "logwarn",
        "logerr",
        "logdebug",
    ]
