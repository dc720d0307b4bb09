"""The errors of the leaf states (one base class, so callers can catch them together)."""

from __future__ import annotations


class SkillStateError(Exception):
    """Base class of every error raised by a leaf state or its skill context."""


class UnknownSkillError(SkillStateError):
    """A skill name that is not one of the robot's skills (see `states.skill_context.SKILLS`)."""


class GoalUnavailable(SkillStateError):
    """The goal of a skill cannot be built now (the robot does not know where a thing is, ...).

    Raised by a goal factory; the action state then ends `aborted` with `reason` and `message`,
    without sending anything, so the task fails with words a person can understand.
    """

    def __init__(self, reason: str, message: str) -> None:
        super().__init__(message)
        self.reason = reason
        self.message = message
