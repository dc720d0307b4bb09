"""The arena's data model: frozen dataclasses for the rooms, doors, furniture, objects, people
and poses of the home, and the `Arena` that names them all and resolves aliases.

Kept apart from the YAML loader and the validator so that code that only reads an arena
(the interpreter's vocabulary, the simulator's scene, the world model's priors) depends on
the data alone; this module imports neither of them.
"""

from __future__ import annotations

import math
import re
from collections.abc import Iterator
from dataclasses import dataclass, field

from world_model import geometry
from world_model.attributes import Clothes, Gesture, Posture
from world_model.geometry import Point

#: This part's public names, which the package re-exports.
__all__ = ["GENDERS", "KINDS", "OBJECT_KINDS", "OUTSIDE", "POSTURES", "SHAPES", "Arena", "Category",
           "Door", "Location", "ObjectSpec", "PersonSpec", "Pose2D", "Question", "Room",
           "canonical", "normalize"]

#: The world beyond the entrance door: a door may lead there, no room may be called so.
OUTSIDE = "outside"

#: What a name of an arena may denote (`Arena.kind_of`). Gestures, postures and clothes are
#: fixed values (`world_model.attributes`), not names an arena defines.
KINDS = ("room", "placement", "beacon", "object", "category", "person", "door")
GENDERS = ("female", "male")
POSTURES = tuple(str(p) for p in Posture)
OBJECT_KINDS = ("known", "alike")
SHAPES = ("box", "cylinder", "sphere")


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
    #: Where "throw it in the trash" puts things (at most one location of an arena).
    trash_bin: bool = False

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
    """An object category, the placement where its objects usually are, its objects, and how
    commands name one of it and many of it (`singular` "drink", `plural` "drinks"; canonical
    like every name; both default to the category's name)."""

    name: str
    default_location: str | None
    objects: tuple[str, ...]
    singular: str = ""
    plural: str = ""

    def __post_init__(self) -> None:
        # an empty word is the category's own name (frozen: set through object.__setattr__)
        for word in ("singular", "plural"):
            if not getattr(self, word):
                object.__setattr__(self, word, self.name)

    @property
    def words(self) -> tuple[str, ...]:
        """The category's name and the other canonical words that name it (no repeats)."""
        return tuple(dict.fromkeys((self.name, self.singular, self.plural)))


@dataclass(frozen=True)
class PersonSpec:
    """A person of the arena: gender (for "her"/"him"), the room and spot they stand at,
    posture, gesture and clothes, an optional walking route, and when they arrive (None: there
    from the start). `present` false means the person is known by name but not in the scene at
    the start (a scenario's staging puts them somewhere). `known` false means the robot has
    not met them: it does not recognise their face (until it learns it, `learn_person`).

    Posture, gesture and clothes are scene defaults: what the simulator shows. The world model
    does not believe them until the robot has seen them (its priors hold only the gender)."""

    name: str
    gender: str
    room: str
    pose: Pose2D
    posture: Posture = Posture.STANDING
    gesture: Gesture | None = None
    route: tuple[Pose2D, ...] = ()
    arrives_at: float | None = None
    present: bool = True
    clothes: Clothes | None = None
    known: bool = True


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
        for category in self.categories.values():
            for word in category.words:
                index.setdefault(normalize(word), category.name)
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

    @property
    def trash_bin(self) -> str | None:
        """The location "throw it in the trash" puts things on (its canonical name), or None
        when the arena has none."""
        return next((n for n, loc in self.locations.items() if loc.trash_bin), None)

    def all_names(self) -> Iterator[str]:
        """Every canonical name of the arena (rooms, locations, objects, categories, people,
        doors). A category's singular and plural resolve to it but are not names of their own."""
        yield from self.rooms
        yield from self.locations
        yield from self.objects
        yield from self.categories
        yield from self.people
        yield from self.doors

    def resolve(self, word: str) -> str | None:
        """The canonical name for a name, a category's singular or plural, or an alias, in any
        case, with spaces or underscores."""
        return self._index.get(normalize(word))

    def kind_of(self, name: str) -> str | None:
        """What a name (or alias) denotes: "room", "placement", "beacon" (a location that is both
        is a "placement"), "object", "category", "person" or "door" (see `KINDS`)."""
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
        return None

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
