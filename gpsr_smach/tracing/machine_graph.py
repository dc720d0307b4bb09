"""The compiled machine as a graph of nodes and edges, for rerun's graph view.

Built with the introspection module's structure walk, which uses only smach's
public API (``get_children()``, ``get_internal_edges()``,
``get_initial_states()``, ``get_registered_outcomes()``), so it works on the
project's core and on upstream smach alike. Node ids are state paths
(``SM_ROOT/TASK_1/NAVIGATE``), the same paths `instrument()`'s events name when
given the same root; a container's own outcomes are nodes too
(``SM_ROOT/TASK_1#succeeded``) so that edges leaving a container have somewhere
to go.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

from gpsr_smach.introspection.tree import child_path, edges_of, is_container, walk

STATE_NODE = "state"
CONTAINER_NODE = "container"
OUTCOME_NODE = "outcome"
#: The root path `gpsr_smach.introspection.instrument` uses unless told otherwise.
DEFAULT_ROOT = "SM_ROOT"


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
    """A whole machine: its root path, nodes and edges, in a stable order."""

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


def _outcomes(state: Any) -> list[str]:
    getter = getattr(state, "get_registered_outcomes", None)
    return sorted(str(o) for o in getter()) if callable(getter) else []


def build_machine_graph(machine: Any, root: str = DEFAULT_ROOT) -> MachineGraph:
    """Walk `machine` (a smach container) into a `MachineGraph` whose root node is `root`."""
    nodes: list[GraphNode] = [GraphNode(root, root, CONTAINER_NODE, None)]
    edges: list[GraphEdge] = []
    for container in walk(machine, root):
        _add_container(container.path, container.container, nodes, edges)
    # walk() gives parents before children, so a child container's own nodes come after its
    # siblings; order nodes by path so that each container's nodes stay together.
    nodes.sort(key=lambda n: (n.id != root, n.id))
    index = {n.id: i for i, n in enumerate(nodes)}
    return MachineGraph(root, tuple(nodes), tuple(edges), index)


def _add_container(path: str, container: Any, nodes: list[GraphNode],
                   edges: list[GraphEdge]) -> None:
    children: dict[str, Any] = {str(k): v for k, v in container.get_children().items()}
    outcomes = _outcomes(container)
    for outcome in outcomes:
        nodes.append(GraphNode(outcome_node_id(path, outcome), outcome, OUTCOME_NODE, path))
    for label, child in children.items():
        kind = CONTAINER_NODE if is_container(child) else STATE_NODE
        nodes.append(GraphNode(child_path(path, label), label, kind, path))
    try:
        initial = [str(s) for s in container.get_initial_states()]
    except Exception:  # a container without a notion of an initial state
        initial = []
    for label in initial:
        if label in children:
            edges.append(GraphEdge(path, child_path(path, label), "start"))
    known = set(outcomes)
    for outcome, source, target in edges_of(container):  # a stable order on upstream too
        if source not in children:
            continue
        if target is not None and target in children:
            target_id = child_path(path, target)
        else:
            # None (or a container outcome) ends the container with that outcome.
            name = target if target is not None else outcome
            if name not in known:
                known.add(name)
                nodes.append(GraphNode(outcome_node_id(path, name), name, OUTCOME_NODE, path))
            target_id = outcome_node_id(path, name)
        edges.append(GraphEdge(child_path(path, source), target_id, outcome))
