"""Furniture for a generated home: pieces from a fixed list of plausible home furniture, along
the walls (a bed with its head on the wall, a sink, a bookcase) or free-standing (tables), each
with the stand pose the robot works from; and each room's own stand pose.

A piece keeps off the walls, off the others, and out of every door's swept opening; its stand
pose is in free space in front of it (or beside it), facing it, and no later piece comes near an
earlier stand pose.
"""

from __future__ import annotations

import math
import random
from collections.abc import Iterator
from dataclasses import dataclass

from world_model.generate.rooms import MM, DoorPlan, FloorPlan, Rect, RoomPlan

#: Gap between furniture and the wall's centre line (the validator wants 0.05 m).
WALL_GAP = 60
#: Door opening kept clear: this much beyond each jamb, this deep into the room on each side.
DOOR_SIDE, DOOR_DEPTH = 200, 1100
#: A stand pose: this far (robot centre) from the piece's face, this clear of walls and furniture.
STAND_GAPS = (500, 550, 600, 650)
STAND_WALL_CLEARANCE = 450
STAND_FURNITURE_CLEARANCE = 420
#: Free-standing pieces keep a passage this wide to walls and other furniture.
PASSAGE = 800
#: Yaws of the four headings, as written in the shipped arenas.
HEADING = {"east": 0.0, "north": 1.5708, "west": 3.1416, "south": -1.5708}


@dataclass(frozen=True)
class Kind:
    """A kind of furniture: where it goes, how big it is (width along the wall or the long
    side, depth), how high its top is, and what the robot does with it."""

    name: str
    rooms: tuple[str, ...]
    width: tuple[int, int]
    depth: tuple[int, int]
    height: tuple[int, int]
    placement: bool = True
    beacon: bool = False
    free: bool = False
    #: Whether the robot may stand beside the piece (a bed) as well as in front of it.
    sides: bool = False
    #: Whether it is the home's trash bin (where "throw it in the trash" puts things).
    trash_bin: bool = False

    @property
    def manipulable(self) -> bool:
        return self.placement


def _k(name: str, rooms: str, width: tuple[int, int], depth: tuple[int, int], height: tuple[int, int],
       flags: str = "p") -> Kind:
    """A catalogue line: flags p(lacement) b(eacon) f(ree-standing) s(ides) t(rash bin)."""
    return Kind(name, tuple(rooms.split()), width, depth, height, "p" in flags, "b" in flags,
                "f" in flags, "s" in flags, "t" in flags)


#: The furniture list. Tall pieces (fridge, wardrobe) are landmarks, not placements: their top
#: is out of the arm's reach.
CATALOGUE: tuple[Kind, ...] = (
    _k("sofa", "living_room", (1700, 2200), (800, 950), (420, 480), "b"),
    _k("tv_stand", "living_room", (1000, 1500), (400, 500), (450, 550), "pb"),
    _k("coffee_table", "living_room", (900, 1200), (500, 650), (400, 460), "pbf"),
    _k("bookcase", "living_room office", (800, 1000), (300, 400), (800, 1100)),
    _k("side_table", "living_room bedroom", (450, 600), (400, 500), (500, 600)),
    _k("armchair", "living_room", (750, 900), (750, 900), (420, 480), "b"),
    _k("living_shelf", "living_room", (800, 1200), (300, 400), (800, 1000)),
    _k("sink", "kitchen", (800, 1200), (550, 650), (880, 920), "pb"),
    _k("fridge", "kitchen", (600, 750), (600, 700), (1750, 1900), "b"),
    _k("cupboard", "kitchen", (800, 1200), (450, 600), (850, 950)),
    _k("kitchen_table", "kitchen", (1000, 1400), (700, 900), (730, 770), "pbf"),
    _k("kitchen_shelf", "kitchen", (600, 1000), (300, 400), (900, 1100)),
    _k("stove", "kitchen", (600, 700), (600, 650), (880, 920), "b"),
    _k("bar", "kitchen", (1100, 1300), (450, 550), (1000, 1050)),
    _k("dining_table", "dining_room kitchen living_room", (1200, 1800), (800, 1000), (730, 770), "pbf"),
    _k("sideboard", "dining_room living_room", (1200, 1600), (400, 500), (800, 900)),
    _k("bench", "dining_room corridor", (1000, 1400), (350, 400), (430, 470), "pb"),
    _k("bed", "bedroom", (1400, 1800), (2000, 2100), (450, 550), "bs"),
    _k("bedside", "bedroom", (450, 600), (400, 450), (500, 600), "pb"),
    _k("wardrobe", "bedroom", (1000, 1600), (550, 650), (1900, 2100), "b"),
    _k("dresser", "bedroom", (800, 1200), (450, 500), (800, 950)),
    _k("desk", "office bedroom", (1200, 1600), (600, 800), (730, 770), "pb"),
    _k("drawer", "office", (400, 550), (450, 550), (600, 700)),
    _k("shelf", "office", (800, 1000), (300, 400), (900, 1100)),
    _k("washbasin", "bathroom", (500, 700), (400, 500), (800, 880), "pb"),
    _k("bathroom_shelf", "bathroom", (500, 700), (300, 350), (850, 950)),
    _k("bathtub", "bathroom", (1500, 1700), (700, 800), (500, 600), "b"),
    _k("toilet", "bathroom", (400, 450), (600, 700), (400, 450), "b"),
    _k("cabinet", "corridor", (600, 1000), (300, 400), (800, 950), "pb"),
    _k("shoe_rack", "corridor", (600, 900), (300, 350), (400, 500)),
)
#: The home's trash bin: not drawn with the rest (`trash_bin_places` puts it where it changes
#: nothing else of the home).
#: Its rooms are in order of preference: the kitchen's, else the first other room with a place.
TRASH_BIN = _k("trash_bin", "kitchen dining_room living_room corridor office bedroom bathroom",
               (400, 400), (350, 350), (500, 500), "pt")
