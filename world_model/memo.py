"""Results kept per arena: geometry worked out once for an arena (its walls, where people may
stand, which views see which spots) and reused by every later question about the same arena.

An `Arena` holds dicts, so it cannot be a dict key itself; the table is keyed by the arena
object's identity and dropped when the arena is garbage-collected, so a new arena built at
the same address never reads an old one's results.
"""

from __future__ import annotations

import threading
import weakref
from collections.abc import Callable, Hashable
from typing import Any, TypeVar

from world_model.arena import Arena

T = TypeVar("T")

_tables: dict[int, dict[Hashable, Any]] = {}
_lock = threading.Lock()


def per_arena(arena: Arena, key: Hashable, build: Callable[[], T]) -> T:
    """The value kept for ``(arena, key)``, built by ``build()`` the first time it is asked
    for (two threads asking at once may both build it; the first result is kept)."""
    with _lock:
        table = _tables.get(id(arena))
        if table is None:
            table = _tables[id(arena)] = {}
            weakref.finalize(arena, _tables.pop, id(arena), None)
        if key in table:
            return table[key]  # type: ignore[no-any-return]
    value = build()
    with _lock:
        return table.setdefault(key, value)  # type: ignore[no-any-return]
