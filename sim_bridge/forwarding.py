"""`Forward`: an attribute of the `Simulation` whose value lives in one of its parts.

The simulation was one class whose state the skills, the node and the tests read and write
as plain attributes (`sim.now`, `sim.walkers`, `sim.drift_active`). Its parts now own that
state; forwarding keeps every such attribute readable and assignable where it was, with one
owner for the value, instead of a copy that could go stale.
"""

from __future__ import annotations

from typing import Any, Generic, TypeVar, cast, overload

T = TypeVar("T")


class Forward(Generic[T]):
    """Reads and writes `owner.<part>.<name>`; `name` defaults to the attribute's own name."""

    def __init__(self, part: str, name: str = "") -> None:
        self.part = part
        self.name = name

    def __set_name__(self, owner: type, name: str) -> None:
        self.name = self.name or name

    @overload
    def __get__(self, obj: None, owner: type | None = None) -> Forward[T]: ...

    @overload
    def __get__(self, obj: object, owner: type | None = None) -> T: ...

    def __get__(self, obj: object | None, owner: type | None = None) -> Forward[T] | T:
        if obj is None:
            return self
        return cast(T, getattr(getattr(obj, self.part), self.name))

    def __set__(self, obj: Any, value: T) -> None:
        setattr(getattr(obj, self.part), self.name, value)
