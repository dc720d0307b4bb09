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
