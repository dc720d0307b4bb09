"""States: the leaves (and the base) of every machine.

A state declares its outcomes and the userdata keys it reads and writes, and
``execute(ud)`` returns one of its outcomes. Preemption is cooperative: the
preempt methods only set, clear and read a flag that ``execute`` polls.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable
from typing import Any

from .exceptions import InvalidStateError

__all__ = ["State", "CBState", "cb_interface", "CBInterface"]


class _DeclarationEpoch:
    """Counts declaration changes (register_*) of any State after construction.

    Containers cache each child's userdata view and their own consistency
    check; the cache is valid while this count is unchanged. Declarations
    rarely change after construction, so one process-wide counter suffices.
    """

    value = 0


def declaration_epoch() -> int:
    return _DeclarationEpoch.value


def _declarations_changed() -> None:
    _DeclarationEpoch.value += 1


def _names(kind: str, names: Iterable[str]) -> list[str]:
    # A bare string would silently become a set of characters.
    if isinstance(names, str):
        raise InvalidStateError(f"{kind} must be a list of strings, got the string {names!r}")
    return list(names)


class State:
    """A unit of behaviour with declared outcomes and userdata keys.

    Keys and outcomes are kept as insertion-ordered sets (dicts) so that
    listings and renderings are stable from run to run.
    """

    def __init__(
        self,
        outcomes: Iterable[str] = (),
        input_keys: Iterable[str] = (),
        output_keys: Iterable[str] = (),
        io_keys: Iterable[str] = (),
    ) -> None:
        io = _names("io_keys", io_keys)
        self._outcomes: dict[str, None] = dict.fromkeys(_names("outcomes", outcomes))
        self._input_keys: dict[str, None] = dict.fromkeys(_names("input_keys", input_keys) + io)
        self._output_keys: dict[str, None] = dict.fromkeys(
            _names("output_keys", output_keys) + io
        )
        self._preempt_requested = False

    def execute(self, ud: Any) -> str:
        """Run the state on ``ud`` (a view of the parent's userdata); return an outcome."""
        raise NotImplementedError(f"{type(self).__name__} must implement execute(ud)")

    # -- declarations -------------------------------------------------------
    def register_outcomes(self, new_outcomes: Iterable[str]) -> None:
        self._outcomes.update(dict.fromkeys(_names("outcomes", new_outcomes)))
        _declarations_changed()

    def register_input_keys(self, keys: Iterable[str]) -> None:
        self._input_keys.update(dict.fromkeys(_names("input_keys", keys)))
        _declarations_changed()

    def register_output_keys(self, keys: Iterable[str]) -> None:
        self._output_keys.update(dict.fromkeys(_names("output_keys", keys)))
        _declarations_changed()

    def register_io_keys(self, keys: Iterable[str]) -> None:
        keys = _names("io_keys", keys)
        self.register_input_keys(keys)
        self.register_output_keys(keys)

    def get_registered_outcomes(self) -> tuple[str, ...]:
        return tuple(self._outcomes)

    def get_registered_input_keys(self) -> tuple[str, ...]:
        return tuple(self._input_keys)

    def get_registered_output_keys(self) -> tuple[str, ...]:
        return tuple(self._output_keys)

    # -- cooperative preemption --------------------------------------------
    def request_preempt(self) -> None:
        """Ask the state to stop early; it decides when (it polls the flag)."""
        self._preempt_requested = True

    def service_preempt(self) -> None:
        """Acknowledge a preempt: the state has stopped because of it."""
        self._preempt_requested = False

    def recall_preempt(self) -> None:
        """Withdraw a preempt that was not serviced."""
        self._preempt_requested = False

    def preempt_requested(self) -> bool:
        return self._preempt_requested


class CBInterface:
    """The declarations ``cb_interface`` attaches to a callback."""

    def __init__(
        self,
        outcomes: Iterable[str] = (),
        input_keys: Iterable[str] = (),
        output_keys: Iterable[str] = (),
        io_keys: Iterable[str] = (),
    ) -> None:
        io = _names("io_keys", io_keys)
        self._outcomes = tuple(dict.fromkeys(_names("outcomes", outcomes)))
        self._input_keys = tuple(dict.fromkeys(_names("input_keys", input_keys) + io))
        self._output_keys = tuple(dict.fromkeys(_names("output_keys", output_keys) + io))

    def get_registered_outcomes(self) -> tuple[str, ...]:
        return self._outcomes

    def get_registered_input_keys(self) -> tuple[str, ...]:
        return self._input_keys

    def get_registered_output_keys(self) -> tuple[str, ...]:
        return self._output_keys


class cb_interface:  # noqa: N801 - smach's public name
    """Decorator declaring a CBState callback's outcomes and keys.

    Unlike upstream it keeps ``io_keys`` (**fix**). The callback itself is
    returned (annotated, not wrapped), so decorated module-level functions
    still pickle by reference and decorated methods still bind.
    """

    def __init__(
        self,
        outcomes: Iterable[str] = (),
        input_keys: Iterable[str] = (),
        output_keys: Iterable[str] = (),
        io_keys: Iterable[str] = (),
    ) -> None:
        self._interface = CBInterface(outcomes, input_keys, output_keys, io_keys)

    def __call__(self, cb: Callable[..., Any]) -> Callable[..., Any]:
        iface = self._interface
        target: Any = cb
        target._smach_cb_interface = iface
        # Upstream's decorated callbacks answer these three queries themselves.
        target.get_registered_outcomes = iface.get_registered_outcomes
        target.get_registered_input_keys = iface.get_registered_input_keys
        target.get_registered_output_keys = iface.get_registered_output_keys
        return cb


class CBState(State):
    """A state whose execute calls ``cb(ud, *cb_args, **cb_kwargs)``.

    Declarations given here are merged with those of ``@cb_interface``.
    """

    def __init__(
        self,
        cb: Callable[..., Any],
        cb_args: Iterable[Any] = (),
        cb_kwargs: dict[str, Any] | None = None,
        outcomes: Iterable[str] = (),
        input_keys: Iterable[str] = (),
        output_keys: Iterable[str] = (),
        io_keys: Iterable[str] = (),
    ) -> None:
        State.__init__(self, outcomes, input_keys, output_keys, io_keys)
        if not callable(cb):
            raise InvalidStateError(f"CBState callback {cb!r} is not callable")
        self._cb = cb
        self._cb_args = tuple(cb_args)
        self._cb_kwargs = dict(cb_kwargs or {})
        for query, register in (
            ("get_registered_outcomes", self.register_outcomes),
            ("get_registered_input_keys", self.register_input_keys),
            ("get_registered_output_keys", self.register_output_keys),
        ):
            declared = getattr(cb, query, None)
            if callable(declared):
                register(declared())

    def execute(self, ud: Any) -> str:
        return self._cb(ud, *self._cb_args, **self._cb_kwargs)  # type: ignore[no-any-return]
