"""The words of the command summary: how a task and how a command ended (no ROS).

Both are `StrEnum`s, so a member is its summary word in JSON, CSV and the evaluation.
"""

from __future__ import annotations

import enum


class TaskOutcome(enum.StrEnum):
    """How one task of a plan ended (a row of the summary's ``outcomes``)."""

    SUCCEEDED = "succeeded"
    FAILED = "failed"
    SKIPPED = "skipped"      # its precondition failed, or the plan stopped before it
    CANCELLED = "cancelled"


class CommandOutcome(enum.StrEnum):
    """How a whole command ended (the summary's ``outcome``)."""

    SUCCEEDED = "succeeded"
    FAILED = "failed"
    CANCELLED = "cancelled"
    NOT_UNDERSTOOD = "not_understood"
