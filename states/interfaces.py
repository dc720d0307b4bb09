"""The gpsr_interfaces actions the leaf states use, imported in one place.

mypy resolves ``gpsr_interfaces`` to the interface sources in the checkout (a namespace
package of .action files), not to the generated Python package, so the generated classes
are imported here once and typed as ``Any``.
"""

from __future__ import annotations

from typing import Any

from gpsr_interfaces import action as _action  # type: ignore[attr-defined]

Attend: Any = _action.Attend  # type: ignore[attr-defined]
FindObjects: Any = _action.FindObjects  # type: ignore[attr-defined]
FindPeople: Any = _action.FindPeople  # type: ignore[attr-defined]
FollowPerson: Any = _action.FollowPerson  # type: ignore[attr-defined]
Grasp: Any = _action.Grasp  # type: ignore[attr-defined]
GuidePerson: Any = _action.GuidePerson  # type: ignore[attr-defined]
Listen: Any = _action.Listen  # type: ignore[attr-defined]
Look: Any = _action.Look  # type: ignore[attr-defined]
MoveArm: Any = _action.MoveArm  # type: ignore[attr-defined]
Navigate: Any = _action.Navigate  # type: ignore[attr-defined]
Release: Any = _action.Release  # type: ignore[attr-defined]
Say: Any = _action.Say  # type: ignore[attr-defined]
WaitForDoor: Any = _action.WaitForDoor  # type: ignore[attr-defined]
