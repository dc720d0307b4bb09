"""The arena: the fixed description of the home the robot works in, loaded from a YAML file.

An arena file names the rooms (outlines, doors), the furniture (placements
objects stand on, beacons the robot goes to), the objects and their
categories, the people, the robot's start and waiting poses, aliases for any
name, the questions people may ask and facts about the robot. It is the
vocabulary of the interpreter, the scene of the simulator and the priors of
the world model; this module is the contract all three read
(`docs/arena-api.md`), and `ARENA_FORMAT.md` describes the file.

`load_arena` validates everything it reads and reports every problem it finds
as one `ArenaError` whose lines name the file, the entry and the field.
"""

from __future__ import annotations

import math
import re
from collections.abc import Callable, Iterator, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, TypeVar

import yaml

from world_model import geometry, yamlfile
from world_model.geometry import Point

ARENAS_DIR = Path(__file__).resolve().parent / "arenas"
DEFAULT_ARENA = "leipzig_2016"
OUTSIDE = "outside"

KINDS = ("room", "placement", "beacon", "object", "category", "person", "door", "gesture")
GENDERS = ("female", "male")
POSTURES = ("standing", "sitting", "lying")
OBJECT_KINDS = ("known", "alike")
SHAPES = ("box", "cylinder", "sphere")

#: Clearance kept from furniture and walls by a person's standing spot (a person's radius).
PERSON_RADIUS = 0.25
#: Furthest a stand pose may be from the furniture it serves (the arm must reach).
MAX_STAND_DISTANCE = 1.0
#: Largest angle between a stand pose's heading and the direction to its furniture.
MAX_STAND_BEARING = math.radians(30.0)
#: Gap furniture keeps from the wall line (half a wall's thickness).
WALL_MARGIN = 0.05


class ArenaError(ValueError):
    """A bad arena file. The message names the file, the entry and the field of every problem;
    `problems` holds them one by one."""

    def __init__(self, source: str, problems: list[str]):
        self.source = source
        self.problems = list(problems)
        head = f"{source}: {len(problems)} problem(s) in the arena file"
        super().__init__(head + "".join(f"\n  {source}: {p}" for p in problems) if len(problems) > 1
                         else f"{source}: {problems[0]}")


@dataclass(frozen=True)
class Pose2D:
    """A pose on the arena's floor: position in metres, heading in radians."""

    x: float
    y: float
    yaw: float = 0.0

    @property
    def point(self) -> Point:
        return (self.x, self.y)

    def distance_to(self, other: Pose2D | Point) -> float:
        ox, oy = (other.x, other.y) if isinstance(other, Pose2D) else other
        return math.hypot(self.x - ox, self.y - oy)


@dataclass(frozen=True)
class Room:
    """A room: its outline (wall centre lines, counter-clockwise) and a pose in free space the
    robot can go to when told to go to the room."""

    name: str
    outline: tuple[Point, ...]
    stand_pose: Pose2D = Pose2D(0.0, 0.0)

    def contains(self, point: Point) -> bool:
        return geometry.contains(self.outline, point)


@dataclass(frozen=True)
class Door:
    """An opening in a wall between two rooms, or between a room and `outside`.
    The entrance door is closed until `opens_at` (simulated seconds; None: always open)."""

    name: str
    rooms: tuple[str, str]
    center: Point
    width: float
    opens_at: float | None = None
    is_entrance: bool = False


@dataclass(frozen=True)
class Location:
    """A piece of furniture: a placement (objects are taken from and put on it), a beacon
    (the robot goes there and finds people there), or both."""

    name: str
    room: str
    center: Point
    size: tuple[float, float]
    height: float
    yaw: float
    stand_pose: Pose2D
    is_placement: bool
    is_beacon: bool
    manipulable: bool
    category: str | None = None

    @property
    def footprint(self) -> tuple[Point, ...]:
        return geometry.footprint(self.center, self.size, self.yaw)


@dataclass(frozen=True)
class ObjectSpec:
    """An object the robot may be asked about: its category, whether the robot was trained on it
    (`known`) or only on look-alikes (`alike`), its shape and size (x, y, z in metres) for the
    simulator, its mass, and the placement it starts on (None: not in the scene)."""

    name: str
    category: str
    kind: str
    shape: str
    size: tuple[float, float, float]
    start: str | None
    mass: float = 0.3


