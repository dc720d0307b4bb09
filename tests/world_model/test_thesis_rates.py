"""Table 5-14 is read from one file, and the rates every side draws from come from it."""

from __future__ import annotations

import pytest

from world_model.skills import SKILLS
from world_model.thesis_rates import (
    PROFILES,
    ROW_OF_SKILL,
    SKILL_ROWS,
    UnknownProfile,
    load_table,
    per_attempt_rates,
    row_rates,
)

#: The thesis's figures, successes per 100 attempts (thesis table 5-14).
THESIS_SIM = {"navigate": 0.80, "find_objects": 0.83, "find_people": 0.79, "grasp": 0.88,
              "release": 0.92, "listen": 0.95}
THESIS_REAL = {"navigate": 0.75, "find_objects": 0.59, "find_people": 0.72, "grasp": 0.37,
               "release": 0.42, "listen": 0.82}


def test_the_table_has_its_six_rows_in_the_thesis_order() -> None:
    table = load_table()
    assert list(table) == list(SKILL_ROWS)
    assert all(r.sim_success + r.sim_failure == 100 and r.real_success + r.real_failure == 100
               for r in table.values())


def test_per_attempt_rates_by_skill_name_are_the_thesis_figures() -> None:
    assert per_attempt_rates("thesis_sim") == THESIS_SIM
    assert per_attempt_rates("thesis_real") == THESIS_REAL
    assert per_attempt_rates("ideal") == dict.fromkeys(THESIS_SIM, 1.0)


def test_row_rates_are_keyed_by_the_tables_rows() -> None:
    for profile in PROFILES:
        by_row = row_rates(profile)
        assert list(by_row) == list(SKILL_ROWS)
        assert {skill: by_row[row] for skill, row in ROW_OF_SKILL.items()} == per_attempt_rates(profile)


def test_rows_belong_to_skills_of_the_registry() -> None:
    assert set(ROW_OF_SKILL) <= set(SKILLS) and set(ROW_OF_SKILL.values()) == set(SKILL_ROWS)


def test_an_unknown_profile_is_named() -> None:
    with pytest.raises(UnknownProfile, match="'lab'"):
        per_attempt_rates("lab")
