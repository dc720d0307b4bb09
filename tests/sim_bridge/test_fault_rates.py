"""The simulator's fault profiles are table 5-14's rates (world_model.thesis_rates); the kinds
of describing people, which the table has no row for, take its face-recognition rates."""

from __future__ import annotations

from sim_bridge.faults import ATTRIBUTE_KINDS, PROFILES, RATE_KINDS, TABLE_KINDS, Faults
from world_model.thesis_rates import ATTRIBUTE_ROWS, SKILL_ROWS, attribute_rates, row_rates
from world_model.thesis_rates import PROFILES as RATE_PROFILES


def test_fault_profiles_are_the_tables_rates() -> None:
    assert TABLE_KINDS == SKILL_ROWS
    assert ATTRIBUTE_KINDS == ATTRIBUTE_ROWS == ("gesture_recognition", "posture_recognition", "clothes_recognition")
    assert RATE_KINDS == SKILL_ROWS + ATTRIBUTE_ROWS
    assert list(PROFILES) == list(RATE_PROFILES)
    assert PROFILES["thesis_real"]["grasp_object"] == 0.37
    for name in RATE_PROFILES:
        want = row_rates(name) | attribute_rates(name)
        assert PROFILES[name] == want
        assert Faults.for_profile(name, 1).rates == want
        assert {PROFILES[name][kind] for kind in ATTRIBUTE_ROWS} == {row_rates(name)["face_recognition"]}


def test_attribute_kinds_take_rates_and_forced_misses() -> None:
    faults = Faults.for_profile("ideal", 1)
    faults.apply({"rates": {"gesture_recognition": 0.0}, "fail_attempts": {"clothes_recognition": [2]}})
    assert faults.attempt_fails("gesture_recognition")
    assert [faults.attempt_fails("clothes_recognition") for _ in range(3)] == [False, True, False]
    assert not faults.attempt_fails("posture_recognition")
