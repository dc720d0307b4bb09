"""The compiled machine as a graph of nodes and edges, for rerun's graph view.

Built only from smach's public API (``get_children()``,
``get_internal_edges()``, ``get_initial_states()``,
``get_registered_outcomes()``), so it works on the project's core and on
upstream smach alike. Node ids are state paths (``GPSR/TASK_1/NAVIGATE``),
the same paths the executor's transition events name; a container's own
outcomes are nodes too (``GPSR/TASK_1#succeeded``) so that edges leaving a
container have somewhere to go.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from typing import Any

STATE_NODE = "state"
CONTAINER_NODE = "container"
OUTCOME_NODE = "outcome"


@dataclass(frozen=True)
class GraphNode:
    """One node: its id (the state path), label, kind, and the container it belongs to."""

    id: str
    label: str
    kind: str
    parent: str | None


@dataclass(frozen=True)
class GraphEdge:
    """A transition from one node to another on an outcome ("start" for a container's initial state)."""

    source: str
    target: str
    outcome: str


@dataclass(frozen=True)
class MachineGraph:
    """A whole machine: its root label, nodes and edges, in a stable order."""

    root: str
    nodes: tuple[GraphNode, ...]
    edges: tuple[GraphEdge, ...]
    index: Mapping[str, int] = field(default_factory=dict, compare=False)

    def to_dict(self) -> dict[str, Any]:
        """Plain data (for the trace's JSON event and for tests)."""
        return {
            "root": self.root,
            "nodes": [{"id": n.id, "label": n.label, "kind": n.kind, "parent": n.parent}
                      for n in self.nodes],
            "edges": [{"source": e.source, "target": e.target, "outcome": e.outcome}
                      for e in self.edges],
        }


def outcome_node_id(container_path: str, outcome: str) -> str:
    """The id of a container's outcome node."""
    return f"{container_path}#{outcome}"


def _is_container(state: Any) -> bool:
    return callable(getattr(state, "get_children", None))


def _outcomes(state: Any) -> list[str]:
    getter: Callable[[], Any] | None = getattr(state, "get_registered_outcomes", None)
    return sorted(str(o) for o in getter()) if getter else []


def build_machine_graph(machine: Any, root: str = "GPSR") -> MachineGraph:
    """Walk `machine` (a smach container) into a `MachineGraph` whose root node is `root`."""
    nodes: list[GraphNode] = [GraphNode(root, root, CONTAINER_NODE, None)]
    edges: list[GraphEdge] = []
    _walk(machine, root, nodes, edges)
    index = {n.id: i for i, n in enumerate(nodes)}
    return MachineGraph(root, tuple(nodes), tuple(edges), index)


def _walk(container: Any, path: str, nodes: list[GraphNode], edges: list[GraphEdge]) -> None:
    children: dict[str, Any] = dict(container.get_children())
    for outcome in _outcomes(container):
        nodes.append(GraphNode(outcome_node_id(path, outcome), outcome, OUTCOME_NODE, path))
    for label in children:
        child = children[label]
        child_path = f"{path}/{label}"
        kind = CONTAINER_NODE if _is_container(child) else STATE_NODE
        nodes.append(GraphNode(child_path, str(label), kind, path))
        if kind == CONTAINER_NODE:
            _walk(child, child_path, nodes, edges)
    try:
        initial = list(container.get_initial_states())
    except Exception:  # some containers (Concurrence) have no notion of one
        initial = []
    for label in initial:
        if label in children:
            edges.append(GraphEdge(path, f"{path}/{label}", "start"))
    known_outcomes = set(_outcomes(container))
    for outcome, source, target in container.get_internal_edges():
        if source not in children:
            continue
        if target is not None and target in children:
            target_id = f"{path}/{target}"
        else:
            # None (or a container outcome) ends the container with that outcome.
            name = str(target if target is not None else outcome)
            if name not in known_outcomes:
                known_outcomes.add(name)
                nodes.append(GraphNode(outcome_node_id(path, name), name, OUTCOME_NODE, path))
            target_id = outcome_node_id(path, name)
        edges.append(GraphEdge(f"{path}/{source}", target_id, str(outcome)))
