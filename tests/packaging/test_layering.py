"""The dependency rules of DESIGN.md that the skill registry relies on, checked on the source
(ast over every module, imports inside functions included): `states` and `sim_bridge` never
import each other, and `world_model`, the bottom package both read, imports no other project
package and no ROS."""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
ROS = ("rclpy", "gpsr_interfaces", "action_msgs", "rcl_interfaces", "std_srvs", "rosidl_runtime_py")

#: package -> the top-level packages it must never import.
FORBIDDEN: dict[str, tuple[str, ...]] = {
    "states": ("sim_bridge",),
    "sim_bridge": ("states",),
    "world_model": ("states", "sim_bridge", "gpsr_smach", "interpretation", *ROS),
}


def imported_packages(path: Path) -> set[str]:
    """The top-level packages a module imports (absolute imports; relative ones stay inside)."""
    found: set[str] = set()
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"), filename=str(path))):
        if isinstance(node, ast.Import):
            found.update(alias.name.split(".")[0] for alias in node.names)
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            found.add(node.module.split(".")[0])
    return found


def test_the_check_sees_imports_in_functions_too(tmp_path: Path) -> None:
    module = tmp_path / "m.py"
    module.write_text("def f():\n    from sim_bridge.skills import SKILLS\n    import states.look\n")
    assert imported_packages(module) == {"sim_bridge", "states"}


@pytest.mark.parametrize("package", sorted(FORBIDDEN))
def test_a_package_never_imports_what_it_must_not(package: str) -> None:
    modules = sorted((ROOT / package).rglob("*.py"))
    assert modules, f"no modules under {package}/"
    offenders = {str(p.relative_to(ROOT)): sorted(bad) for p in modules
                 if (bad := imported_packages(p) & set(FORBIDDEN[package]))}
    assert not offenders, f"{package} must not import {FORBIDDEN[package]}: {offenders}"


# --------------------------------------------------------------------------- gpsr_smach's rooms
# DESIGN.md, Wave 2: gpsr_smach's own modules are the plan core; its subpackages are rooms
# beside it (node/: ROS nodes and services, dialogue/, demo/, evaluation/, tracing/,
# introspection/). The core compiles and runs plans without ROS, the dialogue without nodes.

GPSR = ROOT / "gpsr_smach"
CORE = "core"
#: room -> the rooms it must never import.
ROOM_FORBIDDEN: dict[str, frozenset[str]] = {
    CORE: frozenset({"node", "dialogue", "demo", "evaluation"}),
    "dialogue": frozenset({"node", "demo", "evaluation"}),
    "node": frozenset({"demo", "evaluation"}),
}
#: Core modules that still import ROS at module level, and why they are still in the core.
CORE_ROS_PENDING = {
    # gpsr_smach/tracing/executor_bridge.py imports RobotPose from it; it moves to node/ once
    # that import reads gpsr_interfaces itself (node/ importing tracing/ and back is a circle)
    "gpsr_smach/ros_types.py",
}


def _package_of(path: Path) -> str:
    parts = path.relative_to(ROOT).with_suffix("").parts
    return ".".join(parts[:-1])


def _is_type_checking(test: ast.expr) -> bool:
    return (isinstance(test, ast.Name) and test.id == "TYPE_CHECKING") or \
        (isinstance(test, ast.Attribute) and test.attr == "TYPE_CHECKING")


def _module_level(tree: ast.Module) -> list[ast.AST]:
    """The nodes that run when the module is imported: not function bodies, not TYPE_CHECKING."""
    found: list[ast.AST] = []
    stack: list[ast.AST] = list(tree.body)
    while stack:
        node = stack.pop()
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef, ast.Lambda)):
            continue
        if isinstance(node, ast.If) and _is_type_checking(node.test):
            stack.extend(node.orelse)
            continue
        found.append(node)
        stack.extend(ast.iter_child_nodes(node))
    return found


def imported_modules(path: Path, package: str, module_level: bool = False) -> set[str]:
    """The dotted names a module imports, relative imports resolved against ``package``;
    ``from a import b`` gives ``a`` and ``a.b`` (b may be a module)."""
    tree = ast.parse(path.read_text(encoding="utf-8"), filename=str(path))
    found: set[str] = set()
    for node in _module_level(tree) if module_level else ast.walk(tree):
        if isinstance(node, ast.Import):
            found.update(alias.name for alias in node.names)
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                parts = package.split(".")
                base = ".".join(parts[:len(parts) - node.level + 1] + ([node.module] if node.module else []))
            else:
                base = node.module or ""
            found.add(base)
            found.update(f"{base}.{alias.name}" for alias in node.names)
    return found


