"""The reason enum is Reason.msg, and no Python module but the enum's spells a failure code.

Both checks read source text only (the .msg file, the tree's .py files), so they need no ROS.
"""

from __future__ import annotations

import ast
import re
from pathlib import Path

from world_model.reasons import Reason

ROOT = Path(__file__).resolve().parents[2]
REASON_MSG = ROOT / "gpsr_interfaces" / "msg" / "Reason.msg"
ENUM_MODULE = ROOT / "world_model" / "reasons.py"
SKIPPED_DIRS = {"tests", ".venv", "build", "install", "log", ".git", "traces", "__pycache__"}

#: The codes that may stand only in the enum's module (OK, CANCELLED, TIMEOUT, INTERNAL and
#: BUSY are common English words too, so the issue leaves them out of the count).
FAILURE_CODES = frozenset({
    "NOT_FOUND", "UNREACHABLE", "BLOCKED", "NOT_HOLDING", "OUT_OF_REACH", "SLIPPED",
    "NO_SPEECH", "NOT_UNDERSTOOD", "INVALID_GOAL", "PLAN_STOPPED", "PERSON_LAGGING", "PERSON_STOPPED",
})

_CONSTANT = re.compile(r"^\s*string\s+(\w+)\s*=\s*(\S+)")


def msg_codes() -> dict[str, str]:
    """Reason.msg's constants: name -> value."""
    found = {}
    for line in REASON_MSG.read_text(encoding="utf-8").splitlines():
        match = _CONSTANT.match(line)
        if match:
            found[match.group(1)] = match.group(2)
    return found


def test_the_enum_is_reason_msg_member_for_member() -> None:
    codes = msg_codes()
    assert codes, "Reason.msg declares no constants"
    assert {m.name: m.value for m in Reason} == codes


def test_every_code_is_its_own_name_and_compares_equal_to_its_string() -> None:
    for member in Reason:
        assert member == member.name and f"{member}" == member.name


def test_the_failure_codes_are_codes() -> None:
    assert FAILURE_CODES <= {m.value for m in Reason}


def project_sources() -> list[Path]:
    """Every .py file of the tree outside tests/ and the build and tool folders."""
    return sorted(p for p in ROOT.rglob("*.py")
                  if not SKIPPED_DIRS.intersection(p.relative_to(ROOT).parts[:-1]))


def spelled_codes(path: Path) -> list[str]:
    """`line: CODE` for each string constant of a module that is exactly a failure code."""
    tree = ast.parse(path.read_text(encoding="utf-8"), filename=str(path))
    return [f"{node.lineno}: {node.value}" for node in ast.walk(tree)
            if isinstance(node, ast.Constant) and isinstance(node.value, str)
            and node.value in FAILURE_CODES]


def test_the_scan_sees_the_project_and_would_see_a_literal() -> None:
    sources = project_sources()
    assert ENUM_MODULE in sources and ROOT / "states" / "action_state.py" in sources
    assert spelled_codes(ENUM_MODULE), "the enum's own module spells every code"


def test_no_module_but_the_enum_spells_a_failure_code_as_a_literal() -> None:
    offenders = {str(p.relative_to(ROOT)): found for p in project_sources() if p != ENUM_MODULE
                 if (found := spelled_codes(p))}
    assert not offenders, f"name the code as world_model.reasons.Reason instead: {offenders}"
