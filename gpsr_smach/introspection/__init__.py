"""Introspection of running machines, on smach's public API only.

* :mod:`.render` — a machine tree as text (``to_text``) or Graphviz (``to_dot``);
* :mod:`.events` — every start, transition (with its outcome) and termination
  as events (``instrument``, ``EventBus``), for tracing and the executor;
* :mod:`.server` — the ROS 2 introspection server (imports rclpy; import it
  explicitly).

Everything here works with both backends of ``smach_compat``.
"""

from .events import (
    EventBus,
    EventRecorder,
    Instrumentation,
    MachineEvent,
    StartEvent,
    Subscription,
    TerminationEvent,
    TransitionEvent,
    instrument,
    instrumented,
)
from .render import to_dot, to_text
from .tree import ContainerNode, walk

__all__ = [
    "to_text",
    "to_dot",
    "walk",
    "ContainerNode",
    "TransitionEvent",
    "StartEvent",
    "TerminationEvent",
    "MachineEvent",
    "EventBus",
    "Subscription",
    "EventRecorder",
    "Instrumentation",
    "instrument",
    "instrumented",
]
