"""Sequence: a StateMachine whose states are chained by one connector outcome."""

from __future__ import annotations

from collections.abc import Iterable, Mapping

from .state import State
from .state_machine import StateMachine

__all__ = ["Sequence"]


class Sequence(StateMachine):
    """States run in the order added; ``connector_outcome`` leads to the next.

    **fix**: the last state's connector outcome, when left unmapped, ends the
    sequence with that outcome if the container has it; otherwise ``close()``
    (and ``execute``) raise instead of returning None as upstream does. That is
    the general rule for unmapped outcomes, checked by ``check_consistency``.
    """

    def __init__(
        self,
        outcomes: Iterable[str],
        connector_outcome: str,
        input_keys: Iterable[str] = (),
        output_keys: Iterable[str] = (),
    ) -> None:
        StateMachine.__init__(self, outcomes, input_keys, output_keys)
        self._connector_outcome = connector_outcome

    @staticmethod
    def add(  # type: ignore[override]
        label: str,
        state: State,
        transitions: Mapping[str, str | None] | None = None,
        remapping: Mapping[str, str] | None = None,
    ) -> State:
        """Append a state; the previous state's connector outcome leads to it."""
        self = Sequence._currently_opened_container()
        return self._add_auto(label, state, [self._connector_outcome], transitions, remapping)
