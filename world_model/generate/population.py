"""Who and what is in a generated home: the robot's waiting pose and the operator, the object
categories with their usual placements, the objects on placements, the people with their
standing spots, and the aliases.

Every word comes from a shipped arena's vocabulary (`leipzig_2016`: its objects, categories
with their singular and plural, people, questions and robot facts), so the interpreter and the
command generator know them; only the furniture names are the generator's own
(`furniture.CATALOGUE`). Gestures and postures are the fixed values of `world_model.attributes`;
a person wears the clothes the vocabulary arena gives them.
"""

from __future__ import annotations

import functools
import math
import random
from dataclasses import dataclass, field, replace

from world_model.arena import DEFAULT_ARENA, Arena, ObjectSpec, load_arena, normalize
from world_model.attributes import Clothes, Gesture, Posture
from world_model.generate.furniture import HEADING, Layout, Piece, Pose, door_zones, leaves_a_way
from world_model.generate.rooms import MM, FloorPlan, Rect, RoomPlan

#: The arena whose words a generated home uses.
VOCABULARY_ARENA = DEFAULT_ARENA

#: Where a category's objects usually are: the first of these kinds of room the home has.
CATEGORY_ROOMS = {
    "snacks": ("living_room", "office", "kitchen"),
    "candies": ("bedroom", "living_room", "dining_room"),
    "food": ("kitchen", "dining_room"),
    "drinks": ("kitchen", "dining_room", "living_room"),
    "toiletries": ("bathroom", "bedroom"),
    "containers": ("kitchen", "dining_room"),
}
#: Other words for the generator's furniture and rooms, used when the target exists (then the
#: vocabulary arena's own aliases, likewise).
ALIASES = (
    ("couch", "sofa"), ("refrigerator", "fridge"), ("closet", "wardrobe"),
    ("television stand", "tv_stand"), ("tv", "tv_stand"), ("night stand", "bedside"),
    ("nightstand", "bedside"), ("bedside table", "bedside"), ("book case", "bookcase"),
    ("cooker", "stove"), ("basin", "washbasin"), ("bath", "bathtub"), ("lounge", "living_room"),
    ("hallway", "corridor"), ("hallway", "hall"), ("hall", "corridor"), ("corridor", "hall"),
    ("study", "office"), ("dining area", "dining_room"), ("front door", "entrance"),
    ("entrance door", "entrance"),
)
#: Spots people stand at: clear of walls and furniture, and of where the robot stands.
PERSON_CLEARANCE = 400
PERSON_APART = 600
STAND_CLEARANCE = 650
#: Nobody stands nearer a room's stand pose than this: the robot looks at the room from there.
OVERLOOK = 1200
#: The operator stands this far in front of the robot's waiting pose.
OPERATOR_DISTANCE = 1100


@dataclass(frozen=True)
class Person:
    """A person of the home (see `PersonSpec`); poses in millimetres."""

    name: str
    gender: str
    room: str
    pose: Pose
    posture: Posture = Posture.STANDING
    gesture: Gesture | None = None
    route: tuple[Pose, ...] = ()
    arrives_at: float | None = None
    present: bool = True
    clothes: Clothes | None = None


@dataclass
class Population:
    """Everything of a generated home besides its rooms and furniture."""

    vocabulary: Arena
    waiting: Pose
    operator: Pose
    #: category -> its usual placement
    categories: dict[str, str]
    #: placement -> the category it is the usual place of
    location_category: dict[str, str]
    objects: list[ObjectSpec]
    people: list[Person]
    aliases: list[tuple[str, str]] = field(default_factory=list)


@functools.lru_cache(maxsize=1)
def vocabulary() -> Arena:
    """The shipped arena whose words generated homes use (read once)."""
    return load_arena(VOCABULARY_ARENA)


def _blocked(p: MM, room: Rect, pieces: list[Piece], zones: list[Rect], wall: float, furniture: float) -> bool:
    return (not room.contains(p) or room.wall_distance(p) < wall
            or any(pc.rect.distance(p) < furniture for pc in pieces)
            or any(z.contains(p) for z in zones))


def _lattice(room: Rect) -> list[MM]:
    return [(float(x), float(y)) for x in range(room.x0 + 100, room.x1, 100)
            for y in range(room.y0 + 100, room.y1, 100)]


