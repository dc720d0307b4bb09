"""The arena loader: finds a shipped arena or a file, parses its YAML and builds the model,
collecting every problem of every entry and field, then has the validator cross-check the
result. Everything it finds wrong comes out as one `ArenaError`, never another exception,
so a bad file gets one report a person can fix from.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import replace
from pathlib import Path
from typing import Any, TypeVar

import yaml

from world_model import geometry, yamlfile
from world_model.arena.convert import (
    FieldProblem,
    as_bool,
    as_clothes,
    as_mapping,
    as_name,
    as_name_pair,
    as_non_negative,
    as_number,
    as_phrase,
    as_point,
    as_polygon,
    as_pose,
    as_pose_list,
    as_positive,
    as_size2,
    as_size3,
    as_string,
    as_text,
    fixed_value,
    one_of,
    value_kind,
)
from world_model.arena.model import (
    GENDERS,
    OBJECT_KINDS,
    SHAPES,
    Arena,
    Category,
    Door,
    Location,
    ObjectSpec,
    PersonSpec,
    Pose2D,
    Question,
    Room,
    canonical,
    normalize,
)
from world_model.arena.validate import ArenaError, arena_problems, problem
from world_model.attributes import Gesture, Posture
from world_model.geometry import Point

#: This part's public names, which the package re-exports.
__all__ = ["ARENAS_DIR", "DEFAULT_ARENA", "arena_path", "load_arena", "parse_arena", "shipped_arenas"]

#: The shipped arenas: `world_model/arenas/<name>.yaml`, beside this package.
ARENAS_DIR = Path(__file__).resolve().parent.parent / "arenas"
DEFAULT_ARENA = "leipzig_2016"


def arena_path(name: str) -> Path:
    """The file of a shipped arena (`leipzig_2016`), or the path itself if `name` is a path."""
    candidate = Path(name)
    if candidate.suffix in (".yaml", ".yml") or candidate.exists():
        return candidate
    return ARENAS_DIR / f"{name}.yaml"


def shipped_arenas() -> list[str]:
    """Names of the arenas shipped with the package."""
    return sorted(p.stem for p in ARENAS_DIR.glob("*.yaml"))


def load_arena(name_or_path: str | Path = DEFAULT_ARENA) -> Arena:
    """Load and validate an arena by shipped name or path. Raises `ArenaError` only."""
    path = arena_path(str(name_or_path))
    source = str(path)
    try:
        text = path.read_text(encoding="utf-8")
    except OSError as exc:
        raise ArenaError(source, [f"cannot read the arena file ({exc.strerror or exc})"]) from None
    return parse_arena(text, source)


def parse_arena(text: str, source: str = "<arena>") -> Arena:
    """Parse and validate arena YAML text; `source` names it in error messages."""
    try:
        data = yamlfile.safe_load(text)
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f" at line {mark.line + 1}, column {mark.column + 1}" if mark is not None else ""
        problem = getattr(exc, "problem", None) or str(exc).splitlines()[0]
        raise ArenaError(source, [f"malformed YAML{where}: {problem}"]) from None
    return _Loader(source).build(data)


T = TypeVar("T")


class _Loader:
    """Turns parsed YAML into an `Arena`, collecting every problem it finds."""

    def __init__(self, source: str):
        self.source = source
        self.problems: list[str] = []

    def fail(self, entry: str, fieldname: str | None, message: str) -> None:
        self.problems.append(problem(entry, fieldname, message))

    def build(self, data: Any) -> Arena:
        if not isinstance(data, dict):
            raise ArenaError(self.source, [f"the file must be a mapping of sections, not {value_kind(data)}"])
        known = {"name", "description", "rooms", "doors", "locations", "categories", "objects",
                 "people", "questions", "aliases", "robot", "operator", "robot_facts"}
        for key in data:
            if key == "gestures":
                self.fail("section 'gestures'", None, "gestures are no longer words an arena defines: they are "
                          f"fixed values ({', '.join(Gesture)}), set per person in the person's 'gesture' "
                          "field; drop this section")
            elif key not in known:
                self.fail(f"section '{key}'", None, f"unknown section (known: {', '.join(sorted(known))})")
        name = self.field(data, "arena", "name", as_string, default=Path(self.source).stem)
        description = self.field(data, "arena", "description", as_string, default="")
        rooms = self.section(data, "rooms", "room", self.room)
        doors = self.section(data, "doors", "door", self.door)
        locations = self.section(data, "locations", "location", self.location)
        categories_raw = self.section(data, "categories", "category", self.category, required=False)
        objects = self.section(data, "objects", "object", self.object)
        people = self.section(data, "people", "person", self.person, required=False)
        questions = self.questions(data.get("questions", []))
        aliases = self.aliases(data.get("aliases", {}))
        robot = self.field(data, "arena", "robot", as_mapping, required=True) or {}
        robot_start = self.field(robot, "robot", "start", as_pose, required=True) or Pose2D(0, 0)
        waiting_pose = self.field(robot, "robot", "waiting_pose", as_pose, required=True) or Pose2D(0, 0)
        entrance = self.field(robot, "robot", "entrance_door", as_name, required=True) or ""
        radius = self.field(robot, "robot", "radius", as_positive, default=0.3)
        self.unknown_keys(robot, "robot", {"start", "waiting_pose", "entrance_door", "radius"})
        operator = self.field(data, "arena", "operator", as_mapping, required=True) or {}
        operator_pose = self.field(operator, "operator", "pose", as_pose, required=True) or Pose2D(0, 0)
        self.unknown_keys(operator, "operator", {"pose"})
        no_facts: dict[str, Any] = {}
        facts_raw = self.field(data, "arena", "robot_facts", as_mapping, default=no_facts)
        facts = {}
        for key, value in (facts_raw or {}).items():
            if not isinstance(value, (str, int, float)) or isinstance(value, bool):
                self.fail(f"robot fact '{key}'", "value", f"must be text, not {value_kind(value)}")
            else:
                facts[str(key)] = str(value)
        if self.problems:
            raise ArenaError(self.source, self.problems)

        categories = {
            cname: replace(cat, objects=tuple(o for o, spec in objects.items() if spec.category == cname))
            for cname, cat in categories_raw.items()
        }
        if entrance in doors:
            # robot.entrance_door is what makes a door the entrance; 'entrance: true' only agrees
            doors[entrance] = replace(doors[entrance], is_entrance=True)
        for spec in objects.values():
            if spec.category not in categories:
                self.fail(f"object '{spec.name}'", "category",
                          f"is in category '{spec.category}', which the arena does not define")
        arena = Arena(
            name=name or Path(self.source).stem, source=self.source, rooms=rooms, doors=doors,
            locations=locations, objects=objects, categories=categories, people=people,
            questions=questions, aliases=aliases, robot_start=robot_start,
            waiting_pose=waiting_pose, entrance_door=entrance, operator_pose=operator_pose,
            robot_facts=facts, robot_radius=radius if radius is not None else 0.3,
            description=description or "",
        )
        self.problems += arena_problems(arena)
        if self.problems:
            raise ArenaError(self.source, self.problems)
        return arena

    # -- generic helpers

    def field(self, data: Mapping[str, Any], entry: str, key: str, convert: Callable[[Any], T],
              required: bool = False, default: T | None = None) -> T | None:
        if key not in data or data[key] is None:
            if required:
                self.fail(entry, key, "is missing")
            return default
        try:
            return convert(data[key])
        except FieldProblem as exc:
            self.fail(entry, key, str(exc))
            return default

    def unknown_keys(self, data: Mapping[str, Any], entry: str, allowed: set[str]) -> None:
        for key in data:
            if key not in allowed:
                self.fail(entry, str(key), f"unknown field (known: {', '.join(sorted(allowed))})")

    def section(self, data: Mapping[str, Any], key: str, what: str,
                build: Callable[[str, Mapping[str, Any]], T | None], required: bool = True) -> dict[str, T]:
        raw = data.get(key)
        if raw is None:
            if required:
                self.fail(f"section '{key}'", None, "is missing")
            return {}
        if not isinstance(raw, dict):
            self.fail(f"section '{key}'", None, f"must be a mapping of {what} names to entries, not {value_kind(raw)}")
            return {}
        out: dict[str, T] = {}
        for raw_name, body in raw.items():
            name = canonical(str(raw_name))
            entry = f"{what} '{name}'"
            if name in out:
                self.fail(entry, None, f"is defined twice in section '{key}'")
                continue
            if not isinstance(body, dict):
                self.fail(entry, None, f"must be a mapping of fields, not {value_kind(body)}")
                continue
            before = len(self.problems)
            built = build(entry, body)
            if built is not None and len(self.problems) == before:
                out[name] = built
        return out

    # -- entries

    def room(self, entry: str, body: Mapping[str, Any]) -> Room | None:
        self.unknown_keys(body, entry, {"outline", "stand_pose"})
        outline = self.field(body, entry, "outline", as_polygon, required=True)
        stand = self.field(body, entry, "stand_pose", as_pose, default=None)
        if outline is None:
            return None
        name = _entry_name(entry)
        return Room(name, outline, stand if stand is not None else _centre_pose(outline))

    def door(self, entry: str, body: Mapping[str, Any]) -> Door | None:
        self.unknown_keys(body, entry, {"between", "center", "width", "opens_at", "entrance"})
        between = self.field(body, entry, "between", as_name_pair, required=True)
        center = self.field(body, entry, "center", as_point, required=True)
        width = self.field(body, entry, "width", as_positive, default=0.9)
        opens_at = self.field(body, entry, "opens_at", as_non_negative, default=None)
        entrance = self.field(body, entry, "entrance", as_bool, default=False)
        if between is None or center is None:
            return None
        return Door(_entry_name(entry), between, center, width or 0.9, opens_at, bool(entrance))

    def location(self, entry: str, body: Mapping[str, Any]) -> Location | None:
        self.unknown_keys(body, entry, {"room", "center", "size", "height", "yaw", "stand_pose",
                                        "placement", "beacon", "manipulable", "category", "trash_bin"})
        room = self.field(body, entry, "room", as_name, required=True)
        center = self.field(body, entry, "center", as_point, required=True)
        size = self.field(body, entry, "size", as_size2, required=True)
        height = self.field(body, entry, "height", as_non_negative, required=True)
        yaw = self.field(body, entry, "yaw", as_number, default=0.0)
        stand = self.field(body, entry, "stand_pose", as_pose, required=True)
        placement = self.field(body, entry, "placement", as_bool, default=False)
        beacon = self.field(body, entry, "beacon", as_bool, default=False)
        manipulable = self.field(body, entry, "manipulable", as_bool, default=bool(placement))
        category = self.field(body, entry, "category", as_name, default=None)
        trash_bin = self.field(body, entry, "trash_bin", as_bool, default=False)
        if not placement and not beacon:
            self.fail(entry, "placement", "a location must be a placement, a beacon or both "
                      "(set 'placement: true' or 'beacon: true')")
        if None in (room, center, size, height, stand):
            return None
        assert room is not None and center is not None and size is not None and stand is not None
        return Location(_entry_name(entry), room, center, size, float(height or 0.0), float(yaw or 0.0),
                        stand, bool(placement), bool(beacon), bool(manipulable), category, bool(trash_bin))

    def category(self, entry: str, body: Mapping[str, Any]) -> Category:
        # a Category even without a default location: None would drop the category from the section
        self.unknown_keys(body, entry, {"default_location", "singular", "plural"})
        name = _entry_name(entry)
        return Category(name, self.field(body, entry, "default_location", as_name, default=None), (),
                        self.field(body, entry, "singular", as_phrase, default=name) or name,
                        self.field(body, entry, "plural", as_phrase, default=name) or name)

    def object(self, entry: str, body: Mapping[str, Any]) -> ObjectSpec | None:
        self.unknown_keys(body, entry, {"category", "kind", "shape", "size", "start", "mass"})
        category = self.field(body, entry, "category", as_name, required=True)
        kind = self.field(body, entry, "kind", one_of(OBJECT_KINDS), default="known")
        shape = self.field(body, entry, "shape", one_of(SHAPES), default="box")
        size = self.field(body, entry, "size", as_size3, required=True)
        start = self.field(body, entry, "start", as_name, default=None)
        mass = self.field(body, entry, "mass", as_positive, default=0.3)
        if category is None or size is None:
            return None
        return ObjectSpec(_entry_name(entry), category, kind or "known", shape or "box", size, start, mass or 0.3)

    def person(self, entry: str, body: Mapping[str, Any]) -> PersonSpec | None:
        self.unknown_keys(body, entry, {"gender", "room", "pose", "posture", "gesture", "clothes", "route",
                                        "arrives_at", "present", "known"})
        gender = self.field(body, entry, "gender", one_of(GENDERS), required=True)
        room = self.field(body, entry, "room", as_name, required=True)
        pose = self.field(body, entry, "pose", as_pose, required=True)
        posture = self.field(body, entry, "posture", fixed_value(Posture), default=Posture.STANDING)
        gesture = self.field(body, entry, "gesture", fixed_value(Gesture), default=None)
        clothes = self.field(body, entry, "clothes", as_clothes, default=None)
        no_route: tuple[Pose2D, ...] = ()
        route = self.field(body, entry, "route", as_pose_list, default=no_route)
        arrives_at = self.field(body, entry, "arrives_at", as_non_negative, default=None)
        present = self.field(body, entry, "present", as_bool, default=True)
        known = self.field(body, entry, "known", as_bool, default=True)
        if gender is None or room is None or pose is None:
            return None
        return PersonSpec(_entry_name(entry), gender, room, pose, posture or Posture.STANDING, gesture,
                          route or (), arrives_at, bool(present), clothes,
                          bool(known))

    def questions(self, raw: Any) -> tuple[Question, ...]:
        if not isinstance(raw, list):
            self.fail("section 'questions'", None, f"must be a list of {{q: ..., a: ...}}, not {value_kind(raw)}")
            return ()
        out = []
        for i, item in enumerate(raw, start=1):
            entry = f"question {i}"
            if not isinstance(item, dict):
                self.fail(entry, None, f"must be a mapping with 'q' and 'a', not {value_kind(item)}")
                continue
            self.unknown_keys(item, entry, {"q", "a"})
            q = self.field(item, entry, "q", as_text, required=True)
            a = self.field(item, entry, "a", as_text, required=True)
            if q is not None and a is not None:
                out.append(Question(q, a))
        return tuple(out)

    def aliases(self, raw: Any) -> dict[str, str]:
        if not isinstance(raw, dict):
            self.fail("section 'aliases'", None, f"must be a mapping of alias to name, not {value_kind(raw)}")
            return {}
        out = {}
        for alias, target in raw.items():
            entry = f"alias '{alias}'"
            if not isinstance(target, str) or not target.strip():
                self.fail(entry, "target", f"must be the name of something in the arena, not {value_kind(target)}")
                continue
            out[normalize(str(alias))] = canonical(target)
        return out


def _entry_name(entry: str) -> str:
    return entry.split("'", 2)[1]


def _centre_pose(outline: tuple[Point, ...]) -> Pose2D:
    cx, cy = geometry.centroid(outline)
    return Pose2D(round(cx, 3), round(cy, 3), 0.0)