KINDS = {k.name: k for k in (*CATALOGUE, TRASH_BIN)}

#: What each kind of room always has, the biggest piece first (every list has a placement, so
#: objects said to be "in" the room have somewhere to stand), and what it may have.
REQUIRED = {
    "living_room": ("sofa", "tv_stand"),
    "kitchen": ("sink",),
    "bedroom": ("bed", "bedside"),
    "office": ("desk",),
    "bathroom": ("washbasin",),
    "dining_room": ("dining_table",),
    "corridor": ("cabinet",),
}
OPTIONAL = {
    room: tuple(k.name for k in CATALOGUE if room in k.rooms and k.name not in REQUIRED[room])
    for room in REQUIRED
}


@dataclass(frozen=True)
class Pose:
    """A pose in millimetres with one of the four headings (or any yaw, in radians)."""

    x: float
    y: float
    yaw: float

    @property
    def point(self) -> MM:
        return (self.x, self.y)


@dataclass(frozen=True)
class Piece:
    """A placed piece of furniture."""

    kind: Kind
    room: str
    rect: Rect
    height: int
    stand: Pose
    #: Whether the piece's width (along its wall, or its long side) runs along y: it is then
    #: written with yaw 90° and size [width, depth] (its own axes, as the format says).
    turned: bool = False

    @property
    def name(self) -> str:
        return self.kind.name

    @property
    def size(self) -> tuple[int, int]:
        """[width, depth] along the piece's own axes (mm)."""
        r = self.rect
        return (r.depth, r.width) if self.turned else (r.width, r.depth)


@dataclass
class Layout:
    """The furniture of the whole home and each room's stand pose."""

    pieces: list[Piece]
    room_stands: dict[str, Pose]

    def in_room(self, room: str) -> list[Piece]:
        return [p for p in self.pieces if p.room == room]

    def stand_points(self) -> list[MM]:
        return [p.stand.point for p in self.pieces] + [s.point for s in self.room_stands.values()]

    def room_staging_spots(self) -> list[MM]:
        """The open floor ahead of each room's stand pose, kept free of the people and the
        operator the generator places, so that the robot overlooks the room from there."""
        return [(s.x + ROOM_STAGING_AHEAD * math.cos(s.yaw), s.y + ROOM_STAGING_AHEAD * math.sin(s.yaw))
                for s in self.room_stands.values()]


def door_zone(door: DoorPlan) -> Rect:
    """A door's opening kept clear of furniture: the leaf's width and a margin along the wall,
    `DOOR_DEPTH` deep on both sides (covers a leaf swinging either way)."""
    half = door.width // 2 + DOOR_SIDE
    cx, cy = door.center
    if door.horizontal:
        return Rect(cx - half, cy - DOOR_DEPTH, cx + half, cy + DOOR_DEPTH)
    return Rect(cx - DOOR_DEPTH, cy - half, cx + DOOR_DEPTH, cy + half)