def _waiting_and_operator(rng: random.Random, plan: FloorPlan, layout: Layout) -> tuple[Pose, Pose] | None:
    """The robot's waiting pose in the living room, where its floor is most open (not wedged
    between furniture, where anyone standing by it would shut the robot in), and the operator
    facing it."""
    room = plan.room("living_room")
    pieces = layout.in_room(room.name)
    zones = door_zones(plan, room)
    stands = layout.stand_points()

    def openness(p: MM) -> float:
        return min([room.rect.wall_distance(p)] + [pc.rect.distance(p) for pc in pieces]
                   + [math.dist(p, s) - 300 for s in stands])
    staged = layout.room_staging_spots()   # someone put "in the living room" stands there
    points = [p for p in _lattice(room.rect)
              if not _blocked(p, room.rect, pieces, zones, 550, 500) and all(math.dist(p, s) >= 600 for s in stands)
              and all(math.dist(p, s) >= 1000 for s in staged)]
    rng.shuffle(points)
    points.sort(key=lambda p: -openness(p))   # stable: ties stay shuffled
    headings = list(HEADING)
    for p in points:
        rng.shuffle(headings)
        for heading in headings:
            dx, dy = {"east": (1, 0), "north": (0, 1), "west": (-1, 0), "south": (0, -1)}[heading]
            op = (p[0] + dx * OPERATOR_DISTANCE, p[1] + dy * OPERATOR_DISTANCE)
            if _blocked(op, room.rect, pieces, zones, PERSON_CLEARANCE, PERSON_CLEARANCE):
                continue
            if any(math.dist(op, s) < STAND_CLEARANCE for s in stands) \
                    or any(math.dist(op, s) < 1300 for s in staged):   # the robot passes between them
                continue
            back = {"east": "west", "west": "east", "north": "south", "south": "north"}[heading]
            return Pose(p[0], p[1], HEADING[heading]), Pose(op[0], op[1], HEADING[back])
    return None


def _spots(plan: FloorPlan, layout: Layout, room: RoomPlan, avoid: list[MM]) -> list[MM]:
    """Where a person may stand in `room`: clear of walls, furniture, doorways and the points
    in `avoid`, and not across a passage."""
    pieces = layout.in_room(room.name)
    zones = door_zones(plan, room)
    return [p for p in _lattice(room.rect)
            if not _blocked(p, room.rect, pieces, zones, PERSON_CLEARANCE, PERSON_CLEARANCE)
            and all(math.dist(p, a) >= STAND_CLEARANCE for a in avoid)
            and leaves_a_way(p, room.rect, pieces)]


def _facing(p: MM, target: MM) -> float:
    return round(math.atan2(target[1] - p[1], target[0] - p[0]), 4) + 0.0


def _people(rng: random.Random, plan: FloorPlan, layout: Layout, words: Arena, waiting: Pose,
            operator: Pose) -> list[Person] | None:
    """A subset of the vocabulary's people, a few present in the scene (one arrives late and
    walks a route), the others known by name with a spot staging puts them at. Two waving (one
    present), now and then another gesture; one absent person sitting and one lying; clothes as
    the vocabulary arena has them."""
    rooms = [r for r in plan.rooms if r.kind != "corridor"]   # nobody stands about in the corridor
    total = min(len(words.people), rng.randint(2 * len(plan.rooms) + 2, 3 * len(plan.rooms) + 4))
    chosen = set(rng.sample(sorted(words.people), total))
    names = [n for n in words.people if n in chosen]   # the vocabulary's order
    present_count = rng.randint(2, max(2, min(5, len(rooms))))
    present = set(rng.sample(names, present_count))
    waving = set(rng.sample(sorted(present), 1)) | set(rng.sample(sorted(set(names) - present), 1))
    late = rng.choice(sorted(present))
    sitting = rng.choice(sorted(set(names) - present))
    # not drawn: a draw here would change every later one, and so every home
    lying = next(n for n in names if n not in present and n != sitting)
    gestures = [g for g in Gesture if g is not Gesture.WAVING]
    taken: list[MM] = layout.stand_points() + [waiting.point, operator.point]
    people_at: list[MM] = []

    # the room's stand pose overlooks the room: nobody stands right in front of the robot there
    overlook = [s.point for s in layout.room_stands.values()]
    base = {room.name: [p for p in _spots(plan, layout, room, taken)
                        if all(math.dist(p, q) >= OVERLOOK for q in overlook)] for room in rooms}

    def free_spots(room: RoomPlan) -> list[MM]:
        return [p for p in base[room.name] if all(math.dist(p, q) >= PERSON_APART for q in people_at)]
    present_rooms: list[RoomPlan] = []
    out: dict[str, Person] = {}
    # the present and the waving people first, while every room still has spots
    for name in sorted(names, key=lambda n: (n not in present, n not in waving, names.index(n))):
        spec = words.people[name]
        # present people in rooms of their own, the others anywhere with a spot left
        pool = [r for r in rooms if r not in present_rooms] if name in present else list(rooms)
        rng.shuffle(pool)
        room, spots = next(((r, s) for r in pool if (s := free_spots(r))), (rooms[0], []))
        if not spots:
            if name in present or name in waving:
                return None
            continue   # the home is full: one name fewer
        if name in present:
            present_rooms.append(room)
        spot = rng.choice(spots)
        people_at.append(spot)
        gesture = Gesture.WAVING if name in waving else (rng.choice(gestures) if rng.random() < 0.3 else None)
        pose = Pose(spot[0], spot[1], _facing(spot, room.rect.center))
        route: tuple[Pose, ...] = ()
        arrives_at = None
        if name == late:
            arrives_at = float(rng.choice((60, 90, 120)))
            walk = [spot]
            for _ in range(2):
                steps = [p for p in spots if 800 <= math.dist(p, walk[-1]) <= 2500
                         and all(math.dist(p, q) >= 800 for q in walk)]
                if steps:
                    walk.append(rng.choice(steps))
            if len(walk) > 1:
                route = tuple(Pose(p[0], p[1], 0.0) for p in walk)
        posture = Posture.SITTING if name == sitting else Posture.LYING if name == lying else Posture.STANDING
        out[name] = Person(name, spec.gender, room.name, pose, posture, gesture, route, arrives_at, name in present,
                           spec.clothes)
    return [out[n] for n in names if n in out]


