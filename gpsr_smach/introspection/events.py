"""Transition events with outcomes, for tracing and the executor.

smach's transition callback is told the new active states but not the
outcome that caused the transition. :func:`instrument` recovers it by
wrapping each state's ``execute`` (the wrapper delegates and records the
outcome it returns) and registering smach start/termination callbacks on
each container — public API only, so it works on both backends.

The wrapper is installed on the state instances themselves rather than by
swapping in wrapper states: the tree keeps its structure and identities, so
rendering, introspection, ``isinstance`` checks and preemption all see the
original states. :meth:`Instrumentation.remove` takes the wrappers off again
(an instrumented machine does not pickle until then).

Events are delivered to a sink, any ``callable(event)``; :class:`EventBus`
is a sink that fans out to subscribers.
"""

from __future__ import annotations

import threading
import time as _time
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from dataclasses import dataclass, field
from typing import Any

import smach_compat as smach

from .tree import walk
from .wrapping import Execute, ExecuteWrappers

__all__ = [
    "TransitionEvent",
    "StartEvent",
    "TerminationEvent",
    "MachineEvent",
    "EventSink",
    "EventBus",
    "Subscription",
    "EventRecorder",
    "Instrumentation",
    "instrument",
    "instrumented",
]


@dataclass(frozen=True)
class TransitionEvent:
    """A child of ``container_path`` returned ``outcome``; ``to_state`` runs next.

    ``to_state`` is None when the container ends (or runs children
    concurrently); ``time`` is when the outcome was returned.
    """

    container_path: str
    from_state: str
    outcome: str
    to_state: str | None
    time: float


@dataclass(frozen=True)
class StartEvent:
    """A container started in ``initial_states``."""

    container_path: str
    initial_states: tuple[str, ...]
    time: float


@dataclass(frozen=True)
class TerminationEvent:
    """A container ended in ``terminal_states`` with ``outcome``."""

    container_path: str
    terminal_states: tuple[str, ...]
    outcome: str | None
    time: float


MachineEvent = TransitionEvent | StartEvent | TerminationEvent
EventSink = Callable[[MachineEvent], None]


@dataclass
class Subscription:
    """Handle of one subscriber; ``cancel()`` (or leaving its ``with``) stops delivery."""

    bus: EventBus
    callback: EventSink

    def cancel(self) -> None:
        self.bus.unsubscribe(self)

    def __enter__(self) -> Subscription:
        return self

    def __exit__(self, *exc: object) -> None:
        self.cancel()


@dataclass
class EventBus:
    """A sink that delivers each event to every subscriber, in subscription order.

    A subscriber that raises is logged and skipped: observers never break
    the machine they observe.
    """

    _subscribers: list[Subscription] = field(default_factory=list)
    _lock: threading.Lock = field(default_factory=threading.Lock)

    def subscribe(self, callback: EventSink) -> Subscription:
        subscription = Subscription(self, callback)
        with self._lock:
            self._subscribers = [*self._subscribers, subscription]
        return subscription

    def unsubscribe(self, subscription: Subscription) -> None:
        with self._lock:
            self._subscribers = [s for s in self._subscribers if s is not subscription]

    def publish(self, event: MachineEvent) -> None:
        for subscription in self._subscribers:  # a snapshot: the list is replaced, not mutated
            try:
                subscription.callback(event)
            except Exception as ex:  # noqa: BLE001 - observers must not break the run
                smach.logerr(f"Machine event subscriber {subscription.callback!r} failed: {ex!r}")

    __call__ = publish


@dataclass
class EventRecorder:
    """A sink that keeps every event (thread-safe), for tests and summaries."""

    events: list[MachineEvent] = field(default_factory=list)
    _lock: threading.Lock = field(default_factory=threading.Lock)

    def __call__(self, event: MachineEvent) -> None:
        with self._lock:
            self.events.append(event)

    def transitions(self) -> list[TransitionEvent]:
        return [e for e in self.events if isinstance(e, TransitionEvent)]


