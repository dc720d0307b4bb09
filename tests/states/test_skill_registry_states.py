"""The leaf states side of the skill registry: each record's state resolves to the leaf that
calls that skill, and the context's skill table is the registry's."""

from __future__ import annotations

import inspect
from typing import Any

import pytest

from states.action_state import ActionState
from states.interfaces import action_type, leaf_state
from states.skill_context import LONG_SKILLS, SKILLS, SkillConfig
from world_model.arena import load_arena
from world_model.skills import LONG_SKILLS as REGISTRY_LONG_SKILLS
from world_model.skills import SKILL_RECORDS, SkillRecord
from world_model.world import WorldModel


class NamingContext:
    """Just enough of a skill context to build a leaf (no ROS): action types are names."""

    def __init__(self) -> None:
        self.world = WorldModel(load_arena("leipzig_2016"))
        self.config = SkillConfig()
        self.observers: list[Any] = []

    def action_type(self, skill: str) -> Any:
        return skill


def _build(cls: type[ActionState]) -> ActionState:
    required = [p for name, p in inspect.signature(cls.__init__).parameters.items()
                if name not in ("self", "ctx") and p.default is inspect.Parameter.empty
                and p.kind in (p.POSITIONAL_ONLY, p.POSITIONAL_OR_KEYWORD)]
    return cls(NamingContext(), *([""] * len(required)))  # type: ignore[arg-type]


@pytest.mark.parametrize("record", SKILL_RECORDS, ids=[r.name for r in SKILL_RECORDS])
def test_the_records_leaf_state_calls_its_skill(record: SkillRecord) -> None:
    cls = leaf_state(record.name)
    assert issubclass(cls, ActionState)
    assert _build(cls).skill == record.name


def test_the_context_skill_table_is_the_registrys() -> None:
    assert list(SKILLS) == [r.name for r in SKILL_RECORDS]
    assert LONG_SKILLS == REGISTRY_LONG_SKILLS
    navigate = SKILLS["navigate"]
    assert navigate is action_type("navigate") and navigate.__name__ == "Navigate"
    with pytest.raises(KeyError):
        SKILLS["fly"]