def _placements(layout: Layout) -> list[Piece]:
    """The placements objects may start on and categories belong on (not the trash bin)."""
    return [p for p in layout.pieces if p.kind.placement and not p.kind.trash_bin]


def _capacity(piece: Piece) -> int:
    """How many objects start on the piece: the simulator stands them in a row along its
    width (about 15 cm each); one place of the row is left free for an object put there."""
    return max(1, (piece.size[0] - 40) // 150 - 1)


def _categories(rng: random.Random, plan: FloorPlan, layout: Layout, words: Arena) -> dict[str, str]:
    """Each category's usual placement: in the first kind of room it belongs in that the home
    has, a placement no other category has taken if there is one."""
    kinds = {r.name: r.kind for r in plan.rooms}
    placements = _placements(layout)
    out: dict[str, str] = {}
    for category in words.categories:
        wanted = CATEGORY_ROOMS.get(category, ())
        pool: list[Piece] = []
        for kind in wanted:
            pool = [p for p in placements if kinds[p.room] == kind]
            if pool:
                break
        pool = pool or placements
        free = [p for p in pool if p.name not in out.values()]
        out[category] = rng.choice(free or pool).name
    return out


def _objects(rng: random.Random, layout: Layout, words: Arena, defaults: dict[str, str]) -> list[ObjectSpec]:
    """Some of each category's objects (at least two), most on their category's placement,
    the rest on other placements with room left."""
    placements = _placements(layout)
    load = {p.name: 0 for p in placements}
    room_for = {p.name: _capacity(p) for p in placements}
    out: list[ObjectSpec] = []
    for category in words.categories:
        group = [n for n, o in words.objects.items() if o.category == category]
        chosen = set(rng.sample(group, rng.randint(min(2, len(group)), len(group))))
        for name in group:
            if name not in chosen:
                continue
            start = defaults[category]
            if rng.random() < 0.25 or load[start] >= room_for[start]:
                spare = [p.name for p in placements if load[p.name] < room_for[p.name]]
                start = rng.choice(spare) if spare else start
            load[start] += 1
            out.append(replace(words.objects[name], start=start))
    return out


def _aliases(names: list[str], words: Arena) -> list[tuple[str, str]]:
    """The aliases whose target the home has and which are no other name of it: the table's,
    then the vocabulary arena's for its words (not for its rooms, which the home does not
    share)."""
    known = set(names)
    said = {normalize(n) for n in names}
    theirs = sorted((a, t) for a, t in words.aliases.items() if t not in words.rooms)
    out: list[tuple[str, str]] = []
    for alias, target in list(ALIASES) + theirs:
        if target in known and normalize(alias) not in said:
            out.append((alias, target))
            said.add(normalize(alias))
    return out


def populate(rng: random.Random, plan: FloorPlan, layout: Layout, words: Arena) -> Population | None:
    """The home's people, objects and poses; None when this draw leaves no room for them."""
    poses = _waiting_and_operator(rng, plan, layout)
    if poses is None:
        return None
    waiting, operator = poses
    people = _people(rng, plan, layout, words, waiting, operator)
    if people is None:
        return None
    defaults = _categories(rng, plan, layout, words)
    location_category: dict[str, str] = {}
    for category, place in defaults.items():
        location_category.setdefault(place, category)
    objects = _objects(rng, layout, words, defaults)
    names = ([r.name for r in plan.rooms] + [p.name for p in layout.pieces] + [o.name for o in objects]
             + [w for c in defaults for w in words.categories[c].words] + [p.name for p in people]
             + [d.name for d in plan.doors])
    return Population(words, waiting, operator, defaults, location_category, objects, people,
                      _aliases(names, words))