@dataclass(frozen=True)
class Category:
    """An object category, the placement where its objects usually are, and its objects."""

    name: str
    default_location: str | None
    objects: tuple[str, ...]


@dataclass(frozen=True)
class PersonSpec:
    """A person of the arena: gender (for "her"/"him"), the room and spot they stand at,
    posture and gesture, an optional walking route, and when they arrive (None: there from the
    start). `present` false means the person is known by name but not in the scene at the start
    (a scenario's staging puts them somewhere)."""

    name: str
    gender: str
    room: str
    pose: Pose2D
    posture: str = "standing"
    gesture: str | None = None
    route: tuple[Pose2D, ...] = ()
    arrives_at: float | None = None
    present: bool = True


@dataclass(frozen=True)
class Question:
    """A question a person may ask the robot, and the answer it gives."""

    text: str
    answer: str


@dataclass(frozen=True)
class Arena:
    """A loaded, validated arena. Every name is canonical (`kitchen_table`); see `display`."""

    name: str
    source: str
    rooms: dict[str, Room]
    doors: dict[str, Door]
    locations: dict[str, Location]
    objects: dict[str, ObjectSpec]
    categories: dict[str, Category]
    people: dict[str, PersonSpec]
    gestures: tuple[str, ...]
    questions: tuple[Question, ...]
    aliases: dict[str, str]
    robot_start: Pose2D
    waiting_pose: Pose2D
    entrance_door: str
    operator_pose: Pose2D
    robot_facts: dict[str, str]
    robot_radius: float = 0.3
    description: str = ""
    _index: dict[str, str] = field(default_factory=dict, repr=False, compare=False)

    def __post_init__(self) -> None:
        index: dict[str, str] = {}
        for name in self.all_names():
            index[normalize(name)] = name
        for alias, target in self.aliases.items():
            index.setdefault(normalize(alias), target)
        self._index.clear()
        self._index.update(index)

    @property
    def placements(self) -> dict[str, Location]:
        return {n: loc for n, loc in self.locations.items() if loc.is_placement}

    @property
    def beacons(self) -> dict[str, Location]:
        return {n: loc for n, loc in self.locations.items() if loc.is_beacon}

    def all_names(self) -> Iterator[str]:
        """Every canonical name of the arena (rooms, locations, objects, categories, people,
        doors, gestures)."""
        yield from self.rooms
        yield from self.locations
        yield from self.objects
        yield from self.categories
        yield from self.people
        yield from self.doors
        yield from (canonical(g) for g in self.gestures)

    def resolve(self, word: str) -> str | None:
        """The canonical name for a name or alias in any case, with spaces or underscores."""
        return self._index.get(normalize(word))

    def kind_of(self, name: str) -> str | None:
        """What a name (or alias) denotes: "room", "placement", "beacon" (a location that is both
        is a "placement"), "object", "category", "person", "door" or "gesture"."""
        canon = self.resolve(name)
        if canon is None:
            return None
        if canon in self.rooms:
            return "room"
        if canon in self.locations:
            return "placement" if self.locations[canon].is_placement else "beacon"
        if canon in self.objects:
            return "object"
        if canon in self.categories:
            return "category"
        if canon in self.people:
            return "person"
        if canon in self.doors:
            return "door"
        return "gesture"

    def room_of(self, name: str) -> str | None:
        """The room a location is in, an object starts in, or a person is in at the start."""
        canon = self.resolve(name)
        if canon is None:
            return None
        if canon in self.rooms:
            return canon
        if canon in self.locations:
            return self.locations[canon].room
        if canon in self.objects:
            start = self.objects[canon].start
            return None if start is None else self.room_of(start)
        if canon in self.people:
            return self.people[canon].room
        return None

    def room_at(self, point: Point) -> str | None:
        """The room whose outline contains a point on the floor (None: outside)."""
        for room in self.rooms.values():
            if room.contains(point):
                return room.name
        return None

    @staticmethod
    def display(name: str) -> str:
        """How a canonical name is spoken: `kitchen_table` -> "kitchen table"."""
        return name.replace("_", " ")


def normalize(word: str) -> str:
    """Lower case, words separated by single spaces: the key aliases and names are matched by."""
    return " ".join(re.split(r"[\s_]+", word.strip().lower())).strip()


