"""Faults, reproducible from a seed: per-attempt success rates of a profile, forced failures of
given attempts, and targeted faults a scenario asks for.

Every skill attempt draws from its own stream: the n-th attempt of a skill kind uses
`random.Random(f"{seed}/{kind}/{n}")`, so outcomes depend only on the seed and on how many
attempts of that kind came before, not on thread timing or other skills. Attempt counters
survive a staging reset (a whole evaluation run is one reproducible sequence).
"""

from __future__ import annotations

import random
from dataclasses import dataclass, field
from typing import Any

from world_model import thesis_rates

#: Skill kinds of the thesis's table 5-14 (the rows of `world_model.thesis_rates`).
TABLE_KINDS = thesis_rates.SKILL_ROWS
#: Attribute kinds of describing people (gesture, posture, clothes recognition): a miss drops
#: that attribute of the people a look judges, for that attempt.
ATTRIBUTE_KINDS = thesis_rates.ATTRIBUTE_ROWS
#: Every kind a profile gives a rate for.
RATE_KINDS = TABLE_KINDS + ATTRIBUTE_KINDS

#: Per-attempt success rates: table 5-14's successes per 100 attempts, in the lab's simulator
#: (thesis_sim) and on the real robot Justina (thesis_real); ideal: every attempt succeeds.
#: The attribute kinds take the face-recognition row's rates (`thesis_rates.attribute_rates`).
PROFILES: dict[str, dict[str, float]] = {p: thesis_rates.row_rates(p) | thesis_rates.attribute_rates(p)
                                         for p in thesis_rates.PROFILES}

FAULT_KEYS = ("profile", "rates", "fail_attempts", "object_absent", "object_hidden", "person_absent_until",
              "path_blocked", "grasp_slips", "localisation_drift", "door_opens_at")


class FaultError(ValueError):
    """A malformed `faults:` section; the message names the key."""


@dataclass
class Blockage:
    """An obstacle on the floor the robot's map does not know: at a door or a point."""

    at: str | None = None  # a door (or any place) name
    x: float = 0.0
    y: float = 0.0
    size: tuple[float, float, float] = (0.6, 0.6, 0.8)


@dataclass
class Slip:
    """A grasp that does not hold: the object falls `after` sim seconds of holding
    (0: already while lifting, so the grasp itself reports SLIPPED)."""

    object: str
    after: float = 0.0
    times: int = 1


@dataclass
class Drift:
    """Localisation drift: once the robot is in `in_room` (or right away if None), its belief is
    offset by `offset`, or so that it believes it is in `believes_room`."""

    in_room: str | None = None
    believes_room: str | None = None
    offset: tuple[float, float] | None = None


