"""Iterator: runs one contained state once per item of an iterable."""

from __future__ import annotations

import threading
import traceback
from collections.abc import Callable, Iterable, Mapping, Sequence
from typing import Any

from . import log
from .container import Container
from .exceptions import (
    InvalidConstructionError,
    InvalidStateError,
    InvalidTransitionError,
    InvalidUserCodeError,
)
from .state import State
from .user_data import Remapper, UserData

__all__ = ["Iterator"]

_PREEMPTED = "preempted"


class Iterator(Container):
    """Loop a contained state over the items of ``it``.

    Each item is put under ``it_label`` in the Iterator's userdata before the
    contained state runs. The state's outcome continues the loop or breaks
    it (smach's rule: with ``loop_outcomes`` given, anything else breaks;
    without, only ``break_outcomes`` break); a break outcome maps through
    ``final_outcome_map``. Running out of items gives ``exhausted_outcome``.

    **fix**: the caller's ``outcomes`` list is not mutated, and the contained
    state sees the userdata through a Remapper of its declared keys.
    """

    _TRANSIENT = ("_lock",)

    def __init__(
        self,
        outcomes: Iterable[str],
        input_keys: Iterable[str],
        output_keys: Iterable[str],
        it: Iterable[Any] | Callable[[], Iterable[Any]] = (),
        it_label: str = "it_data",
        exhausted_outcome: str = "exhausted",
    ) -> None:
        all_outcomes = list(outcomes)
        if exhausted_outcome not in all_outcomes:
            all_outcomes.append(exhausted_outcome)
        Container.__init__(self, all_outcomes, input_keys, output_keys)
        self._items = it
        self._items_label = it_label
        self._exhausted_outcome = exhausted_outcome
        self._state_label: str | None = None
        self._state: State | None = None
        self._loop_outcomes: list[str] = []
        self._break_outcomes: list[str] = []
        self._final_outcome_map: dict[str, str] = {}
        self._is_running = False
        self._init_transient()

    def _init_transient(self) -> None:
        self._lock = threading.RLock()

    # -- construction ------------------------------------------------------------
    @staticmethod
    def set_contained_state(
        label: str,
        state: State,
        loop_outcomes: Iterable[str] = (),
        break_outcomes: Iterable[str] = (),
        final_outcome_map: Mapping[str, str] | None = None,
    ) -> State:
        """Set the one state the innermost open Iterator runs per item."""
        self = Iterator._currently_opened_container()
        registered = state.get_registered_outcomes()
        loop, brk = list(loop_outcomes), list(break_outcomes)
        unknown = [o for o in loop + brk if o not in registered]
        if unknown:
            raise InvalidTransitionError(
                f"Iterator state '{label}' has no outcomes {unknown} (its outcomes: "
                f"{list(registered)})"
            )
        self._state_label, self._state = label, state
        self._loop_outcomes, self._break_outcomes = loop, brk
        self._final_outcome_map = dict(final_outcome_map or {})
        return state

    def _breaks(self, outcome: str) -> bool:
        if outcome in self._break_outcomes:
            return True
        return bool(self._loop_outcomes) and outcome not in self._loop_outcomes

    def check_consistency(self) -> None:
        if self._state is None:
            raise InvalidConstructionError("Iterator has no contained state (set_contained_state)")
        for outcome in self._state.get_registered_outcomes():
            if not self._breaks(outcome):
                continue
            final = self._final_outcome_map.get(outcome, outcome)
            if final not in self._outcomes:
                raise InvalidTransitionError(
                    f"Outcome '{outcome}' of '{self._state_label}' ends the Iterator with "
                    f"'{final}', which is not one of its outcomes {list(self._outcomes)}"
                )

    # -- structure -----------------------------------------------------------------
    def get_children(self) -> dict[str, State]:
        if self._state is None or self._state_label is None:
            return {}
        return {self._state_label: self._state}

    def get_active_states(self) -> list[str]:
        return [str(self._state_label)] if self._is_running else ["None"]

    def get_initial_states(self) -> list[str]:
        return [str(self._state_label)]

    def set_initial_state(self, initial_states: Sequence[str], userdata: Any = None) -> None:
        """The contained state is always the initial one; only the userdata is taken."""
        if userdata is not None:
            self.userdata.update(userdata)

    def get_internal_edges(self) -> list[tuple[str, str, str | None]]:
        if self._state is None or self._state_label is None:
            return []
        label = self._state_label
        return [
            (outcome, label, self._final_outcome_map.get(outcome, outcome)
             if self._breaks(outcome) else label)
            for outcome in self._state.get_registered_outcomes()
        ]

    def is_running(self) -> bool:
        return self._is_running

    # -- preemption ------------------------------------------------------------------
    def request_preempt(self) -> None:
        with self._lock:
            self._preempt_requested = True
            if self._is_running and self._state is not None:
                self._state.request_preempt()

    # -- running ------------------------------------------------------------------------
    def execute(self, parent_ud: Any = None) -> str | None:  # type: ignore[override]
        if parent_ud is None:
            parent_ud = UserData()
        self.check_consistency()
        with self._lock:
            if self._is_running:
                raise InvalidStateError("Iterator is already running")
            self._is_running = True
        try:
            return self._run(parent_ud)
        finally:
            self._is_running = False

    def _run(self, parent_ud: Any) -> str | None:
        state, label = self._state, self._state_label
        assert state is not None and label is not None
        ud = self.userdata
        self._copy_input_keys(parent_ud, ud)
        view = Remapper(
            ud, state.get_registered_input_keys(), state.get_registered_output_keys(), {}, label
        )
        items = self._items() if callable(self._items) else self._items
        if self._start_cbs:
            with self._lock:
                self.call_start_cbs()
        outcome: str = self._exhausted_outcome
        first = True
        for item in items:
            with self._lock:
                if self._preempt_requested:
                    if _PREEMPTED in self._outcomes:
                        self.service_preempt()
                        outcome = _PREEMPTED
                        break
                    state.request_preempt()
                if not first and self._transition_cbs:
                    self.call_transition_cbs()  # the loop edge label -> label
                first = False
            ud[self._items_label] = item
            try:
                child_outcome = state.execute(view)
            except InvalidUserCodeError:
                log.logerr(f"Could not execute Iterator state '{label}'")
                raise
            except Exception as ex:
                tb = traceback.format_exc()
                raise InvalidUserCodeError(
                    f"Could not execute iterator state '{label}' of type "
                    f"{type(state).__name__}: {tb}", tb
                ) from ex
            if child_outcome not in state.get_registered_outcomes():
                raise InvalidTransitionError(
                    f"Attempted to return outcome '{child_outcome}' from state '{label}', which "
                    f"only has registered outcomes {list(state.get_registered_outcomes())}"
                )
            with self._lock:
                if self._preempt_requested:
                    serviced = not state.preempt_requested()
                    if not serviced:
                        state.recall_preempt()
                    if _PREEMPTED in self._outcomes:
                        self.service_preempt()
                        outcome = _PREEMPTED
                        break
                    if serviced:
                        self._preempt_requested = False
            if self._breaks(child_outcome):
                outcome = self._final_outcome_map.get(child_outcome, child_outcome)
                break
        self._copy_output_keys(ud, parent_ud)
        self._is_running = False
        with self._lock:
            if self._termination_cbs:
                self.call_termination_cbs([label], outcome)
        return outcome
