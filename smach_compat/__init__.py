"""SMACH-compatible hierarchical state machines.

This package stands where the ``smach`` dependency would: it offers smach's
public API and behaviour (states, userdata with remapping, StateMachine,
Concurrence, Sequence, Iterator) and imports nothing of the project and no
ROS. Everything else imports it one way only::

    import smach_compat as smach

With ``GPSR_SMACH_BACKEND=upstream`` the installed upstream ``smach`` is
handed out instead, so the same machines run on it.
"""

from __future__ import annotations

import os as _os

BACKEND_ENV = "GPSR_SMACH_BACKEND"
_BACKENDS = ("builtin", "upstream")
BACKEND: str = (_os.environ.get(BACKEND_ENV) or "builtin").strip().lower()

if BACKEND not in _BACKENDS:
    raise ImportError(
        f"smach_compat: unknown {BACKEND_ENV}={_os.environ.get(BACKEND_ENV)!r}; "
        f"use one of {', '.join(_BACKENDS)} (unset means builtin)"
    )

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
