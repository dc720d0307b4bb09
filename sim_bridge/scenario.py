"""Scenario files, world half: arena, staging, faults, the operator's and people's scripts.

See "Scenario files" in the README. Unknown top-level keys (the executor's `commands:` and `expect:`)
are kept in `Scenario.extra` untouched. Every problem raises `ScenarioError` naming the file
and the entry; names are checked against the arena when one is given.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from sim_bridge.faults import FaultError, Faults
from sim_bridge.operator import OPERATOR, Script, ScriptError
from sim_bridge.person_staging import PersonStaging, PersonStagingError, parse_item, parse_person
from world_model import yamlfile
from world_model.arena import Arena

WORLD_KEYS = ("name", "description", "arena", "seed", "profile", "staging", "faults", "operator", "people")


class ScenarioError(ValueError):
    """A bad scenario file; the message names the file and the entry."""


@dataclass
class Staging:
    """How to set the world up: reset first, then objects on places, people at places.

    `people` maps a person to a `PersonStaging` (where, and how they look, whether the robot
    knows them, how they walk when guided); a place string given instead is read as one
    (`sim_bridge.person_staging.parse_person`: "kitchen", "kitchen;posture=sitting")."""

    reset: bool = True
    objects: dict[str, str] = field(default_factory=dict)  # object -> placement | "robot" | "absent" | person
    people: dict[str, PersonStaging | str] = field(default_factory=dict)  # person -> place | "absent" | staging
    robot: str = ""  # a place name or "x,y,yaw"; "" keeps the arena's start

    def __post_init__(self) -> None:
        self.people = {name: entry for name, entry in self.person_stagings().items()}

    def person_stagings(self) -> dict[str, PersonStaging]:
        """Each person's staging (strings read as `PersonStaging`)."""
        return {name: parse_person(value, f"staging.people.{name}") for name, value in self.people.items()}

    @staticmethod
    def parse(raw: Any, where: str = "staging") -> Staging:
        if raw is None:
            return Staging()
        if not isinstance(raw, dict):
            raise ScenarioError(f"{where}: expected a mapping")
        unknown = set(raw) - {"reset", "objects", "people", "robot"}
        if unknown:
            raise ScenarioError(f"{where}: unknown key(s) {sorted(unknown)}")
        robot = raw.get("robot", "")
        if isinstance(robot, list | tuple):
            robot = ",".join(str(float(v)) for v in robot)
        people = _people(raw.get("people"), f"{where}.people")
        return Staging(bool(raw.get("reset", True)), _pairs(raw.get("objects"), f"{where}.objects"),
                       {name: entry for name, entry in people.items()}, str(robot or ""))


@dataclass
class Scenario:
    """A loaded scenario (world half)."""

    name: str
    source: str
    arena: str
    seed: int | None
    profile: str | None
    staging: Staging
    faults: dict[str, Any]
    operator: dict[str, Any]
    people: dict[str, Any]
    description: str = ""
    extra: dict[str, Any] = field(default_factory=dict)

    def scripts(self) -> dict[str, Script]:
        return parse_scripts({"operator": self.operator, "people": self.people}, self.source)


def parse_scripts(raw: Any, where: str = "scripts") -> dict[str, Script]:
    """Speaker -> Script from a mapping with `operator:` and `people:` sections."""
    if raw is None:
        return {}
    if not isinstance(raw, dict):
        raise ScenarioError(f"{where}: expected a mapping with operator: and people:")
    out: dict[str, Script] = {}
    try:
        if raw.get("operator") is not None:
            out[OPERATOR] = Script.parse(OPERATOR, raw["operator"], f"{where}: operator")
        people = raw.get("people") or {}
        if not isinstance(people, dict):
            raise ScenarioError(f"{where}: people: expected a mapping of name to script")
        for name, body in people.items():
            out[str(name)] = Script.parse(str(name), body, f"{where}: people.{name}")
    except ScriptError as exc:
        raise ScenarioError(str(exc)) from None
    return out


def parse_scenario(text: str, source: str = "<scenario>", arena: Arena | None = None) -> Scenario:
    try:
        data = yamlfile.safe_load(text)
    except yaml.YAMLError as exc:
        raise ScenarioError(f"{source}: malformed YAML ({str(exc).splitlines()[0]})") from None
    if not isinstance(data, dict):
        raise ScenarioError(f"{source}: a scenario is a mapping of sections")
    try:
        staging = Staging.parse(data.get("staging"))
    except ScenarioError as exc:
        raise ScenarioError(f"{source}: {exc}") from None
    faults = data.get("faults") or {}
    try:
        Faults().apply(faults)
    except FaultError as exc:
        raise ScenarioError(f"{source}: {exc}") from None
    seed = data.get("seed")
    scenario = Scenario(
        name=str(data.get("name", Path(source).stem)), source=source, arena=str(data.get("arena", "leipzig_2016")),
        seed=None if seed is None else _int(seed, source, "seed"),
        profile=None if data.get("profile") is None else str(data["profile"]),
        staging=staging, faults=faults, operator=data.get("operator") or {}, people=data.get("people") or {},
        description=str(data.get("description", "")),
        extra={k: v for k, v in data.items() if k not in WORLD_KEYS})
    scenario.scripts()  # validates the scripts
    if arena is not None:
        check_names(scenario, arena)
    return scenario