def door_zones(plan: FloorPlan, room: RoomPlan) -> list[Rect]:
    """The openings of the room's doors (see `door_zone`)."""
    return [door_zone(door) for door in plan.doors_of(room.name)]


def _size(rng: random.Random, span: tuple[int, int], step: int = 50) -> int:
    return step * rng.randint(-(-span[0] // step), span[1] // step)


class _Room:
    """Placing furniture in one room: what is there already and what must stay clear."""

    def __init__(self, room: RoomPlan, zones: list[Rect], reserved: list[MM]):
        self.room = room
        self.zones = zones
        self.pieces: list[Piece] = []
        self.reserved = list(reserved)

    def fits(self, rect: Rect, stand: Pose, free: bool) -> bool:
        r = self.room.rect
        if rect.x0 < r.x0 + WALL_GAP or rect.x1 > r.x1 - WALL_GAP or rect.y0 < r.y0 + WALL_GAP \
                or rect.y1 > r.y1 - WALL_GAP:
            return False
        if free and min(rect.x0 - r.x0, r.x1 - rect.x1, rect.y0 - r.y0, r.y1 - rect.y1) < PASSAGE:
            return False
        if any(rect.gap(z) < 0 for z in self.zones):
            return False
        for other in self.pieces:
            gap = rect.gap(other.rect)
            if gap < 50 or ((free or other.kind.free) and gap < PASSAGE):
                return False
            if other.rect.distance(stand.point) < STAND_FURNITURE_CLEARANCE:
                return False
        if any(rect.distance(p) < STAND_FURNITURE_CLEARANCE for p in self.reserved):
            return False
        return r.contains(stand.point) and r.wall_distance(stand.point) >= STAND_WALL_CLEARANCE \
            and rect.distance(stand.point) >= STAND_FURNITURE_CLEARANCE

    def place(self, rng: random.Random, kind: Kind, tries: int = 60) -> Piece | None:
        for attempt in range(tries):
            shrink = attempt >= tries // 2   # the smallest size once the drawn one kept failing
            width = kind.width[0] if shrink else _size(rng, kind.width)
            depth = kind.depth[0] if shrink else _size(rng, kind.depth)
            found = self._free(rng, width, depth) if kind.free else self._against_wall(rng, kind, width, depth)
            if found is None:
                continue
            rect, stand, turned = found
            if self.fits(rect, stand, kind.free):
                piece = Piece(kind, self.room.name, rect, _size(rng, kind.height, 10), stand, turned)
                self.pieces.append(piece)
                self.reserved.append(stand.point)
                return piece
        return None

    def _against_wall(self, rng: random.Random, kind: Kind, width: int,
                      depth: int) -> tuple[Rect, Pose, bool] | None:
        r = self.room.rect
        side = rng.choice(("south", "north", "west", "east"))
        horizontal = side in ("south", "north")
        lo, hi = (r.x0, r.x1) if horizontal else (r.y0, r.y1)
        first, last = lo + WALL_GAP + width // 2, hi - WALL_GAP - width // 2
        if last < first:
            return None
        roll = rng.random()
        steps = (-(-first // 50), last // 50)   # multiples of 5 cm in between
        if roll < 0.2 or steps[1] < steps[0]:
            along = first   # in a corner
        elif roll < 0.4:
            along = last
        else:
            along = 50 * rng.randint(*steps)
        half = width // 2
        if side == "south":
            rect = Rect(along - half, r.y0 + WALL_GAP, along + half, r.y0 + WALL_GAP + depth)
        elif side == "north":
            rect = Rect(along - half, r.y1 - WALL_GAP - depth, along + half, r.y1 - WALL_GAP)
        elif side == "west":
            rect = Rect(r.x0 + WALL_GAP, along - half, r.x0 + WALL_GAP + depth, along + half)
        else:
            rect = Rect(r.x1 - WALL_GAP - depth, along - half, r.x1 - WALL_GAP, along + half)
        inward = {"south": "north", "north": "south", "west": "east", "east": "west"}[side]
        faces = [inward]
        if kind.sides:
            faces += ["east", "west"] if horizontal else ["north", "south"]
            rng.shuffle(faces)
        found = self._stand(rng, rect, faces)
        return None if found is None else (*found, not horizontal)

    def _free(self, rng: random.Random, width: int, depth: int) -> tuple[Rect, Pose, bool] | None:
        r = self.room.rect
        along_x = (r.width >= r.depth) == (rng.random() < 0.8)
        w, d = (width, depth) if along_x else (depth, width)
        lo_x, hi_x = r.x0 + PASSAGE + w // 2, r.x1 - PASSAGE - w // 2
        lo_y, hi_y = r.y0 + PASSAGE + d // 2, r.y1 - PASSAGE - d // 2
        if hi_x < lo_x or hi_y < lo_y:
            return None
        cx = 50 * rng.randint(-(-lo_x // 50), max(-(-lo_x // 50), hi_x // 50))
        cy = 50 * rng.randint(-(-lo_y // 50), max(-(-lo_y // 50), hi_y // 50))
        rect = Rect(cx - w // 2, cy - d // 2, cx + w // 2, cy + d // 2)
        long_faces = ["north", "south"] if w >= d else ["east", "west"]
        short_faces = ["east", "west"] if w >= d else ["north", "south"]
        rng.shuffle(long_faces)
        rng.shuffle(short_faces)
        found = self._stand(rng, rect, long_faces + short_faces)
        return None if found is None else (*found, not along_x)

    def _stand(self, rng: random.Random, rect: Rect, faces: list[str]) -> tuple[Rect, Pose] | None:
        """The first face of `faces` (the side of the piece the robot stands at) whose stand
        pose is free; the pose faces the piece's centre."""
        gap = rng.choice(STAND_GAPS)
        cx, cy = rect.center
        for face in faces:
            point = {"north": (cx, rect.y1 + gap), "south": (cx, rect.y0 - gap),
                     "east": (rect.x1 + gap, cy), "west": (rect.x0 - gap, cy)}[face]
            toward = {"north": "south", "south": "north", "east": "west", "west": "east"}[face]
            stand = Pose(point[0], point[1], HEADING[toward])
            if self.fits(rect, stand, False):
                return rect, stand
        return None


#: Free floor on one side of a person at least: their body, the robot beside them, a margin.
OPEN_SIDE = 1250


def _ray(p: MM, d: MM, room: Rect, pieces: list[Piece]) -> float:
    """How far from `p` along the direction `d` the floor is free (to a wall or a piece)."""
    def slab(lo: float, hi: float, o: float, v: float) -> tuple[float, float]:
        if abs(v) < 1e-12:
            return (-math.inf, math.inf) if lo <= o <= hi else (math.inf, -math.inf)
        a, b = (lo - o) / v, (hi - o) / v
        return (min(a, b), max(a, b))
    ex, ey = slab(room.x0, room.x1, p[0], d[0]), slab(room.y0, room.y1, p[1], d[1])
    best = min(ex[1], ey[1])
    for pc in pieces:
        r = pc.rect
        (ax, bx), (ay, by) = slab(r.x0, r.x1, p[0], d[0]), slab(r.y0, r.y1, p[1], d[1])
        enter, leave = max(ax, ay), min(bx, by)
        if enter <= leave and 0 <= enter < best:
            best = enter
    return best


#: Directions a person must not stand across: four lines through their spot.
_LINES = [(math.cos(a), math.sin(a)) for a in (0.0, math.pi / 4, math.pi / 2, 3 * math.pi / 4)]


def leaves_a_way(p: MM, room: Rect, pieces: list[Piece]) -> bool:
    """Whether someone standing at `p` leaves a way past them: along every line through the
    spot, one side has room for the robot beside them (not in the middle of a passage)."""
    return all(max(_ray(p, d, room, pieces), _ray(p, (-d[0], -d[1]), room, pieces)) >= OPEN_SIDE
               for d in _LINES)


#: How far ahead of a room's stand pose the floor is kept open (the robot overlooks the room).
ROOM_STAGING_AHEAD = 1200
_STEP = {"east": (1, 0), "north": (0, 1), "west": (-1, 0), "south": (0, -1)}


def _room_stand(room: RoomPlan, pieces: list[Piece], zones: list[Rect],
                approach: DoorPlan | None = None) -> Pose | None:
    """The room's own stand pose ("go to the kitchen"): the free spot nearest the room's middle
    that looks into the room, at open floor where a person in the room stands (clear of the
    furniture, its stand poses and the doorways). A corridor with doors all along may have
    them stand by a door, but not by the one the robot comes in through (`approach`), and
    always beyond the stand pose as seen from that door."""
    r = room.rect
    taken = [pc.stand.point for pc in pieces]
    points = sorted(((float(x), float(y)) for x in range(r.x0 + 100, r.x1, 100)
                     for y in range(r.y0 + 100, r.y1, 100)), key=lambda p: (math.dist(p, r.center), p))
    points = [p for p in points if r.wall_distance(p) >= 550 and all(pc.rect.distance(p) >= 500 for pc in pieces)
              and all(math.dist(p, t) >= 500 for t in taken)]

    def open_ahead(p: MM, heading: str) -> int:
        dx, dy = _STEP[heading]
        run = 0
        while run < 3000:
            q = (p[0] + dx * (run + 100), p[1] + dy * (run + 100))
            if not r.contains(q, 300) or any(pc.rect.distance(q) < 300 for pc in pieces):
                break
            run += 100
        return run

    def person_fits(q: MM, doors: bool) -> bool:
        return (r.contains(q) and r.wall_distance(q) >= 400 and all(pc.rect.distance(q) >= 400 for pc in pieces)
                and all(math.dist(q, t) >= 650 for t in taken) and not (doors and any(z.contains(q) for z in zones))
                and (not doors or leaves_a_way(q, r, pieces)))

    def away_from_approach(p: MM, heading: str, q: MM) -> bool:
        if approach is None:
            return True
        dx, dy = _STEP[heading]
        door = door_zone(approach)
        return (p[0] - approach.center[0]) * dx + (p[1] - approach.center[1]) * dy > 0 and not door.contains(q)

    for doors in (True, False) if room.kind == "corridor" else (True,):
        for p in points:
            for heading in sorted(_STEP, key=lambda h: -open_ahead(p, h)):
                dx, dy = _STEP[heading]
                q = (p[0] + dx * ROOM_STAGING_AHEAD, p[1] + dy * ROOM_STAGING_AHEAD)
                if person_fits(q, doors) and away_from_approach(p, heading, q):
                    return Pose(p[0], p[1], HEADING[heading])
    return None


def _hall_stand(plan: FloorPlan, room: RoomPlan, pieces: list[Piece]) -> Pose | None:
    """A corridor's stand pose looking at one of its ends (the front door's first), so a
    person in the corridor stands in that end, short of every door but one in the end wall it
    faces (the front door): not across the way to the rooms. None when neither end has room."""
    r = room.rect
    along = 0 if r.width >= r.depth else 1
    lo, hi = (r.x0, r.x1) if along == 0 else (r.y0, r.y1)
    entrance = plan.entrance
    ends = [(lo, 1), (hi, -1)]
    if room.name in entrance.rooms and abs(entrance.center[along] - hi) < abs(entrance.center[along] - lo):
        ends.reverse()
    middle = (r.y0 + r.y1) / 2 if along == 0 else (r.x0 + r.x1) / 2
    for end, sign in ends:
        person = end + sign * 700
        stand = person + sign * ROOM_STAGING_AHEAD
        clear = all((door.center[along] - sign * door.width / 2 - person) * sign >= 600
                    for door in plan.doors_of(room.name) if door is not entrance)
        point = (float(stand), middle) if along == 0 else (middle, float(stand))
        spot = (float(person), middle) if along == 0 else (middle, float(person))
        if not clear or not r.contains(point, STAND_WALL_CLEARANCE) or any(
                pc.rect.distance(point) < 500 or pc.rect.distance(spot) < 400
                or math.dist(spot, pc.stand.point) < 650 or math.dist(point, pc.stand.point) < 500 for pc in pieces):
            continue
        heading = {(0, -1): "west", (0, 1): "east", (1, -1): "south", (1, 1): "north"}[(along, -sign)]
        return Pose(point[0], point[1], HEADING[heading])
    return None


def _way_in(plan: FloorPlan, room: RoomPlan) -> DoorPlan | None:
    """The door a robot coming from the living room (its waiting pose) enters a corridor by,
    on the fewest doors' way (None for other rooms)."""
    if room.kind != "corridor":
        return None
    last: dict[str, DoorPlan | None] = {"living_room": None}
    todo = ["living_room"]
    while todo:
        here = todo.pop(0)
        for door in plan.doors_of(here):
            there = door.rooms[1] if door.rooms[0] == here else door.rooms[0]
            if there != "outside" and there not in last:
                last[there] = door
                todo.append(there)
    return last.get(room.name) or plan.entrance


def furnish(rng: random.Random, plan: FloorPlan) -> Layout | None:
    """Furniture for every room (the required pieces of every room first, then extras by the
    room's size), and each room's stand pose; None when a required piece does not fit."""
    placers = {room.name: _Room(room, door_zones(plan, room), []) for room in plan.rooms}
    used: set[str] = set()
    for room in plan.rooms:
        for name in REQUIRED[room.kind]:
            if placers[room.name].place(rng, KINDS[name]) is None:
                return None
            used.add(name)
    for room in plan.rooms:
        options = [n for n in OPTIONAL[room.kind] if n not in used]
        rng.shuffle(options)
        area_m2 = room.rect.area / 1e6
        wanted = rng.randint(0, 1) if room.kind == "corridor" else rng.randint(1, 1 + int(area_m2 // 7))
        placed = 0
        for name in options:
            if placed >= wanted:
                break
            if name in used:
                continue
            if placers[room.name].place(rng, KINDS[name], tries=25) is not None:
                used.add(name)
                placed += 1
    stands: dict[str, Pose] = {}
    for room in plan.rooms:
        here = placers[room.name].pieces
        while True:
            stand = (_hall_stand(plan, room, here) if room.kind == "corridor" else None) \
                or _room_stand(room, here, placers[room.name].zones, _way_in(plan, room))
            extras = [p for p in here if p.name not in REQUIRED[room.kind]]
            if stand is not None or not extras:
                break
            here.remove(extras[-1])   # too cluttered for anyone to stand in: one piece less
        if stand is None:
            return None
        stands[room.name] = stand
    pieces = [p for room in plan.rooms for p in placers[room.name].pieces]
    return Layout(pieces, stands)




#: The trash bin keeps this far from every stand pose, from the floor each room's stand pose
#: overlooks and from the people's spots; its own stand pose keeps as far from the people as
#: the generator's other stand poses do.
BIN_CLEARANCE = 500
BIN_STAND_CLEARANCE = 650


def trash_bin_places(plan: FloorPlan, layout: Layout, people: list[MM]) -> Iterator[Piece]:
    """Where the home's trash bin may go, best first: against a wall of the kitchen (else of
    another room, `TRASH_BIN.rooms` in order), corners first, its stand pose in front of it,
    clear of the doorways, of the other furniture and its stand poses, of the floor each room's
    stand pose overlooks, and of the people's spots (`people`: every person's, the operator's
    and the waiting pose). No random draw: the bin is added to a home already drawn, which
    stays as it was."""
    rooms = sorted(plan.rooms, key=lambda r: TRASH_BIN.rooms.index(r.kind))
    for room in rooms:
        yield from _bin_places_in(plan, layout, room, people)


def _bin_places_in(plan: FloorPlan, layout: Layout, room: RoomPlan, people: list[MM]) -> Iterator[Piece]:
    r = room.rect
    here = layout.in_room(room.name)
    placer = _Room(room, door_zones(plan, room), [p.stand.point for p in here])
    placer.pieces = list(here)
    keep_clear = layout.stand_points() + layout.room_staging_spots()
    width, depth = TRASH_BIN.width[0], TRASH_BIN.depth[0]
    for gap, side in ((g, s) for g in STAND_GAPS for s in ("north", "west", "east", "south")):
        horizontal = side in ("south", "north")
        lo, hi = (r.x0, r.x1) if horizontal else (r.y0, r.y1)
        first, last = lo + WALL_GAP + width // 2, hi - WALL_GAP - width // 2
        spots = sorted(range(first, last + 1, 50), key=lambda a: (min(a - first, last - a), a))
        for along in spots:
            half = width // 2
            rect = {"south": Rect(along - half, r.y0 + WALL_GAP, along + half, r.y0 + WALL_GAP + depth),
                    "north": Rect(along - half, r.y1 - WALL_GAP - depth, along + half, r.y1 - WALL_GAP),
                    "west": Rect(r.x0 + WALL_GAP, along - half, r.x0 + WALL_GAP + depth, along + half),
                    "east": Rect(r.x1 - WALL_GAP - depth, along - half, r.x1 - WALL_GAP, along + half)}[side]
            cx, cy = rect.center
            inward = {"south": "north", "north": "south", "west": "east", "east": "west"}[side]
            dx, dy = _STEP[inward]
            stand = Pose(cx + dx * (depth // 2 + gap), cy + dy * (depth // 2 + gap), HEADING[side])
            if not placer.fits(rect, stand, False):
                continue
            if any(rect.distance(p) < BIN_CLEARANCE for p in keep_clear + people) \
                    or any(math.dist(stand.point, p) < BIN_STAND_CLEARANCE for p in people):
                continue
            yield Piece(TRASH_BIN, room.name, rect, TRASH_BIN.height[0], stand, not horizontal)
