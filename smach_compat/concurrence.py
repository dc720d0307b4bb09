"""Concurrence: children run at the same time, each in its own thread."""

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

__all__ = ["Concurrence"]

_PREEMPTED = "preempted"
# How often waits wake up to poll the shutdown check (seconds).
_POLL_S = 0.1
# Bound on joining a child thread that has already reported its outcome.
_JOIN_S = 1.0

OutcomeMap = Mapping[str, Mapping[str, str]]


class Concurrence(Container):
    """Runs all children concurrently; its outcome comes from theirs.

    The outcome is ``outcome_cb(outcomes)`` when given, else the entry of
    ``outcome_map`` whose conditions all hold (the one with most conditions
    when several hold), else ``default_outcome``. ``child_termination_cb``
    sees the outcomes each time a child ends; truthy preempts the rest.
    """

    _TRANSIENT = ("_cond",)

    def __init__(
        self,
        outcomes: Iterable[str],
        default_outcome: str,
        input_keys: Iterable[str] = (),
        output_keys: Iterable[str] = (),
        outcome_map: OutcomeMap | None = None,
        outcome_cb: Callable[[dict[str, str | None]], str] | None = None,
        child_termination_cb: Callable[[dict[str, str | None]], Any] | None = None,
    ) -> None:
        Container.__init__(self, outcomes, input_keys, output_keys)
        outcome_map = outcome_map or {}
        if default_outcome not in self._outcomes:
            raise InvalidStateError(
                f"Default outcome '{default_outcome}' is not one of the Concurrence's outcomes "
                f"{list(self._outcomes)}"
            )
        unknown = [o for o in outcome_map if o not in self._outcomes]
        if unknown:
            raise InvalidStateError(
                f"outcome_map gives outcomes {unknown} the Concurrence does not have "
                f"({list(self._outcomes)})"
            )
        for name, cb in (("outcome_cb", outcome_cb), ("child_termination_cb", child_termination_cb)):
            if cb is not None and not callable(cb):
                raise InvalidStateError(f"{name} {cb!r} is not callable")
        self._default_outcome = default_outcome
        self._outcome_map: dict[str, dict[str, str]] = {
            outcome: dict(conditions) for outcome, conditions in outcome_map.items()
        }
        self._outcome_cb = outcome_cb
        self._child_termination_cb = child_termination_cb
        self._states: dict[str, State] = {}
        self._remappings: dict[str, dict[str, str]] = {}
        self._child_outcomes: dict[str, str | None] = {}
        self._failures: dict[str, str] = {}
        self._terminate_early = False
        self._is_running = False
        self._init_transient()

    def _init_transient(self) -> None:
        # Reentrant: callbacks run under it and may preempt this container.
        self._cond = threading.Condition(threading.RLock())

    # -- construction ------------------------------------------------------------
    @staticmethod
    def add(label: str, state: State, remapping: Mapping[str, str] | None = None) -> State:
        """Add a child to the innermost open Concurrence."""
        self = Concurrence._currently_opened_container()
        if not isinstance(label, str) or not label:
            raise InvalidStateError(f"State labels must be non-empty strings, got {label!r}")
        if label in self._states:
            raise InvalidStateError(
                f"Attempting to add state with label '{label}', but this label is already used"
            )
        self._states[label] = state
        self._remappings[label] = dict(remapping or {})
        return state

    def check_consistency(self) -> None:
        # fix: an empty Concurrence would wait forever for a child to finish.
        if not self._states:
            raise InvalidConstructionError("Concurrence has no children")
        for outcome, conditions in self._outcome_map.items():
            for label, child_outcome in conditions.items():
                if label not in self._states:
                    raise InvalidStateError(
                        f"outcome_map['{outcome}'] names '{label}', which is not a child "
                        f"(children: {list(self._states)})"
                    )
                registered = self._states[label].get_registered_outcomes()
                if child_outcome not in registered:
                    raise InvalidTransitionError(
                        f"outcome_map['{outcome}'] waits for outcome '{child_outcome}' of "
                        f"'{label}', which only has outcomes {list(registered)}"
                    )

    # -- structure -------------------------------------------------------------------
    def get_children(self) -> dict[str, State]:
        return self._states

    def get_active_states(self) -> list[str]:
        with self._cond:
            if not self._is_running:
                return ["None"]
            return [label for label, outcome in self._child_outcomes.items() if outcome is None]

    def get_initial_states(self) -> list[str]:
        return list(self._states)

    def set_initial_state(self, initial_states: Sequence[str], userdata: Any = None) -> None:
        """All children always start; only the userdata is taken."""
        if userdata is not None:
            self.userdata.update(userdata)

    def get_internal_edges(self) -> list[tuple[str, str, str | None]]:
        return [
            (child_outcome, label, outcome)
            for outcome, conditions in self._outcome_map.items()
            for label, child_outcome in conditions.items()
        ]

    def is_running(self) -> bool:
        return self._is_running

    # -- preemption ----------------------------------------------------------------
    def request_preempt(self) -> None:
        """Set the flag and forward it to every child still running."""
        with self._cond:
            self._preempt_requested = True
            if self._is_running:
                self._preempt_running_children()

    def _preempt_running_children(self) -> None:
        for label, outcome in self._child_outcomes.items():
            if outcome is None:
                self._states[label].request_preempt()

    # -- running ------------------------------------------------------------------------
    def execute(self, parent_ud: Any = None) -> str | None:  # type: ignore[override]
        """Run every child in its own thread; wait for them; map their outcomes."""
        if parent_ud is None:
            parent_ud = UserData()
        self.check_consistency()
        cond = self._cond
        with cond:
            if self._is_running:
                raise InvalidStateError("Concurrence is already running")
            self._is_running = True
            self._child_outcomes = dict.fromkeys(self._states)
            self._failures = {}
            self._terminate_early = False
        try:
            self._copy_input_keys(parent_ud, self.userdata)
            with cond:
                if self._start_cbs:
                    self.call_start_cbs()
                if self._preempt_requested:
                    self._preempt_running_children()
            threads = self._start_children()
            self._wait_for_children()
            for thread in threads:
                thread.join(_JOIN_S)
            with cond:
                outcome = self._conclude()
                self._copy_output_keys(self.userdata, parent_ud)
                if self._termination_cbs:
                    self.call_termination_cbs(list(self._states), outcome)
            return outcome
        finally:
            with cond:
                self._is_running = False

    def _start_children(self) -> list[threading.Thread]:
        threads = []
        for label, state in self._states.items():
            view = Remapper(
                self.userdata,
                state.get_registered_input_keys(),
                state.get_registered_output_keys(),
                self._remappings[label],
                label,
            )
            thread = threading.Thread(
                target=self._run_child, args=(label, state, view),
                name=f"concurrence:{label}", daemon=True,
            )
            threads.append(thread)
        for thread in threads:
            thread.start()
        return threads

    def _run_child(self, label: str, state: State, view: Remapper) -> None:
        if self._transition_cbs:
            # as upstream: the transition callbacks run as each child starts and as it ends
            with self._cond:
                self.call_transition_cbs()
        try:
            outcome = state.execute(view)
            registered = state.get_registered_outcomes()
            if outcome not in registered:
                raise InvalidTransitionError(
                    f"Concurrent state '{label}' returned outcome '{outcome}', which is not one "
                    f"of its registered outcomes {list(registered)}"
                )
        except BaseException:
            with self._cond:
                self._failures[label] = traceback.format_exc()
                self._child_outcomes[label] = "<failed>"
                self._cond.notify_all()
            return
        with self._cond:
            self._child_outcomes[label] = outcome
            if self._transition_cbs:
                self.call_transition_cbs()
            if self._child_termination_cb is not None:
                try:
                    if self._child_termination_cb(dict(self._child_outcomes)):
                        self._terminate_early = True
                except Exception:
                    self._failures[f"{label} (child_termination_cb)"] = traceback.format_exc()
            self._cond.notify_all()

    def _running(self) -> list[str]:
        return [label for label, outcome in self._child_outcomes.items() if outcome is None]

    def _wait_for_children(self) -> None:
        cond = self._cond
        with cond:
            # Until all are done, or a callback or failure ends the others early.
            while self._running() and not self._terminate_early and not self._failures:
                cond.wait(_POLL_S)
                if log.is_shutdown():
                    return
            if self._running():
                self._preempt_running_children()
            while self._running():
                cond.wait(_POLL_S)
                if log.is_shutdown():
                    return

    def _conclude(self) -> str | None:
        """Outcome of the finished run (called with the condition held)."""
        for state in self._states.values():
            if state.preempt_requested():
                # Not serviced by the child: withdraw it so the next run starts clean.
                state.recall_preempt()
        if self._failures:
            label, tb = next(iter(self._failures.items()))
            raise InvalidStateError(f"Concurrent state '{label}' raised an exception: {tb}")
        outcomes = dict(self._child_outcomes)
        if log.debug_enabled():
            log.logdebug(f"Concurrent outcomes: {outcomes}")
        if self._preempt_requested:
            self.service_preempt()
            if _PREEMPTED in self._outcomes:
                return _PREEMPTED
            log.logwarn("Concurrence was preempted but has no 'preempted' outcome")
        outcome = self._default_outcome
        best = -1
        for candidate, conditions in self._outcome_map.items():
            if len(conditions) > best and all(
                outcomes.get(label) == wanted for label, wanted in conditions.items()
            ):
                outcome, best = candidate, len(conditions)
        if self._outcome_cb is not None:
            try:
                cb_outcome = self._outcome_cb(dict(outcomes))
            except Exception as ex:
                tb = traceback.format_exc()
                raise InvalidUserCodeError(
                    f"Could not execute outcome callback {self._outcome_cb!r}: {tb}", tb
                ) from ex
            if cb_outcome:
                if not isinstance(cb_outcome, str) or cb_outcome not in self._outcomes:
                    raise InvalidTransitionError(
                        f"outcome_cb returned {cb_outcome!r}, which is not one of the "
                        f"Concurrence's outcomes {list(self._outcomes)}"
                    )
                outcome = cb_outcome
            else:
                log.logwarn(f"outcome_cb returned nothing; using outcome '{outcome}'")
        return outcome