def canonical(word: str) -> str:
    """Canonical form of a phrase: lower case, words joined by underscores."""
    return normalize(word).replace(" ", "_")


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


# --------------------------------------------------------------------------- loading


class _Problem(Exception):
    """One problem in one field; collected by the loader."""


T = TypeVar("T")


class _Loader:
    """Turns parsed YAML into an `Arena`, collecting every problem it finds."""

    def __init__(self, source: str):
        self.source = source
        self.problems: list[str] = []

    def fail(self, entry: str, fieldname: str | None, message: str) -> None:
        where = entry if fieldname is None else f"{entry}, field '{fieldname}'"
        self.problems.append(f"{where}: {message}")

    def build(self, data: Any) -> Arena:
        if not isinstance(data, dict):
            raise ArenaError(self.source, [f"the file must be a mapping of sections, not {_kind(data)}"])
        known = {"name", "description", "rooms", "doors", "locations", "categories", "objects",
                 "people", "gestures", "questions", "aliases", "robot", "operator", "robot_facts"}
        for key in data:
            if key not in known:
                self.fail(f"section '{key}'", None, f"unknown section (known: {', '.join(sorted(known))})")
        name = self.field(data, "arena", "name", _string, default=Path(self.source).stem)
        description = self.field(data, "arena", "description", _string, default="")
        rooms = self.section(data, "rooms", "room", self.room)
        doors = self.section(data, "doors", "door", self.door)
        locations = self.section(data, "locations", "location", self.location)
        categories_raw = self.section(data, "categories", "category", self.category, required=False)
        objects = self.section(data, "objects", "object", self.object)
        people = self.section(data, "people", "person", self.person, required=False)
        no_gestures: list[str] = []
        gestures = tuple(canonical(g) for g in self.field(data, "arena", "gestures", _string_list,
                                                          default=no_gestures) or ())
        questions = self.questions(data.get("questions", []))
        aliases = self.aliases(data.get("aliases", {}))
        robot = self.field(data, "arena", "robot", _mapping, required=True) or {}
        robot_start = self.field(robot, "robot", "start", _pose, required=True) or Pose2D(0, 0)
        waiting_pose = self.field(robot, "robot", "waiting_pose", _pose, required=True) or Pose2D(0, 0)
        entrance = self.field(robot, "robot", "entrance_door", _name, required=True) or ""
        radius = self.field(robot, "robot", "radius", _positive, default=0.3)
        self.unknown_keys(robot, "robot", {"start", "waiting_pose", "entrance_door", "radius"})
        operator = self.field(data, "arena", "operator", _mapping, required=True) or {}
        operator_pose = self.field(operator, "operator", "pose", _pose, required=True) or Pose2D(0, 0)
        self.unknown_keys(operator, "operator", {"pose"})
        no_facts: dict[str, Any] = {}
        facts_raw = self.field(data, "arena", "robot_facts", _mapping, default=no_facts)
        facts = {}
        for key, value in (facts_raw or {}).items():
            if not isinstance(value, (str, int, float)) or isinstance(value, bool):
                self.fail(f"robot fact '{key}'", "value", f"must be text, not {_kind(value)}")
            else:
                facts[str(key)] = str(value)
        if self.problems:
            raise ArenaError(self.source, self.problems)

        categories = {
            cname: Category(cname, default, tuple(o for o, spec in objects.items() if spec.category == cname))
            for cname, default in categories_raw.items()
        }
        for spec in objects.values():
            if spec.category not in categories:
                self.fail(f"object '{spec.name}'", "category",
                          f"is in category '{spec.category}', which the arena does not define")
        arena = Arena(
            name=name or Path(self.source).stem, source=self.source, rooms=rooms, doors=doors,
            locations=locations, objects=objects, categories=categories, people=people,
            gestures=gestures, questions=questions, aliases=aliases, robot_start=robot_start,
            waiting_pose=waiting_pose, entrance_door=entrance, operator_pose=operator_pose,
            robot_facts=facts, robot_radius=radius if radius is not None else 0.3,
            description=description or "",
        )
        _Validator(arena, self.fail).run()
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
        except _Problem as exc:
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
            self.fail(f"section '{key}'", None, f"must be a mapping of {what} names to entries, not {_kind(raw)}")
            return {}
        out: dict[str, T] = {}
        for raw_name, body in raw.items():
            name = canonical(str(raw_name))
            entry = f"{what} '{name}'"
            if name in out:
                self.fail(entry, None, f"is defined twice in section '{key}'")
                continue
            if not isinstance(body, dict):
                self.fail(entry, None, f"must be a mapping of fields, not {_kind(body)}")
                continue
            before = len(self.problems)
            built = build(entry, body)
            if built is not None and len(self.problems) == before:
                out[name] = built
        return out

    # -- entries

    def room(self, entry: str, body: Mapping[str, Any]) -> Room | None:
        self.unknown_keys(body, entry, {"outline", "stand_pose"})
        outline = self.field(body, entry, "outline", _polygon, required=True)
        stand = self.field(body, entry, "stand_pose", _pose, default=None)
        if outline is None:
            return None
        name = _entry_name(entry)
        return Room(name, outline, stand if stand is not None else _centre_pose(outline))

    def door(self, entry: str, body: Mapping[str, Any]) -> Door | None:
        self.unknown_keys(body, entry, {"between", "center", "width", "opens_at", "entrance"})
        between = self.field(body, entry, "between", _name_pair, required=True)
        center = self.field(body, entry, "center", _point, required=True)
        width = self.field(body, entry, "width", _positive, default=0.9)
        opens_at = self.field(body, entry, "opens_at", _non_negative, default=None)
        entrance = self.field(body, entry, "entrance", _bool, default=False)
        if between is None or center is None:
            return None
        return Door(_entry_name(entry), between, center, width or 0.9, opens_at, bool(entrance))

    def location(self, entry: str, body: Mapping[str, Any]) -> Location | None:
        self.unknown_keys(body, entry, {"room", "center", "size", "height", "yaw", "stand_pose",
                                        "placement", "beacon", "manipulable", "category"})
        room = self.field(body, entry, "room", _name, required=True)
        center = self.field(body, entry, "center", _point, required=True)
        size = self.field(body, entry, "size", _size2, required=True)
        height = self.field(body, entry, "height", _non_negative, required=True)
        yaw = self.field(body, entry, "yaw", _number, default=0.0)
        stand = self.field(body, entry, "stand_pose", _pose, required=True)
        placement = self.field(body, entry, "placement", _bool, default=False)
        beacon = self.field(body, entry, "beacon", _bool, default=False)
        manipulable = self.field(body, entry, "manipulable", _bool, default=bool(placement))
        category = self.field(body, entry, "category", _name, default=None)
        if not placement and not beacon:
            self.fail(entry, "placement", "a location must be a placement, a beacon or both "
                      "(set 'placement: true' or 'beacon: true')")
        if None in (room, center, size, height, stand):
            return None
        assert room is not None and center is not None and size is not None and stand is not None
        return Location(_entry_name(entry), room, center, size, float(height or 0.0), float(yaw or 0.0),
                        stand, bool(placement), bool(beacon), bool(manipulable), category)

    def category(self, entry: str, body: Mapping[str, Any]) -> str | None:
        self.unknown_keys(body, entry, {"default_location"})
        return self.field(body, entry, "default_location", _name, default=None)

    def object(self, entry: str, body: Mapping[str, Any]) -> ObjectSpec | None:
        self.unknown_keys(body, entry, {"category", "kind", "shape", "size", "start", "mass"})
        category = self.field(body, entry, "category", _name, required=True)
        kind = self.field(body, entry, "kind", _choice(OBJECT_KINDS), default="known")
        shape = self.field(body, entry, "shape", _choice(SHAPES), default="box")
        size = self.field(body, entry, "size", _size3, required=True)
        start = self.field(body, entry, "start", _name, default=None)
        mass = self.field(body, entry, "mass", _positive, default=0.3)
        if category is None or size is None:
            return None
        return ObjectSpec(_entry_name(entry), category, kind or "known", shape or "box", size, start, mass or 0.3)

    def person(self, entry: str, body: Mapping[str, Any]) -> PersonSpec | None:
        self.unknown_keys(body, entry, {"gender", "room", "pose", "posture", "gesture", "route",
                                        "arrives_at", "present"})
        gender = self.field(body, entry, "gender", _choice(GENDERS), required=True)
        room = self.field(body, entry, "room", _name, required=True)
        pose = self.field(body, entry, "pose", _pose, required=True)
        posture = self.field(body, entry, "posture", _choice(POSTURES), default="standing")
        gesture = self.field(body, entry, "gesture", _name, default=None)
        no_route: tuple[Pose2D, ...] = ()
        route = self.field(body, entry, "route", _pose_list, default=no_route)
        arrives_at = self.field(body, entry, "arrives_at", _non_negative, default=None)
        present = self.field(body, entry, "present", _bool, default=True)
        if gender is None or room is None or pose is None:
            return None
        return PersonSpec(_entry_name(entry), gender, room, pose, posture or "standing", gesture,
                          route or (), arrives_at, bool(present))

    def questions(self, raw: Any) -> tuple[Question, ...]:
        if not isinstance(raw, list):
            self.fail("section 'questions'", None, f"must be a list of {{q: ..., a: ...}}, not {_kind(raw)}")
            return ()
        out = []
        for i, item in enumerate(raw, start=1):
            entry = f"question {i}"
            if not isinstance(item, dict):
                self.fail(entry, None, f"must be a mapping with 'q' and 'a', not {_kind(item)}")
                continue
            self.unknown_keys(item, entry, {"q", "a"})
            q = self.field(item, entry, "q", _text, required=True)
            a = self.field(item, entry, "a", _text, required=True)
            if q is not None and a is not None:
                out.append(Question(q, a))
        return tuple(out)

    def aliases(self, raw: Any) -> dict[str, str]:
        if not isinstance(raw, dict):
            self.fail("section 'aliases'", None, f"must be a mapping of alias to name, not {_kind(raw)}")
            return {}
        out = {}
        for alias, target in raw.items():
            entry = f"alias '{alias}'"
            if not isinstance(target, str) or not target.strip():
                self.fail(entry, "target", f"must be the name of something in the arena, not {_kind(target)}")
                continue
            out[normalize(str(alias))] = canonical(target)
        return out


