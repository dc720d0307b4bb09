"""Walking a machine tree through smach's public API only (works on both backends)."""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass
from typing import Any

import smach_compat as smach

__all__ = ["ContainerNode", "is_container", "walk", "child_path", "container_kind", "outcomes_of",
           "edges_of"]

#: Upstream smach keeps a state's outcomes in a set: their order, and that of the transitions
#: it adds for unmapped outcomes, changes from one process to the next (string hashing is
#: seeded per process). The core keeps the declaration order. So that a machine renders the
#: same every time, what is read here is sorted on upstream and left in order on the core.
SET_ORDERED = smach.BACKEND == "upstream"


def is_container(state: Any) -> bool:
    """Whether ``state`` has children (a StateMachine, Concurrence, Iterator...)."""
    container_cls = getattr(smach, "Container", None)
    if container_cls is not None and isinstance(state, container_cls):
        return True
    return callable(getattr(state, "get_children", None))


def container_kind(state: Any) -> str:
    """The container's smach class name (Sequence is reported as such)."""
    return type(state).__name__


def outcomes_of(container: Any) -> list[str]:
    """The container's outcomes: declaration order on the core, sorted on upstream."""
    outcomes = [str(o) for o in container.get_registered_outcomes()]
    return sorted(outcomes) if SET_ORDERED else outcomes


def edges_of(container: Any) -> list[tuple[str, str, str | None]]:
    """``get_internal_edges()`` as ``(outcome, source, target)`` strings (target None when
    unmapped): in smach's order on the core; on upstream grouped by source in the order of
    the children, each source's outcomes sorted."""
    edges = [(str(outcome), str(source), None if target is None else str(target))
             for outcome, source, target in container.get_internal_edges()]
    if not SET_ORDERED:
        return edges
    rank = {str(label): i for i, label in enumerate(container.get_children())}
    return sorted(edges, key=lambda e: (rank.get(e[1], len(rank)), e[1], e[0]))


def child_path(parent_path: str, label: str) -> str:
    return f"{parent_path}/{label}" if parent_path else label


@dataclass(frozen=True)
class ContainerNode:
    """One container of a tree, with its path (``ROOT/TASK_1/NAVIGATE``)."""

    path: str
    container: Any
    depth: int


def walk(machine: Any, root_path: str = "SM_ROOT") -> Iterator[ContainerNode]:
    """Every container of the tree, parents before children, children in order."""
    stack = [(root_path, machine, 0)]
    while stack:
        path, container, depth = stack.pop()
        yield ContainerNode(path, container, depth)
        children = list(container.get_children().items())
        for label, child in reversed(children):
            if is_container(child):
                stack.append((child_path(path, label), child, depth + 1))
