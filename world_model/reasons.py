"""The reason codes of skill results, as one enum (no ROS).

`Reason` mirrors `gpsr_interfaces/msg/Reason.msg` member for member (a test
parses the .msg text to keep the two equal). It is a `StrEnum`, so a member
compares equal to its code and serialises to it in JSON and YAML: code that
branches on a reason names the member, never a quoted string.
"""

from __future__ import annotations

import enum


class Reason(enum.StrEnum):
    """Why a skill (or a task of a plan) ended the way it did; see Reason.msg."""

    OK = "OK"
    NOT_FOUND = "NOT_FOUND"
    UNREACHABLE = "UNREACHABLE"
    BLOCKED = "BLOCKED"
    NOT_HOLDING = "NOT_HOLDING"
    OUT_OF_REACH = "OUT_OF_REACH"
    SLIPPED = "SLIPPED"
    NO_SPEECH = "NO_SPEECH"
    NOT_UNDERSTOOD = "NOT_UNDERSTOOD"
    CANCELLED = "CANCELLED"
    TIMEOUT = "TIMEOUT"
    INVALID_GOAL = "INVALID_GOAL"
    INTERNAL = "INTERNAL"
    BUSY = "BUSY"
    PERSON_LAGGING = "PERSON_LAGGING"
    PERSON_STOPPED = "PERSON_STOPPED"
    PLAN_STOPPED = "PLAN_STOPPED"