def room_of(module: str) -> str | None:
    """The room of a gpsr_smach module ("gpsr_smach.node.x" -> "node"), None outside gpsr_smach."""
    parts = module.split(".")
    if parts[0] != "gpsr_smach":
        return None
    if len(parts) > 1 and (GPSR / parts[1] / "__init__.py").exists():
        return parts[1]
    return CORE


def room_imports() -> dict[str, dict[str, set[str]]]:
    """room -> module file -> the other rooms it imports."""
    rooms: dict[str, dict[str, set[str]]] = {}
    for path in sorted(GPSR.rglob("*.py")):
        rel = str(path.relative_to(ROOT))
        room = room_of(_package_of(path) + "." + path.stem)
        assert room is not None
        targets = {r for m in imported_modules(path, _package_of(path)) if (r := room_of(m)) not in (None, room)}
        rooms.setdefault(room, {})[rel] = {r for r in targets if r is not None}
    return rooms


def test_the_room_check_resolves_relative_imports_and_sees_functions(tmp_path: Path) -> None:
    module = tmp_path / "m.py"
    module.write_text("from ..node.processes import NodeProcess\nfrom . import config\n"
                      "def f():\n    from gpsr_smach import phrases\n")
    assert imported_modules(module, "gpsr_smach.evaluation") == {
        "gpsr_smach.node.processes", "gpsr_smach.node.processes.NodeProcess", "gpsr_smach.evaluation",
        "gpsr_smach.evaluation.config", "gpsr_smach", "gpsr_smach.phrases"}
    assert imported_modules(module, "gpsr_smach.evaluation", module_level=True) == {
        "gpsr_smach.node.processes", "gpsr_smach.node.processes.NodeProcess", "gpsr_smach.evaluation",
        "gpsr_smach.evaluation.config"}
    assert [room_of(m) for m in ("gpsr_smach.phrases", "gpsr_smach.node.processes", "gpsr_smach", "states.say")] \
        == [CORE, "node", CORE, None]


@pytest.mark.parametrize("room", sorted(ROOM_FORBIDDEN))
def test_a_room_never_imports_what_it_must_not(room: str) -> None:
    modules = room_imports()[room]
    offenders = {p: sorted(bad) for p, targets in modules.items() if (bad := targets & ROOM_FORBIDDEN[room])}
    assert not offenders, f"{room} must not import {sorted(ROOM_FORBIDDEN[room])}: {offenders}"


def test_nothing_imports_the_demo() -> None:
    packages = ("gpsr_smach", "states", "interpretation", "world_model", "sim_bridge", "smach_compat")
    offenders = []
    for package in packages:
        for path in sorted((ROOT / package).rglob("*.py")):
            if path.is_relative_to(GPSR / "demo"):
                continue
            if any(room_of(m) == "demo" for m in imported_modules(path, _package_of(path))):
                offenders.append(str(path.relative_to(ROOT)))
    assert not offenders, f"only scripts/demo runs the demo; imported by {offenders}"


def test_the_core_imports_no_ros_when_imported() -> None:
    offenders = {}
    for path in sorted(GPSR.glob("*.py")):
        rel = str(path.relative_to(ROOT))
        found = {m.split(".")[0] for m in imported_modules(path, "gpsr_smach", module_level=True)} & set(ROS)
        if found and rel not in CORE_ROS_PENDING:
            offenders[rel] = sorted(found)
    assert not offenders, f"the plan core imports ROS at module level (import it in a function or in node/): {offenders}"


def test_no_import_circle_among_the_rooms() -> None:
    graph = {room: set().union(*files.values()) for room, files in room_imports().items()}
    path: list[str] = []
    done: set[str] = set()

    def circle_from(room: str) -> list[str] | None:
        if room in path:
            return path[path.index(room):] + [room]
        if room in done:
            return None
        path.append(room)
        for nxt in sorted(graph.get(room, ())):
            if (found := circle_from(nxt)) is not None:
                return found
        path.pop()
        done.add(room)
        return None

    for room in sorted(graph):
        circle = circle_from(room)
        assert circle is None, f"import circle among gpsr_smach's rooms: {' -> '.join(circle)}; " + \
            "; ".join(f"{p} imports {sorted(t)}" for r in circle[:-1] for p, t in room_imports()[r].items()
                      if t & set(circle))