def load_scenario(path: str | Path, arena: Arena | None = None) -> Scenario:
    p = Path(path)
    try:
        text = p.read_text(encoding="utf-8")
    except OSError as exc:
        raise ScenarioError(f"{p}: cannot read the scenario file ({exc.strerror or exc})") from None
    return parse_scenario(text, str(p), arena)


def resolve_arena_path(scenario: Scenario) -> str:
    """The scenario's arena as a shipped name or a path relative to the scenario file."""
    candidate = Path(scenario.arena)
    if candidate.suffix in (".yaml", ".yml") and not candidate.is_absolute():
        return str(Path(scenario.source).parent / candidate)
    return scenario.arena


def check_names(scenario: Scenario, arena: Arena) -> None:
    """Every name the scenario uses must be in the arena."""
    problems = []
    places = set(arena.locations) | set(arena.rooms) | set(arena.doors) | {"waiting_pose"}
    for obj, where in scenario.staging.objects.items():
        if obj not in arena.objects:
            problems.append(f"staging.objects: unknown object {obj!r}")
        if where not in arena.locations and where not in ("robot", "absent") and where not in arena.people \
                and where != OPERATOR:
            problems.append(f"staging.objects.{obj}: unknown placement or holder {where!r}")
    for person, entry in scenario.staging.person_stagings().items():
        where = entry.at
        if person not in arena.people:
            problems.append(f"staging.people: unknown person {person!r}")
        if where not in ("absent", "") and where not in places and not _is_pose(where):
            problems.append(f"staging.people.{person}: unknown place {where!r}")
    if scenario.staging.robot and scenario.staging.robot not in places and not _is_pose(scenario.staging.robot):
        problems.append(f"staging.robot: unknown place {scenario.staging.robot!r}")
    for name in scenario.people:
        if name not in arena.people:
            problems.append(f"people: unknown person {name!r}")
    f = scenario.faults
    for key in ("object_absent", "object_hidden"):
        for obj in [f[key]] if isinstance(f.get(key), str) else f.get(key) or []:
            if obj not in arena.objects:
                problems.append(f"faults.{key}: unknown object {obj!r}")
    for person, when in (f.get("person_absent_until") or {}).items():
        if person not in arena.people:
            problems.append(f"faults.person_absent_until: unknown person {person!r}")
        door = when.get("enters_from") if isinstance(when, dict) else None
        if door and door not in arena.doors:
            problems.append(f"faults.person_absent_until.{person}.enters_from: unknown door {door!r}")
    if problems:
        raise ScenarioError(f"{scenario.source}: " + "; ".join(problems))


def _is_pose(text: str) -> bool:
    parts = text.split(",")
    if len(parts) not in (2, 3):
        return False
    try:
        [float(p) for p in parts]
    except ValueError:
        return False
    return True


def _pairs(raw: Any, where: str) -> dict[str, str]:
    """A mapping name -> place, or a list of "name=place" strings."""
    if raw is None:
        return {}
    if isinstance(raw, dict):
        return {str(k): str(v) for k, v in raw.items()}
    if isinstance(raw, list):
        out = {}
        for item in raw:
            if not isinstance(item, str) or "=" not in item:
                raise ScenarioError(f"{where}: expected 'name=place', got {item!r}")
            k, v = item.split("=", 1)
            out[k.strip()] = v.strip()
        return out
    raise ScenarioError(f"{where}: expected a mapping or a list of 'name=place'")


def _people(raw: Any, where: str) -> dict[str, PersonStaging]:
    """A mapping name -> place or {at: place, ...}, or a list of "name=place[;key=value...]"."""
    if raw is None:
        return {}
    try:
        if isinstance(raw, dict):
            return {str(k): parse_person(v, f"{where}.{k}") for k, v in raw.items()}
        if isinstance(raw, list):
            return dict(parse_item(item, where) for item in raw)
    except PersonStagingError as exc:
        raise ScenarioError(str(exc)) from None
    raise ScenarioError(f"{where}: expected a mapping or a list of 'name=place'")


def _int(value: Any, source: str, key: str) -> int:
    try:
        return int(value)
    except (TypeError, ValueError):
        raise ScenarioError(f"{source}: {key}: expected an integer, got {value!r}") from None