class _Validator:
    """Cross-checks a structurally sound arena: references, unique names, and the geometry
    (furniture inside its room and apart, stand poses and standing spots in free space)."""

    def __init__(self, arena: Arena, fail: Callable[[str, str | None, str], None]):
        self.a = arena
        self.fail = fail

    def run(self) -> None:
        self.names()
        self.rooms()
        self.doors()
        self.locations()
        self.objects_and_categories()
        self.people()
        self.robot()
        self.aliases()

    def names(self) -> None:
        seen: dict[str, str] = {}
        groups = (("room", self.a.rooms), ("location", self.a.locations), ("object", self.a.objects),
                  ("category", self.a.categories), ("person", self.a.people), ("door", self.a.doors),
                  ("gesture", {canonical(g): g for g in self.a.gestures}))
        for kind, names in groups:
            for name in names:
                if name == OUTSIDE:
                    self.fail(f"{kind} '{name}'", None, f"'{OUTSIDE}' is reserved for the world beyond the entrance")
                if name in seen:
                    self.fail(f"{kind} '{name}'", None, f"the name is already used by {seen[name]} '{name}'; "
                              "every name in an arena must denote one thing")
                else:
                    seen[name] = kind

    def rooms(self) -> None:
        rooms = list(self.a.rooms.values())
        for room in rooms:
            if geometry.polygon_area(room.outline) < 0.5:
                self.fail(f"room '{room.name}'", "outline", "encloses almost no area (under 0.5 m²)")
        for i, r1 in enumerate(rooms):
            for r2 in rooms[i + 1:]:
                if _interiors_overlap(r1.outline, r2.outline):
                    self.fail(f"room '{r2.name}'", "outline", f"overlaps room '{r1.name}'")

    def doors(self) -> None:
        for door in self.a.doors.values():
            entry = f"door '{door.name}'"
            for room_name in door.rooms:
                if room_name == OUTSIDE:
                    continue
                room = self.a.rooms.get(room_name)
                if room is None:
                    self.fail(entry, "between", f"leads to room '{room_name}', which the arena does not define")
                elif geometry.distance_to_outline(room.outline, door.center) > 0.05:
                    self.fail(entry, "center", f"({door.center[0]}, {door.center[1]}) is not on a wall of room '{room_name}'")
            if door.rooms[0] == door.rooms[1]:
                self.fail(entry, "between", "a door must join two different rooms")
            if door.width < 2 * self.a.robot_radius + 0.1:
                self.fail(entry, "width", f"{door.width} m is too narrow for the robot "
                          f"(radius {self.a.robot_radius} m needs at least {2 * self.a.robot_radius + 0.1:.2f} m)")
            if door.is_entrance and OUTSIDE not in door.rooms:
                self.fail(entry, "entrance", f"the entrance must lead to '{OUTSIDE}'")

    def locations(self) -> None:
        locs = list(self.a.locations.values())
        for loc in locs:
            entry = f"location '{loc.name}'"
            room = self.a.rooms.get(loc.room)
            if room is None:
                self.fail(entry, "room", f"is in room '{loc.room}', which the arena does not define")
                continue
            for corner in loc.footprint:
                if not room.contains(corner) or geometry.distance_to_outline(room.outline, corner) < WALL_MARGIN - 1e-9:
                    self.fail(entry, "center", f"its footprint does not fit inside room '{loc.room}' "
                              f"(corner ({corner[0]:.2f}, {corner[1]:.2f}) is outside or within {WALL_MARGIN} m of a wall)")
                    break
            self.stand_pose(entry, loc, room)
        for i, l1 in enumerate(locs):
            for l2 in locs[i + 1:]:
                if geometry.convex_overlap(l1.footprint, l2.footprint):
                    self.fail(f"location '{l2.name}'", "center", f"its footprint overlaps location '{l1.name}'")

    def stand_pose(self, entry: str, loc: Location, room: Room) -> None:
        pose = loc.stand_pose
        problem = self.free_space_problem(pose.point, self.a.robot_radius, room)
        if problem:
            self.fail(entry, "stand_pose", problem)
            return
        gap = geometry.distance_to_polygon(loc.footprint, pose.point)
        if gap > MAX_STAND_DISTANCE:
            self.fail(entry, "stand_pose", f"is {gap:.2f} m from the furniture, more than {MAX_STAND_DISTANCE} m")
        bearing = math.atan2(loc.center[1] - pose.y, loc.center[0] - pose.x)
        if geometry.angle_difference(bearing, pose.yaw) > MAX_STAND_BEARING:
            self.fail(entry, "stand_pose", f"does not face the furniture (yaw {pose.yaw:.2f} rad, "
                      f"the furniture is at bearing {bearing:.2f} rad)")

    def free_space_problem(self, point: Point, radius: float, room: Room) -> str | None:
        """Why a disc of `radius` at `point` is not in free space of `room` (None if it is)."""
        x, y = point
        if not room.contains(point):
            return f"({x}, {y}) is not inside room '{room.name}'"
        if geometry.distance_to_outline(room.outline, point) < radius:
            return f"({x}, {y}) is closer than {radius} m to a wall of room '{room.name}'"
        for other in self.a.locations.values():
            if geometry.distance_to_polygon(other.footprint, point) < radius:
                return f"({x}, {y}) is closer than {radius} m to location '{other.name}'"
        return None

    def objects_and_categories(self) -> None:
        for spec in self.a.objects.values():
            entry = f"object '{spec.name}'"
            if spec.start is not None:
                loc = self.a.locations.get(spec.start)
                if loc is None:
                    self.fail(entry, "start", f"starts on '{spec.start}', which is not a location of the arena")
                elif not loc.is_placement:
                    self.fail(entry, "start", f"starts on '{spec.start}', which is not a placement")
        for cat in self.a.categories.values():
            if cat.default_location is not None:
                loc = self.a.locations.get(cat.default_location)
                if loc is None or not loc.is_placement:
                    self.fail(f"category '{cat.name}'", "default_location",
                              f"'{cat.default_location}' is not a placement of the arena")
        for loc in self.a.locations.values():
            if loc.category is not None and loc.category not in self.a.categories:
                self.fail(f"location '{loc.name}'", "category",
                          f"category '{loc.category}' is not defined in section 'categories'")

    def people(self) -> None:
        present: list[PersonSpec] = []
        for person in self.a.people.values():
            entry = f"person '{person.name}'"
            room = self.a.rooms.get(person.room)
            if room is None:
                self.fail(entry, "room", f"is in room '{person.room}', which the arena does not define")
                continue
            problem = self.free_space_problem(person.pose.point, PERSON_RADIUS, room)
            if problem:
                self.fail(entry, "pose", problem)
            if person.gesture is not None and person.gesture not in self.a.gestures:
                self.fail(entry, "gesture", f"'{person.gesture}' is not one of the arena's gestures")
            for i, step in enumerate(person.route, start=1):
                in_room = self.a.room_at(step.point)
                if in_room is None:
                    self.fail(entry, "route", f"step {i} ({step.x}, {step.y}) is not inside any room")
                    continue
                problem = self.free_space_problem(step.point, PERSON_RADIUS, self.a.rooms[in_room])
                if problem:
                    self.fail(entry, "route", f"step {i}: {problem}")
            if person.present:
                present.append(person)
        stands = [(f"the stand pose of location '{loc.name}'", loc.stand_pose) for loc in self.a.locations.values()]
        stands += [(f"the stand pose of room '{r.name}'", r.stand_pose) for r in self.a.rooms.values()]
        stands += [("the robot's waiting pose", self.a.waiting_pose), ("the operator", self.a.operator_pose)]
        clearance = PERSON_RADIUS + self.a.robot_radius
        for i, person in enumerate(present):
            for other in present[i + 1:]:
                if person.pose.distance_to(other.pose) < 2 * PERSON_RADIUS:
                    self.fail(f"person '{other.name}'", "pose", f"stands on the spot of person '{person.name}'")
            for what, pose in stands:
                if person.pose.distance_to(pose) < clearance:
                    self.fail(f"person '{person.name}'", "pose", f"blocks {what} (closer than {clearance} m)")

    def robot(self) -> None:
        door = self.a.doors.get(self.a.entrance_door)
        if door is None:
            self.fail("robot", "entrance_door", f"'{self.a.entrance_door}' is not a door of the arena")
        elif OUTSIDE not in door.rooms:
            self.fail("robot", "entrance_door", f"door '{door.name}' does not lead to '{OUTSIDE}'")
        for entry, key, pose, radius in (("robot", "waiting_pose", self.a.waiting_pose, self.a.robot_radius),
                                         ("operator", "pose", self.a.operator_pose, PERSON_RADIUS)):
            room_name = self.a.room_at(pose.point)
            if room_name is None:
                self.fail(entry, key, f"({pose.x}, {pose.y}) is not inside any room")
                continue
            problem = self.free_space_problem(pose.point, radius, self.a.rooms[room_name])
            if problem:
                self.fail(entry, key, problem)
        for room in self.a.rooms.values():
            problem = self.free_space_problem(room.stand_pose.point, self.a.robot_radius, room)
            if problem:
                self.fail(f"room '{room.name}'", "stand_pose", problem + " (give the room a 'stand_pose')")

    def aliases(self) -> None:
        names = set(self.a.all_names())
        normalized = {normalize(n) for n in names}
        for alias, target in self.a.aliases.items():
            entry = f"alias '{alias}'"
            if target not in names:
                self.fail(entry, "target", f"'{target}' is not a name the arena defines")
            if alias in normalized and canonical(alias) != target:
                self.fail(entry, None, f"'{alias}' is already the name of something else")


