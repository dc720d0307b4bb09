"""Render a machine tree as readable text or as Graphviz DOT.

Built only on smach's public API (``get_children``, ``get_internal_edges``,
``get_registered_outcomes``, ``get_initial_states``, ``get_active_states``),
so it renders machines of the built-in core and of upstream smach alike.
Active states are marked, in a running machine as seen at the time of the
call. Outcomes and transitions come in declaration order on the core, sorted
on upstream (whose sets have no stable order: `tree.SET_ORDERED`), so the
same machine renders the same text every time.
"""

from __future__ import annotations

from typing import Any

from .tree import child_path, container_kind, edges_of, is_container, outcomes_of

__all__ = ["to_text", "to_dot"]


def _edges_by_source(container: Any) -> dict[str, list[tuple[str, str | None]]]:
    edges: dict[str, list[tuple[str, str | None]]] = {}
    for outcome, source, target in edges_of(container):
        edges.setdefault(source, []).append((outcome, target))
    return edges


def _active(container: Any) -> set[str]:
    return {label for label in container.get_active_states() if label != "None"}


def _target_text(container: Any, outcome: str, target: str | None) -> str:
    outcomes = set(container.get_registered_outcomes())
    children = container.get_children()
    if target is None:
        # Unmapped: terminates with the same-named outcome, if there is one.
        return f"[{outcome}]" if outcome in outcomes else "(unmapped)"
    if target in children:
        return target
    return f"[{target}]"


def to_text(machine: Any, name: str = "SM_ROOT") -> str:
    """An indented outline: containers, their states, transitions and outcomes.

    ``*`` marks active states, ``(initial)`` the initial ones; ``[x]`` is
    the container outcome ``x``.
    """
    lines: list[str] = []

    def header(label: str, state: Any) -> str:
        text = f"{label} <{type(state).__name__}>"
        if is_container(state):
            text += " outcomes: " + ", ".join(outcomes_of(state))
        return text

    def render(container: Any, indent: str) -> None:
        edges = _edges_by_source(container)
        active = _active(container)
        initial = set(container.get_initial_states())
        for label, child in container.get_children().items():
            marks = ""
            if label in initial:
                marks += " (initial)"
            if label in active:
                marks += " (active)"
            lines.append(f"{indent}{'*' if label in active else '-'} {header(label, child)}{marks}")
            for outcome, target in edges.get(label, []):
                lines.append(f"{indent}    {outcome} -> {_target_text(container, outcome, target)}")
            if is_container(child):
                render(child, indent + "    ")

    lines.append(header(name, machine) + (" (running)" if _active(machine) else ""))
    render(machine, "  ")
    return "\n".join(lines) + "\n"


def _q(text: str) -> str:
    return '"' + text.replace("\\", "\\\\").replace('"', '\\"') + '"'


def to_dot(machine: Any, name: str = "SM_ROOT") -> str:
    """A Graphviz digraph: one cluster per container, its outcomes as end nodes.

    Node ids are container paths (``SM_ROOT/TASK/STATE``); container outcomes
    are ``<path>/:<outcome>``. Active states are filled.
    """
    out: list[str] = [
        f"digraph {_q(name)} {{",
        "  compound=true;",
        "  node [shape=box, style=rounded, fontname=Helvetica];",
        "  edge [fontname=Helvetica, fontsize=10];",
    ]
    edges: list[str] = []

    def entry(path: str, state: Any) -> tuple[str, str | None]:
        """The node an edge into ``state`` points at, and the cluster it enters."""
        if not is_container(state):
            return path, None
        children = state.get_children()
        initial = [label for label in state.get_initial_states() if label in children]
        if not initial:
            return f"{path}/:entry", f"cluster_{path}"
        first = initial[0]
        node, _ = entry(child_path(path, first), children[first])
        return node, f"cluster_{path}"

    def outcome_node(path: str, outcome: str) -> str:
        return f"{path}/:{outcome}"

    def render(container: Any, path: str, indent: str) -> None:
        out.append(f"{indent}subgraph {_q('cluster_' + path)} {{")
        out.append(f"{indent}  label={_q(path.rsplit('/', 1)[-1] + ' <' + container_kind(container) + '>')};")
        children = container.get_children()
        active = _active(container)
        initial = set(container.get_initial_states())
        if not children:
            out.append(f"{indent}  {_q(path + '/:entry')} [shape=point];")
        for outcome in outcomes_of(container):
            out.append(f"{indent}  {_q(outcome_node(path, outcome))} "
                       f"[label={_q(outcome)}, shape=ellipse, style=filled, "
                       "fillcolor=lightgrey];")
        for label, child in children.items():
            cpath = child_path(path, label)
            if is_container(child):
                render(child, cpath, indent + "  ")
                continue
            attrs = [f"label={_q(label)}"]
            if label in active:
                attrs.append('style="rounded,filled", fillcolor=gold')
            if label in initial:
                attrs.append("penwidth=2")
            out.append(f"{indent}  {_q(cpath)} [{', '.join(attrs)}];")
        outcomes = set(map(str, container.get_registered_outcomes()))
        for outcome, source, target in edges_of(container):
            if source not in children:
                continue
            child = children[source]
            tail = (outcome_node(child_path(path, source), outcome) if is_container(child)
                    else child_path(path, source))
            attrs = [f"label={_q(outcome)}"]
            if target is None:
                if outcome not in outcomes:
                    continue  # unmapped and no outcome to fall to: nothing to draw
                head, lhead = outcome_node(path, outcome), None
                attrs.append("style=dashed")
            elif target in children:
                head, lhead = entry(child_path(path, target), children[target])
            else:
                head, lhead = outcome_node(path, target), None
            if lhead:
                attrs.append(f"lhead={_q(lhead)}")
            edges.append(f"  {_q(tail)} -> {_q(head)} [{', '.join(attrs)}];")
        out.append(f"{indent}}}")

    render(machine, name, "  ")
    out.extend(edges)
    out.append("}")
    return "\n".join(out) + "\n"
