"""The simulator's fault profiles are table 5-14's rates (world_model.thesis_rates)."""

from __future__ import annotations

from sim_bridge.faults import PROFILES, RATE_KINDS, Faults
from world_model.thesis_rates import PROFILES as RATE_PROFILES
from world_model.thesis_rates import SKILL_ROWS, row_rates


def test_fault_profiles_are_the_tables_rates() -> None:
    assert RATE_KINDS == SKILL_ROWS
    assert list(PROFILES) == list(RATE_PROFILES)
    assert PROFILES["thesis_real"]["grasp_object"] == 0.37
    for name in RATE_PROFILES:
        assert PROFILES[name] == row_rates(name)
        assert Faults.for_profile(name, 1).rates == row_rates(name)