# --------------------------------------------------------------------------- value converters


def _kind(value: Any) -> str:
    return {dict: "a mapping", list: "a list", str: "text", bool: "true/false", int: "a number",
            float: "a number", type(None): "nothing"}.get(type(value), type(value).__name__)


def _entry_name(entry: str) -> str:
    return entry.split("'", 2)[1]


def _string(value: Any) -> str:
    if not isinstance(value, str):
        raise _Problem(f"must be text, not {_kind(value)}")
    return value


def _text(value: Any) -> str:
    if isinstance(value, bool) or not isinstance(value, (str, int, float)):
        raise _Problem(f"must be text, not {_kind(value)}")
    return str(value)


def _name(value: Any) -> str:
    if not isinstance(value, str) or not value.strip():
        raise _Problem(f"must be a name, not {_kind(value)}")
    return canonical(value)


def _string_list(value: Any) -> list[str]:
    if not isinstance(value, list) or not all(isinstance(v, str) for v in value):
        raise _Problem(f"must be a list of words, not {_kind(value)}")
    return list(value)


def _mapping(value: Any) -> dict[str, Any]:
    if not isinstance(value, dict):
        raise _Problem(f"must be a mapping, not {_kind(value)}")
    return value


def _number(value: Any) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise _Problem(f"must be a number, not {_kind(value)} ({value!r})")
    return float(value)


