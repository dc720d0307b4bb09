"""Walking a machine tree through smach's public API only (works on both backends)."""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass
from typing import Any

import smach_compat as smach

__all__ = ["ContainerNode", "is_container", "walk", "child_path", "container_kind"]


def is_container(state: Any) -> bool:
    """Whether ``state`` has children (a StateMachine, Concurrence, Iterator...)."""
    container_cls = getattr(smach, "Container", None)
    if container_cls is not None and isinstance(state, container_cls):
        return True
    return callable(getattr(state, "get_children", None))


def container_kind(state: Any) -> str:
    """The container's smach class name (Sequence is reported as such)."""
    return type(state).__name__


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
