"""The gpsr_interfaces actions the leaf states use, imported in one place.

mypy treats the generated ``gpsr_interfaces`` package as untyped (pyproject.toml),
so these names are ``Any`` to it.
"""

from __future__ import annotations

from gpsr_interfaces.action import (
    Attend,
    FindObjects,
    FindPeople,
    FollowPerson,
    Grasp,
    GuidePerson,
    Listen,
    Look,
    MoveArm,
    Navigate,
    Release,
    Say,
    WaitForDoor,
)

__all__ = [
    "Attend", "FindObjects", "FindPeople", "FollowPerson", "Grasp", "GuidePerson", "Listen",
    "Look", "MoveArm", "Navigate", "Release", "Say", "WaitForDoor",
]