@dataclass
class Instrumentation:
    """The wrappers and callbacks :func:`instrument` installed on one tree."""

    sink: EventSink
    clock: Callable[[], float]
    active: bool = True
    wrappers: ExecuteWrappers = field(default_factory=ExecuteWrappers)
    # Per sequential container (StateMachine, Iterator): the outcome returned
    # by its last child, waiting to learn which state runs next.
    _pending: dict[str, tuple[str, str, float]] = field(default_factory=dict)
    _observers: list[_ContainerObserver] = field(default_factory=list)

    def remove(self) -> None:
        """Stop emitting and restore every wrapped state's own ``execute``."""
        self.active = False
        self.wrappers.remove()
        for observer in self._observers:
            observer.inst = None
        self._observers.clear()

    def _emit(self, event: MachineEvent) -> None:
        if self.active:
            self.sink(event)

    def _flush(self, path: str, to_state: str | None) -> None:
        pending = self._pending.pop(path, None)
        if pending is not None:
            label, outcome, when = pending
            self._emit(TransitionEvent(path, label, outcome, to_state, when))


def _is_concurrent(container: Any) -> bool:
    concurrence = getattr(smach, "Concurrence", None)
    return concurrence is not None and isinstance(container, concurrence)


def _wrap_child(inst: Instrumentation, path: str, label: str, state: Any,
                concurrent: bool) -> None:
    def make(original: Execute) -> Execute:
        def execute(ud: Any, *args: Any, **kwargs: Any) -> Any:
            if not concurrent:
                inst._flush(path, label)  # the previous child's transition led here
            outcome = original(ud, *args, **kwargs)
            if inst.active:
                when = inst.clock()
                if concurrent:
                    inst._emit(TransitionEvent(path, label, str(outcome), None, when))
                else:
                    inst._pending[path] = (label, str(outcome), when)
            return outcome
        return execute

    inst.wrappers.wrap(state, make)


@dataclass
class _ContainerObserver:
    """The start/termination callbacks registered on one container.

    smach has no way to unregister a callback, so :meth:`Instrumentation.remove`
    detaches the observer instead (``inst = None``); a detached observer is
    inert and pickles, so the machine pickles again.
    """

    path: str
    inst: Instrumentation | None

    def on_start(self, ud: Any, initial_states: Any) -> None:
        inst = self.inst
        if inst is not None:
            inst._pending.pop(self.path, None)
            inst._emit(StartEvent(self.path, tuple(map(str, initial_states)), inst.clock()))

    def on_termination(self, ud: Any, terminal_states: Any, outcome: Any) -> None:
        inst = self.inst
        if inst is not None:
            inst._flush(self.path, None)
            if isinstance(terminal_states, str):  # upstream's Iterator passes a bare label
                terminal_states = [terminal_states]
            inst._emit(TerminationEvent(self.path, tuple(map(str, terminal_states)),
                                        None if outcome is None else str(outcome), inst.clock()))


def _observe_container(inst: Instrumentation, path: str, container: Any) -> None:
    observer = _ContainerObserver(path, inst)
    container.register_start_cb(observer.on_start)
    container.register_termination_cb(observer.on_termination)
    inst._observers.append(observer)


def instrument(machine: Any, sink: EventSink, root_path: str = "SM_ROOT",
               clock: Callable[[], float] = _time.time) -> Instrumentation:
    """Make ``machine`` report every start, transition and termination to ``sink``.

    Apply it to the finished tree before it runs; states added afterwards are
    not covered. ``container_path`` values are ``root_path/LABEL/...``.
    ``clock`` stamps events (pass a ROS clock's seconds for simulated time).
    Events of a Concurrence's children arrive from their threads.
    """
    inst = Instrumentation(sink=sink, clock=clock)
    for node in walk(machine, root_path):
        _observe_container(inst, node.path, node.container)
        concurrent = _is_concurrent(node.container)
        for label, child in node.container.get_children().items():
            # Containers among the children are wrapped here, observed when walk() reaches them.
            _wrap_child(inst, node.path, str(label), child, concurrent)
    return inst


@contextmanager
def instrumented(machine: Any, sink: EventSink, root_path: str = "SM_ROOT",
                 clock: Callable[[], float] = _time.time) -> Iterator[Instrumentation]:
    """:func:`instrument` for the duration of a ``with`` block."""
    inst = instrument(machine, sink, root_path, clock)
    try:
        yield inst
    finally:
        inst.remove()
