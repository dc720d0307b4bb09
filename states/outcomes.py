"""The outcomes of a leaf (action client) state, as one enum (no ROS).

`ActionOutcome` is a `StrEnum`: a member is its smach outcome word, so transitions keyed
by strings, rendered machines and JSON records stay as they were.
"""

from __future__ import annotations

import enum


class ActionOutcome(enum.StrEnum):
    """How one skill call ended, as its leaf state's smach outcome."""

    SUCCEEDED = "succeeded"
    ABORTED = "aborted"          # the server aborted, or succeeded with success=false
    CANCELLED = "cancelled"      # the server cancelled the goal
    REJECTED = "rejected"        # the server did not accept the goal
    TIMEOUT = "timeout"          # no result within the sim-time bound or the wall cap
    UNAVAILABLE = "unavailable"  # no server within server_wait, or it vanished mid-goal
    PREEMPTED = "preempted"      # the state was preempted (the goal was cancelled by us)
