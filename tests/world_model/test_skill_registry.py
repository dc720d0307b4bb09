"""The skill registry is the interface package's actions, and its dotted paths name real
leaf states and simulator functions (read from the source with ast: no ROS, no pybullet)."""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

from world_model.skills import (
    LONG_SKILLS,
    SKILL_RECORDS,
    SKILLS,
    SkillRecord,
    UnknownSkill,
    skill,
    split_dotted,
)

ROOT = Path(__file__).resolve().parents[2]
ACTIONS = ROOT / "gpsr_interfaces" / "action"
#: Actions of the interface package that are not robot skills.
NOT_SKILLS = {"ExecuteCommand"}


def _defined(path: str, kind: type[ast.AST]) -> bool:
    """Whether ``"package.module.Name"`` is a top-level ``kind`` (class or function) of its module."""
    module, name = split_dotted(path)
    source = ROOT.joinpath(*module.split(".")).with_suffix(".py")
    if not source.exists():
        return False
    tree = ast.parse(source.read_text(encoding="utf-8"))
    return any(isinstance(node, kind) and getattr(node, "name", None) == name for node in tree.body)


def test_every_action_file_but_the_executors_has_exactly_one_record_and_vice_versa() -> None:
    files = {p.stem for p in ACTIONS.glob("*.action")} - NOT_SKILLS
    actions = [r.action for r in SKILL_RECORDS]
    assert len(actions) == len(set(actions)), "two records name the same action type"
    assert set(actions) == files


def test_names_are_unique_and_the_action_name_in_snake_case() -> None:
    assert len(SKILLS) == len(SKILL_RECORDS)
    for record in SKILL_RECORDS:
        snake = "".join(f"_{c.lower()}" if c.isupper() else c for c in record.action).lstrip("_")
        assert record.name == snake, record


@pytest.mark.parametrize("record", SKILL_RECORDS, ids=[r.name for r in SKILL_RECORDS])
def test_the_leaf_state_and_the_server_exist(record: SkillRecord) -> None:
    assert record.state.startswith("states.") and _defined(record.state, ast.ClassDef), record.state
    assert record.server.startswith("sim_bridge.") and _defined(record.server, ast.FunctionDef), record.server


def test_long_skills_and_lookup() -> None:
    assert set(LONG_SKILLS) == {"follow_person", "guide_person", "wait_for_door", "listen"}
    assert skill("navigate").action == "Navigate"
    with pytest.raises(UnknownSkill, match="no skill called 'fly'"):
        skill("fly")
    with pytest.raises(ValueError):
        split_dotted("nodots")
