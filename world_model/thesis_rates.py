"""The thesis's table 5-14 and the per-attempt success rates it gives (no ROS).

Table 5-14 counts, for one hundred random commands, each primitive action's attempts that
succeeded and failed in the lab's simulator and on the real robot Justina. It is the one
source of the success rates of the fault profiles: the simulator draws its faults from
`row_rates` (keyed by the table's rows, the kinds its skills draw for), the evaluation's
fake runner from `per_attempt_rates` (keyed by skill name), and the evaluation's reports
put their figures next to the table's rows.

Telling a person's gesture, posture and clothes apart has no row in table 5-14: the thesis
measures no such recognition. Their fault kinds (`ATTRIBUTE_ROWS`, a miss drops that one
attribute of a person for the attempt) take the face-recognition row's rates, the nearest
the table has (`attribute_rates`); those figures are this project's assumption, not the
thesis's.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from functools import cache
from pathlib import Path
from types import MappingProxyType

from world_model.yamlfile import safe_load

TABLE_PATH = Path(__file__).with_name("thesis_table_5_14.yaml")

#: The rows of table 5-14, in the thesis's order.
SKILL_ROWS: tuple[str, ...] = (
    "navigation", "object_recognition", "face_recognition",
    "grasp_object", "place_object", "speech_recognition",
)

#: Skill name -> the row of table 5-14 its attempts count in. Skills not listed (look,
#: attend, move_arm, say, follow_person, guide_person, wait_for_door) have no row.
ROW_OF_SKILL: Mapping[str, str] = MappingProxyType({
    "navigate": "navigation",
    "find_objects": "object_recognition",
    "find_people": "face_recognition",
    "grasp": "grasp_object",
    "release": "place_object",
    "listen": "speech_recognition",
})

#: Fault kinds of describing people, which table 5-14 has no row for: each takes the rates of
#: `ATTRIBUTE_SOURCE_ROW` (an assumption, see the module's docstring).
ATTRIBUTE_ROWS: tuple[str, ...] = ("gesture_recognition", "posture_recognition", "clothes_recognition")
ATTRIBUTE_SOURCE_ROW = "face_recognition"

IDEAL = "ideal"
THESIS_SIM = "thesis_sim"
THESIS_REAL = "thesis_real"
#: The rate profiles: every attempt succeeds, the thesis's simulator, the thesis's robot.
PROFILES: tuple[str, ...] = (IDEAL, THESIS_SIM, THESIS_REAL)


class UnknownProfile(ValueError):
    """A rate profile that is none of `PROFILES`."""


@dataclass(frozen=True)
class ThesisRow:
    """One row of table 5-14: attempt successes and failures, simulator and real robot."""

    skill: str
    sim_success: int
    sim_failure: int
    real_success: int
    real_failure: int
    ratio: float

    @property
    def sim_rate(self) -> float:
        return self.sim_success / (self.sim_success + self.sim_failure)

    @property
    def real_rate(self) -> float:
        return self.real_success / (self.real_success + self.real_failure)


def load_table(path: Path = TABLE_PATH) -> dict[str, ThesisRow]:
    """Table 5-14 by row name, in the thesis's order."""
    data = safe_load(path.read_text(encoding="utf-8"))
    return {
        row: ThesisRow(
            skill=row,
            sim_success=int(data[row]["sim_success"]),
            sim_failure=int(data[row]["sim_failure"]),
            real_success=int(data[row]["real_success"]),
            real_failure=int(data[row]["real_failure"]),
            ratio=float(data[row]["ratio"]),
        )
        for row in SKILL_ROWS
    }


@cache
def _shipped_table() -> Mapping[str, ThesisRow]:
    return MappingProxyType(load_table())


def row_rates(profile: str) -> dict[str, float]:
    """A profile's per-attempt success rate of each row of table 5-14 (1.0 for `IDEAL`)."""
    if profile not in PROFILES:
        raise UnknownProfile(f"unknown rate profile {profile!r}; known: {', '.join(PROFILES)}")
    table = _shipped_table()
    if profile == THESIS_SIM:
        return {row: table[row].sim_rate for row in SKILL_ROWS}
    if profile == THESIS_REAL:
        return {row: table[row].real_rate for row in SKILL_ROWS}
    return {row: 1.0 for row in SKILL_ROWS}


def per_attempt_rates(profile: str) -> dict[str, float]:
    """A profile's per-attempt success rate of each skill that has a row in table 5-14, keyed
    by skill name (``{"navigate": 0.8, ...}``); skills without a row always succeed."""
    rates = row_rates(profile)
    return {skill: rates[row] for skill, row in ROW_OF_SKILL.items()}


def attribute_rates(profile: str) -> dict[str, float]:
    """A profile's per-attempt success rate of each of `ATTRIBUTE_ROWS`: the rate of the
    face-recognition row (table 5-14 has no row for them; 1.0 for `IDEAL`)."""
    rate = row_rates(profile)[ATTRIBUTE_SOURCE_ROW]
    return {row: rate for row in ATTRIBUTE_ROWS}