def _positive(value: Any) -> float:
    number = _number(value)
    if number <= 0:
        raise _Problem(f"must be greater than 0, not {number}")
    return number


def _non_negative(value: Any) -> float:
    number = _number(value)
    if number < 0:
        raise _Problem(f"must not be negative, not {number}")
    return number


def _bool(value: Any) -> bool:
    if not isinstance(value, bool):
        raise _Problem(f"must be true or false, not {_kind(value)} ({value!r})")
    return value


def _choice(options: tuple[str, ...]) -> Callable[[Any], str]:
    def convert(value: Any) -> str:
        if not isinstance(value, str) or value.strip().lower() not in options:
            raise _Problem(f"must be one of {', '.join(options)}, not {value!r}")
        return value.strip().lower()
    return convert


def _numbers(value: Any, count: tuple[int, ...], what: str) -> tuple[float, ...]:
    if not isinstance(value, (list, tuple)) or len(value) not in count:
        raise _Problem(f"must be {what}, not {_kind(value)} ({value!r})")
    try:
        return tuple(_number(v) for v in value)
    except _Problem:
        raise _Problem(f"must be {what} (numbers), not {value!r}") from None


def _point(value: Any) -> Point:
    x, y = _numbers(value, (2,), "a point [x, y]")
    return (x, y)


