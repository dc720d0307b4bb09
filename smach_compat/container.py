"""What all containers share: construction blocks, userdata, callbacks.

A container is a :class:`State` made of child states. It is built inside a
``with container:`` block (the innermost open container receives ``add``
calls), owns a :class:`UserData` its children share, and calls registered
start/transition/termination callbacks as it runs.
"""

from __future__ import annotations

import threading
import traceback
from collections.abc import Callable, Iterable, Sequence
from types import TracebackType
from typing import Any, TypeVar

from . import log
from .exceptions import InvalidConstructionError, InvalidStateError
from .state import State
from .user_data import UserData

__all__ = ["Container"]

Callback = Callable[..., Any]
C = TypeVar("C", bound="Container")

# Containers under construction, per thread: two threads can build machines
# at once without seeing each other's open blocks.
_construction = threading.local()


def _open_stack() -> list[Container]:
    stack: list[Container] | None = getattr(_construction, "stack", None)
    if stack is None:
        stack = _construction.stack = []
    return stack


class Container(State):
    """Base of StateMachine, Concurrence and Iterator."""

    # Attributes that cannot be pickled (locks); rebuilt on unpickling.
    _TRANSIENT: tuple[str, ...] = ()

    def __init__(
        self,
        outcomes: Iterable[str] = (),
        input_keys: Iterable[str] = (),
        output_keys: Iterable[str] = (),
    ) -> None:
        State.__init__(self, outcomes, input_keys, output_keys)
        self.userdata = UserData()
        self._start_cbs: list[tuple[Callback, tuple[Any, ...]]] = []
        self._transition_cbs: list[tuple[Callback, tuple[Any, ...]]] = []
        self._termination_cbs: list[tuple[Callback, tuple[Any, ...]]] = []

    # -- construction --------------------------------------------------------
    @classmethod
    def _currently_opened_container(cls: type[C]) -> C:
        """The innermost container open in this thread, checked to be a ``cls``."""
        stack = _open_stack()
        if not stack:
            raise InvalidStateError(
                f"{cls.__name__}.add called with no container open: build inside 'with container:'"
            )
        container = stack[-1]
        if not isinstance(container, cls):
            raise InvalidStateError(
                f"{cls.__name__} construction call, but the innermost open container is a "
                f"{type(container).__name__}"
            )
        return container

    def open(self) -> None:
        """Make this the container that ``add`` calls go to."""
        _open_stack().append(self)

    def _pop(self) -> None:
        stack = _open_stack()
        if not stack or stack[-1] is not self:
            raise InvalidConstructionError("closing a container that is not the innermost open one")
        stack.pop()

    def close(self) -> None:
        """End construction and check the container can run (**fix**: raises)."""
        self._pop()
        self.check_consistency()

    def __enter__(self: C) -> C:
        self.open()
        return self

    def __exit__(
        self,
        exc_type: type[BaseException] | None,
        exc: BaseException | None,
        tb: TracebackType | None,
    ) -> None:
        if exc_type is None:
            self.close()
        else:
            # Let the error raised inside the block be the one the caller sees.
            self._pop()

    def check_consistency(self) -> None:
        """Raise if the container cannot run; subclasses add their rules."""

    # -- structure (overridden by every container) --------------------------
    def get_children(self) -> dict[str, State]:
        raise NotImplementedError

    def __getitem__(self, label: str) -> State:
        children = self.get_children()
        if label not in children:
            raise KeyError(f"container has no child '{label}' (children: {list(children)})")
        return children[label]

    def __contains__(self, label: object) -> bool:
        return label in self.get_children()

    def get_active_states(self) -> list[str]:
        raise NotImplementedError

    def get_initial_states(self) -> list[str]:
        raise NotImplementedError

    def set_initial_state(self, initial_states: Sequence[str], userdata: Any = None) -> None:
        raise NotImplementedError

    def get_internal_edges(self) -> list[tuple[str, str, str | None]]:
        raise NotImplementedError

    def is_running(self) -> bool:
        raise NotImplementedError

    # -- userdata across the container boundary ----------------------------
    def _copy_input_keys(self, parent_ud: Any, ud: UserData) -> None:
        if parent_ud is None:
            return
        for key in self._input_keys:
            try:
                ud[key] = parent_ud[key]
            except KeyError:
                log.logwarn(f"Attempting to copy input key '{key}', but this key does not exist.")

    def _copy_output_keys(self, ud: UserData, parent_ud: Any) -> None:
        if parent_ud is None:
            return
        for key in self._output_keys:
            if key in ud:
                parent_ud[key] = ud[key]
            else:
                log.logwarn(f"Attempting to copy output key '{key}', but this key does not exist.")

    # -- callbacks -------------------------------------------------------------
    def register_start_cb(self, start_cb: Callback, cb_args: Iterable[Any] = ()) -> None:
        """``start_cb(userdata, initial_states, *cb_args)`` when the container starts."""
        self._start_cbs.append((start_cb, tuple(cb_args)))

    def register_transition_cb(self, transition_cb: Callback, cb_args: Iterable[Any] = ()) -> None:
        """``transition_cb(userdata, active_states, *cb_args)`` on every transition."""
        self._transition_cbs.append((transition_cb, tuple(cb_args)))

    def register_termination_cb(
        self, termination_cb: Callback, cb_args: Iterable[Any] = ()
    ) -> None:
        """``termination_cb(userdata, terminal_states, outcome, *cb_args)`` at the end."""
        self._termination_cbs.append((termination_cb, tuple(cb_args)))

    def call_start_cbs(self) -> None:
        initial = self.get_initial_states()
        for cb, args in self._start_cbs:
            try:
                cb(self.userdata, initial, *args)
            except Exception:
                log.logerr(f"Could not execute start callback: {traceback.format_exc()}")

    def call_transition_cbs(self) -> None:
        active = self.get_active_states()
        for cb, args in self._transition_cbs:
            try:
                cb(self.userdata, active, *args)
            except Exception:
                log.logerr(f"Could not execute transition callback: {traceback.format_exc()}")

    def call_termination_cbs(self, terminal_states: Sequence[str], outcome: str | None) -> None:
        for cb, args in self._termination_cbs:
            try:
                cb(self.userdata, list(terminal_states), outcome, *args)
            except Exception:
                log.logerr(f"Could not execute termination callback: {traceback.format_exc()}")

    # -- pickling (deepcopy) -------------------------------------------------
    def __getstate__(self) -> dict[str, Any]:
        state = self.__dict__.copy()
        for name in self._TRANSIENT:
            state.pop(name, None)
        return state

    def __setstate__(self, state: dict[str, Any]) -> None:
        self.__dict__.update(state)
        self._init_transient()

    def _init_transient(self) -> None:
        """Create the unpicklable attributes (locks)."""
