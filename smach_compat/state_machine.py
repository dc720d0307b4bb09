"""StateMachine: children run one at a time, chosen by outcome transitions."""

from __future__ import annotations

import threading
import traceback
from collections.abc import Iterable, Mapping, Sequence
from typing import Any

from . import log
from .container import Container
from .exceptions import InvalidStateError, InvalidTransitionError, InvalidUserCodeError
from .state import State, declaration_epoch
from .user_data import Remapper, UserData

__all__ = ["StateMachine"]

_PREEMPTED = "preempted"


class StateMachine(Container):
    """A finite state machine over labelled child states.

    Each child's outcome maps to the label of the next child, to one of the
    machine's outcomes, or to ``None`` (terminate with the same-named outcome).
    """

    _TRANSIENT = ("_lock", "_views", "_checked_key")

    def __init__(
        self,
        outcomes: Iterable[str],
        input_keys: Iterable[str] = (),
        output_keys: Iterable[str] = (),
    ) -> None:
        Container.__init__(self, outcomes, input_keys, output_keys)
        self._states: dict[str, State] = {}
        self._transitions: dict[str, dict[str, str | None]] = {}
        self._remappings: dict[str, dict[str, str]] = {}
        self._initial_state_label: str | None = None
        self._current_label: str | None = None
        self._current_state: State | None = None
        self._is_running = False
        # The child the pending preempt has been forwarded to.
        self._preempted_state: State | None = None
        # add_auto: the last state's outcomes still waiting for the next state.
        self._last_added_label: str | None = None
        self._connector_outcomes: list[str] = []
        # Bumped by every change of this machine's structure (cache key).
        self._version = 0
        self._init_transient()

    def _init_transient(self) -> None:
        # Held except while a child executes (as upstream), so a preempt from
        # another thread never lands between "child returned" and "next chosen".
        # Reentrant: callbacks run under it and may preempt this machine.
        self._lock = threading.RLock()
        # Children's userdata views, kept across runs while the structure,
        # the declarations (epoch) and the userdata object are unchanged.
        self._views: dict[str, tuple[State, Remapper]] = {}
        self._checked_key: tuple[Any, ...] | None = None

    # -- construction ----------------------------------------------------------
    @staticmethod
    def add(
        label: str,
        state: State,
        transitions: Mapping[str, str | None] | None = None,
        remapping: Mapping[str, str] | None = None,
    ) -> State:
        """Add a state to the innermost open StateMachine (staticmethod, as smach)."""
        self = StateMachine._currently_opened_container()
        return self._add(label, state, transitions, remapping)

    @staticmethod
    def add_auto(
        label: str,
        state: State,
        connector_outcomes: Iterable[str],
        transitions: Mapping[str, str | None] | None = None,
        remapping: Mapping[str, str] | None = None,
    ) -> State:
        """Add a state whose ``connector_outcomes`` lead to the next state added."""
        self = StateMachine._currently_opened_container()
        return self._add_auto(label, state, list(connector_outcomes), transitions, remapping)

    def _add_auto(
        self,
        label: str,
        state: State,
        connector_outcomes: list[str],
        transitions: Mapping[str, str | None] | None,
        remapping: Mapping[str, str] | None,
    ) -> State:
        registered = state.get_registered_outcomes()
        missing = [o for o in connector_outcomes if o not in registered]
        if missing:
            # InvalidStateError, as upstream raises here
            raise InvalidStateError(
                f"Cannot auto-connect state '{label}' by outcomes {missing}: it only has "
                f"outcomes {list(registered)}"
            )
        self._add(label, state, transitions, remapping)
        self._last_added_label = label
        self._connector_outcomes = connector_outcomes
        return state

    def _add(
        self,
        label: str,
        state: State,
        transitions: Mapping[str, str | None] | None,
        remapping: Mapping[str, str] | None,
    ) -> State:
        if not isinstance(label, str) or not label:
            raise InvalidStateError(f"State labels must be non-empty strings, got {label!r}")
        if label in self._states:
            raise InvalidStateError(
                f"Attempting to add state with label '{label}', but this label is already used"
            )
        registered = state.get_registered_outcomes()
        transitions = dict(transitions or {})
        unknown = [o for o in transitions if o not in registered]
        if unknown:
            raise InvalidTransitionError(
                f"State '{label}' has transitions from outcomes {unknown} it does not register "
                f"(its outcomes: {list(registered)})"
            )
        for outcome in registered:
            transitions.setdefault(outcome, None)
        if self._initial_state_label is None:
            self._initial_state_label = label
        self._version += 1
        self._states[label] = state
        self._transitions[label] = transitions
        self._remappings[label] = dict(remapping or {})
        # Auto-connect the previous add_auto state to this one.
        if self._last_added_label is not None and self._connector_outcomes:
            for outcome in self._connector_outcomes:
                self._transitions[self._last_added_label][outcome] = label
        self._last_added_label = None
        self._connector_outcomes = []
        return state

    def check_consistency(self) -> None:
        """Raise on the first edge or state the machine could not run (**fix**)."""
        if not self._states:
            raise InvalidStateError("State machine has no states")
        if self._initial_state_label not in self._states:
            raise InvalidStateError(
                f"Initial state '{self._initial_state_label}' is not a state of this machine "
                f"(states: {list(self._states)})"
            )
        outcomes = self._outcomes
        for label, state in self._states.items():
            transitions = self._transitions[label]
            for outcome in state.get_registered_outcomes():
                if outcome not in transitions:
                    transitions[outcome] = None  # registered after add: unmapped
            for outcome, target in transitions.items():
                if target is None:
                    if outcome not in outcomes:
                        raise InvalidTransitionError(
                            f"Outcome '{outcome}' of state '{label}' is not mapped, and the "
                            f"machine has no outcome of that name (outcomes: {list(outcomes)})"
                        )
                elif target not in self._states and target not in outcomes:
                    raise InvalidTransitionError(
                        f"Transition '{label}':'{outcome}' -> '{target}' goes to neither a state "
                        f"({list(self._states)}) nor an outcome ({list(outcomes)}) of the machine"
                    )

    # -- structure -------------------------------------------------------------
    def get_children(self) -> dict[str, State]:
        return self._states

    def get_active_states(self) -> list[str]:
        return [str(self._current_label)]

    def get_initial_states(self) -> list[str]:
        return [str(self._initial_state_label)]

    def set_initial_state(self, initial_states: Sequence[str], userdata: Any = None) -> None:
        if isinstance(initial_states, str):
            initial_states = [initial_states]
        if len(initial_states) > 1:
            raise InvalidStateError("A state machine has exactly one initial state")
        if initial_states:
            if initial_states[0] not in self._states:
                raise InvalidStateError(
                    f"Cannot start in '{initial_states[0]}': not a state of this machine"
                )
            self._initial_state_label = initial_states[0]
            self._version += 1
        if userdata is not None:
            self.userdata.update(userdata)

    def get_internal_edges(self) -> list[tuple[str, str, str | None]]:
        return [
            (outcome, label, target)
            for label, transitions in self._transitions.items()
            for outcome, target in transitions.items()
        ]

    def is_running(self) -> bool:
        return self._is_running

    # -- preemption --------------------------------------------------------------
    def request_preempt(self) -> None:
        """Set the flag and forward it to the active child."""
        with self._lock:
            self._preempt_requested = True
            if self._is_running and self._current_state is not None:
                self._preempted_state = self._current_state
                self._current_state.request_preempt()

    # -- running -------------------------------------------------------------------
    def execute(self, parent_ud: Any = None) -> str | None:  # type: ignore[override]
        """Run from the initial state until a container outcome is reached."""
        if parent_ud is None:
            parent_ud = UserData()
        lock = self._lock
        with lock:
            key = (self._version, declaration_epoch(), self.userdata)
            if self._checked_key != key:
                self._views = {}
                self.check_consistency()
                self._checked_key = key
            if self._is_running:
                raise InvalidStateError("State machine is already running")
            self._is_running = True
            try:
                return self._run(parent_ud)
            finally:
                self._is_running = False
                self._current_label = None
                self._current_state = None
                self._preempted_state = None

    def _run(self, parent_ud: Any) -> str | None:
        # Locals for the hot loop; the lock is held on entry.
        lock = self._lock
        states = self._states
        all_transitions = self._transitions
        remappings = self._remappings
        outcomes = self._outcomes
        ud = self.userdata
        debug = log.debug_enabled()
        shutdown = log.is_shutdown
        views = self._views

        self._copy_input_keys(parent_ud, ud)
        label: str = self._initial_state_label  # type: ignore[assignment]
        state = states[label]
        self._current_label, self._current_state = label, state
        if debug:
            log.logdebug(f"State machine starting in initial state '{label}' with userdata "
                         f"{ud.keys()}")
        if self._start_cbs:
            self.call_start_cbs()

        container_outcome: str | None = None
        while True:
            entry = views.get(label)
            if entry is not None and entry[0] is state:
                view = entry[1]
            else:
                view = Remapper(
                    ud,
                    state.get_registered_input_keys(),
                    state.get_registered_output_keys(),
                    remappings[label],
                    label,
                )
                if isinstance(state, State):  # else its declarations may change unseen
                    views[label] = (state, view)
            if self._preempt_requested and self._preempted_state is not state:
                # Preempted between states: the next one starts preempted.
                self._preempted_state = state
                state.request_preempt()
            lock.release()
            try:
                outcome = state.execute(view)
            except InvalidUserCodeError:
                log.logerr(f"State '{label}' failed to execute.")
                raise
            except Exception as ex:
                tb = traceback.format_exc()
                raise InvalidUserCodeError(
                    f"Could not execute state '{label}' of type {type(state).__name__}: {tb}", tb
                ) from ex
            finally:
                lock.acquire()

            transitions = all_transitions[label]
            if outcome in transitions:
                target = transitions[outcome]
            else:
                raise self._bad_outcome(label, state, outcome)

            if self._preempt_requested:
                if state.preempt_requested():
                    # The child ignored the preempt: run nothing further.
                    state.recall_preempt()
                    if _PREEMPTED in outcomes:
                        self.service_preempt()
                        self._preempted_state = None
                        container_outcome = _PREEMPTED
                        break
                elif self._preempted_state is state:
                    # The child serviced it: the preempt is handled.
                    self._preempt_requested = False
                    self._preempted_state = None

            if target in states:
                if debug:
                    log.logdebug(f"State machine transitioning '{label}':'{outcome}'-->'{target}'")
                label = target  # type: ignore[assignment]
                state = states[label]
                self._current_label, self._current_state = label, state
                if self._transition_cbs:
                    self.call_transition_cbs()
                if shutdown():
                    log.logwarn("State machine stopped by the shutdown check")
                    break
                continue
            if target is None:
                target = outcome
            if target in outcomes:
                container_outcome = target
                break
            raise InvalidTransitionError(
                f"Outcome '{outcome}' of state '{label}' goes to '{target}', which is neither a "
                "state nor an outcome of this machine"
            )

        if debug:
            log.logdebug(f"State machine terminating '{label}':'{container_outcome}'")
        self._copy_output_keys(ud, parent_ud)
        self._is_running = False
        if self._termination_cbs:
            self.call_termination_cbs([label], container_outcome)
        return container_outcome

    def _bad_outcome(self, label: str, state: State, outcome: Any) -> InvalidTransitionError:
        registered = state.get_registered_outcomes()
        if outcome not in registered:
            return InvalidTransitionError(
                f"Attempted to return outcome '{outcome}' from state '{label}' of type "
                f"{type(state).__name__}, which only has registered outcomes {list(registered)}"
            )
        return InvalidTransitionError(
            f"Outcome '{outcome}' of state '{label}' is not bound to any transition target"
        )