def _size2(value: Any) -> tuple[float, float]:
    w, d = _numbers(value, (2,), "a size [width, depth]")
    if w <= 0 or d <= 0:
        raise _Problem(f"must be positive, not {value!r}")
    return (w, d)


def _size3(value: Any) -> tuple[float, float, float]:
    x, y, z = _numbers(value, (3,), "a size [x, y, z]")
    if min(x, y, z) <= 0:
        raise _Problem(f"must be positive, not {value!r}")
    return (x, y, z)


def _pose(value: Any) -> Pose2D:
    if isinstance(value, dict):
        unknown = set(value) - {"x", "y", "yaw"}
        if unknown or "x" not in value or "y" not in value:
            raise _Problem(f"must be a pose {{x, y, yaw}} or [x, y, yaw], not {value!r}")
        return Pose2D(_number(value["x"]), _number(value["y"]), _number(value.get("yaw", 0.0)))
    numbers = _numbers(value, (2, 3), "a pose [x, y] or [x, y, yaw]")
    return Pose2D(*numbers)


def _pose_list(value: Any) -> tuple[Pose2D, ...]:
    if not isinstance(value, list):
        raise _Problem(f"must be a list of poses, not {_kind(value)}")
    return tuple(_pose(v) for v in value)


def _polygon(value: Any) -> tuple[Point, ...]:
    if not isinstance(value, list) or len(value) < 3:
        raise _Problem("must be a list of at least three points [x, y]")
    return tuple(_point(v) for v in value)


def _name_pair(value: Any) -> tuple[str, str]:
    if not isinstance(value, list) or len(value) != 2:
        raise _Problem(f"must be two room names [a, b] ('{OUTSIDE}' allowed), not {value!r}")
    a, b = (_name(v) for v in value)
    return (a, b)


def _centre_pose(outline: tuple[Point, ...]) -> Pose2D:
    cx, cy = geometry.centroid(outline)
    return Pose2D(round(cx, 3), round(cy, 3), 0.0)


def _interiors_overlap(a: tuple[Point, ...], b: tuple[Point, ...]) -> bool:
    """Rooms overlap if a point just inside one is inside the other, tested on a few samples
    (vertices nudged inward and the centroid): enough for apartment-like outlines."""
    for poly, other in ((a, b), (b, a)):
        cx, cy = geometry.centroid(poly)
        samples = [(cx, cy)] + [(x + (cx - x) * 0.02, y + (cy - y) * 0.02) for x, y in poly]
        for s in samples:
            if geometry.contains(poly, s) and geometry.contains(other, s) \
                    and geometry.distance_to_outline(other, s) > 1e-6:
                return True
    return False