@dataclass
class Faults:
    """The fault state of a simulation."""

    seed: int = 0
    profile: str = "ideal"
    rates: dict[str, float] = field(default_factory=lambda: dict(PROFILES["ideal"]))
    fail_attempts: dict[str, set[int]] = field(default_factory=dict)
    object_absent: set[str] = field(default_factory=set)
    object_hidden: set[str] = field(default_factory=set)
    person_absent_until: dict[str, float] = field(default_factory=dict)
    #: person -> how many looks (find_people calls made in their room) find them absent; after
    #: the last of those they walk in (from `person_enters_from`, or their room's nearest door)
    person_absent_looks: dict[str, int] = field(default_factory=dict)
    person_enters_from: dict[str, str] = field(default_factory=dict)
    path_blocked: list[Blockage] = field(default_factory=list)
    grasp_slips: list[Slip] = field(default_factory=list)
    drift: Drift | None = None
    door_opens_at: dict[str, float] = field(default_factory=dict)
    attempts: dict[str, int] = field(default_factory=dict)

    @staticmethod
    def for_profile(profile: str, seed: int) -> Faults:
        if profile not in PROFILES:
            raise FaultError(f"unknown fault profile {profile!r}; known: {', '.join(PROFILES)}")
        return Faults(seed=seed, profile=profile, rates=dict(PROFILES[profile]))

    def attempt_fails(self, kind: str) -> bool:
        """Count one attempt of a skill kind and say whether it fails."""
        n = self.attempts.get(kind, 0) + 1
        self.attempts[kind] = n
        if n in self.fail_attempts.get(kind, set()):
            return True
        rate = self.rates.get(kind, 1.0)
        if rate >= 1.0:
            return False
        return self.rng(kind, n).random() >= rate

    def rng(self, kind: str, n: int | None = None) -> random.Random:
        """The random stream of attempt n (default: the latest) of a kind."""
        return random.Random(f"{self.seed}/{kind}/{self.attempts.get(kind, 0) if n is None else n}")

    def clear_targeted(self) -> None:
        """Drop every targeted fault and forced failure; the profile and counters stay."""
        self.fail_attempts.clear()
        self.object_absent.clear()
        self.object_hidden.clear()
        self.person_absent_until.clear()
        self.person_absent_looks.clear()
        self.person_enters_from.clear()
        self.path_blocked.clear()
        self.grasp_slips.clear()
        self.drift = None
        self.door_opens_at.clear()

    def apply(self, section: dict[str, Any]) -> None:
        """Add the faults of a scenario's `faults:` section (see "Scenario files" in the README)."""
        if not isinstance(section, dict):
            raise FaultError("faults must be a mapping")
        unknown = set(section) - set(FAULT_KEYS)
        if unknown:
            raise FaultError(f"unknown fault key(s) {sorted(unknown)}; known: {', '.join(FAULT_KEYS)}")
        if "profile" in section:
            name = str(section["profile"])
            if name not in PROFILES:
                raise FaultError(f"faults.profile: unknown profile {name!r}; known: {', '.join(PROFILES)}")
            self.profile, self.rates = name, dict(PROFILES[name])
        for kind, rate in _mapping(section.get("rates", {}), "rates").items():
            if kind not in RATE_KINDS:
                raise FaultError(f"faults.rates: unknown skill kind {kind!r}; known: {', '.join(RATE_KINDS)}")
            self.rates[kind] = _float(rate, f"rates.{kind}")
        for kind, attempts in _mapping(section.get("fail_attempts", {}), "fail_attempts").items():
            if kind not in RATE_KINDS:
                raise FaultError(f"faults.fail_attempts: unknown skill kind {kind!r}")
            nums = attempts if isinstance(attempts, list) else [attempts]
            # attempts are counted from the moment the fault is set
            base = self.attempts.get(kind, 0)
            self.fail_attempts.setdefault(kind, set()).update(base + int(a) for a in nums)
        self.object_absent.update(_names(section.get("object_absent", []), "object_absent"))
        self.object_hidden.update(_names(section.get("object_hidden", []), "object_hidden"))
        for name, t in _mapping(section.get("person_absent_until", {}), "person_absent_until").items():
            key = f"person_absent_until.{name}"
            if isinstance(t, dict):  # {looks: N[, enters_from: door]}: absent for the first N looks
                extra = set(t) - {"looks", "enters_from"}
                if extra or "looks" not in t:
                    raise FaultError(f"faults.{key}: expected sim seconds or {{looks: N, enters_from: door}}")
                looks = t["looks"]
                if isinstance(looks, bool) or not isinstance(looks, int) or looks < 0:
                    raise FaultError(f"faults.{key}.looks: expected a whole number >= 0, got {looks!r}")
                self.person_absent_until.pop(str(name), None)
                self.person_absent_looks[str(name)] = looks
                if t.get("enters_from"):
                    self.person_enters_from[str(name)] = str(t["enters_from"])
                continue
            self.person_absent_looks.pop(str(name), None)
            self.person_absent_until[str(name)] = _float(t, key)
        for i, entry in enumerate(_list(section.get("path_blocked", []), "path_blocked")):
            if isinstance(entry, str):
                self.path_blocked.append(Blockage(at=entry))
            elif isinstance(entry, dict):
                size = entry.get("size", (0.6, 0.6, 0.8))
                if not (isinstance(size, list | tuple) and len(size) == 3):
                    raise FaultError(f"faults.path_blocked[{i}].size: expected [x, y, z]")
                self.path_blocked.append(Blockage(at=entry.get("at"), x=_float(entry.get("x", 0.0), "x"),
                                                  y=_float(entry.get("y", 0.0), "y"),
                                                  size=(float(size[0]), float(size[1]), float(size[2]))))
            else:
                raise FaultError(f"faults.path_blocked[{i}]: expected a place name or {{at|x,y}}")
        for i, entry in enumerate(_list(section.get("grasp_slips", []), "grasp_slips")):
            if isinstance(entry, str):
                self.grasp_slips.append(Slip(entry))
            elif isinstance(entry, dict) and "object" in entry:
                self.grasp_slips.append(Slip(str(entry["object"]), _float(entry.get("after", 0.0), "after"),
                                             int(entry.get("times", 1))))
            else:
                raise FaultError(f"faults.grasp_slips[{i}]: expected an object name or {{object, after}}")
        if "localisation_drift" in section:
            d = _mapping(section["localisation_drift"], "localisation_drift")
            offset = d.get("offset")
            if offset is not None and not (isinstance(offset, list | tuple) and len(offset) == 2):
                raise FaultError("faults.localisation_drift.offset: expected [dx, dy]")
            if offset is None and d.get("believes_room") is None:
                raise FaultError("faults.localisation_drift: give offset or believes_room")
            self.drift = Drift(d.get("in_room"), d.get("believes_room"),
                               None if offset is None else (float(offset[0]), float(offset[1])))
        for door, t in _mapping(section.get("door_opens_at", {}), "door_opens_at").items():
            self.door_opens_at[str(door)] = _float(t, f"door_opens_at.{door}")

    def slip_for(self, obj: str) -> Slip | None:
        for slip in self.grasp_slips:
            if slip.object == obj and slip.times > 0:
                return slip
        return None


def garble(text: str, rng: random.Random) -> str:
    """A misheard sentence: one word dropped and another swapped for a filler."""
    words = text.split()
    if len(words) <= 1:
        return "uh"
    words.pop(rng.randrange(len(words)))
    words[rng.randrange(len(words))] = rng.choice(["uh", "the", "a", "hmm"])
    return " ".join(words)


def _mapping(value: Any, key: str) -> dict[str, Any]:
    if value is None:
        return {}
    if not isinstance(value, dict):
        raise FaultError(f"faults.{key}: expected a mapping")
    return value


def _list(value: Any, key: str) -> list[Any]:
    if value is None:
        return []
    if not isinstance(value, list):
        raise FaultError(f"faults.{key}: expected a list")
    return value


def _names(value: Any, key: str) -> list[str]:
    items = [value] if isinstance(value, str) else _list(value, key)
    return [str(v) for v in items]


def _float(value: Any, key: str) -> float:
    try:
        return float(value)
    except (TypeError, ValueError):
        raise FaultError(f"faults.{key}: expected a number, got {value!r}") from None
