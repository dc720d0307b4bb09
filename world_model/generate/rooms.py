"""The floor plan of a generated home: rectangular rooms in two bands (with a corridor between
them in the larger homes), the doors that join them, and the entrance from outside.

Lengths are whole millimetres (ints) throughout the generator, so the geometry is exact and
every figure is written as an exact decimal number of metres.
"""

from __future__ import annotations

import random
from collections.abc import Callable
from dataclasses import dataclass, replace

#: A point on the floor, in millimetres (floats where a centre falls on half a millimetre).
MM = tuple[float, float]

#: Room kinds the plan uses besides the corridor, in the order homes need them.
MAIN_KINDS = ("living_room", "kitchen", "bedroom")
EXTRA_KINDS = ("bathroom", "office", "dining_room")
MIN_ROOMS, MAX_ROOMS = 3, 7
#: Rooms with one door only: no way to another room leads through them.
LEAF_KINDS = ("bathroom",)
#: Door leaves (mm). The robot is 0.6 m across and plans with a margin, so no narrower.
INNER_DOOR_WIDTHS = (1000, 1000, 1100)
ENTRANCE_WIDTHS = (1100, 1200)
#: Wall kept on each side of a door, between it and the next corner (mm).
DOOR_CORNER_GAP = 400
#: How far outside the entrance the robot starts (mm).
START_DISTANCE = 1000


@dataclass(frozen=True)
class Rect:
    """An axis-aligned rectangle: x0 <= x1, y0 <= y1 (mm)."""

    x0: int
    y0: int
    x1: int
    y1: int

    @property
    def width(self) -> int:
        return self.x1 - self.x0

    @property
    def depth(self) -> int:
        return self.y1 - self.y0

    @property
    def area(self) -> int:
        return self.width * self.depth

    @property
    def center(self) -> MM:
        return ((self.x0 + self.x1) / 2, (self.y0 + self.y1) / 2)

    def outline(self) -> list[tuple[int, int]]:
        """The corners, counter-clockwise from the south-west one."""
        return [(self.x0, self.y0), (self.x1, self.y0), (self.x1, self.y1), (self.x0, self.y1)]

    def contains(self, p: MM, margin: float = 0.0) -> bool:
        return self.x0 + margin <= p[0] <= self.x1 - margin and self.y0 + margin <= p[1] <= self.y1 - margin

    def wall_distance(self, p: MM) -> float:
        """Distance from a point inside to the nearest side."""
        return min(p[0] - self.x0, self.x1 - p[0], p[1] - self.y0, self.y1 - p[1])

    def distance(self, p: MM) -> float:
        """Distance from a point to the rectangle's area (0 inside)."""
        dx = max(self.x0 - p[0], 0.0, p[0] - self.x1)
        dy = max(self.y0 - p[1], 0.0, p[1] - self.y1)
        return float((dx * dx + dy * dy) ** 0.5)

    def gap(self, other: Rect) -> float:
        """Distance between two rectangles (0 when they touch; negative when they overlap)."""
        dx = max(other.x0 - self.x1, self.x0 - other.x1)
        dy = max(other.y0 - self.y1, self.y0 - other.y1)
        if dx < 0 and dy < 0:
            return float(max(dx, dy))
        return float((max(dx, 0) ** 2 + max(dy, 0) ** 2) ** 0.5)


@dataclass(frozen=True)
class RoomPlan:
    """A room of the plan: its canonical name, its kind and its rectangle."""

    name: str
    kind: str
    rect: Rect


@dataclass(frozen=True)
class DoorPlan:
    """A door: the rooms it joins (the second may be "outside"), its centre on the wall, its
    width, and whether the wall it is in runs along x (`horizontal`)."""

    name: str
    rooms: tuple[str, str]
    center: tuple[int, int]
    width: int
    horizontal: bool
    entrance: bool = False
    opens_at: float | None = None


@dataclass(frozen=True)
class FloorPlan:
    """Rooms, doors (the entrance first) and the robot's start outside the entrance."""

    rooms: tuple[RoomPlan, ...]
    doors: tuple[DoorPlan, ...]
    start: tuple[int, int]
    #: Direction the robot faces at the start (into the home): "east", "north", "west", "south".
    start_facing: str

    def room(self, name: str) -> RoomPlan:
        return next(r for r in self.rooms if r.name == name)

    @property
    def entrance(self) -> DoorPlan:
        return next(d for d in self.doors if d.entrance)

    def doors_of(self, room: str) -> list[DoorPlan]:
        return [d for d in self.doors if room in d.rooms]


def _snap(value: float, step: int = 100) -> int:
    return int(round(value / step)) * step


def _split(rng: random.Random, total: int, parts: int, minimum: int) -> list[int] | None:
    """`total` cut into `parts` widths of at least `minimum`, multiples of 100 mm."""
    for _ in range(20):
        weights = [rng.uniform(0.7, 1.3) for _ in range(parts)]
        widths = [_snap(total * w / sum(weights)) for w in weights[:-1]]
        widths.append(total - sum(widths))
        if min(widths) >= minimum:
            return widths
    return None


def _shared_wall(a: Rect, b: Rect) -> tuple[bool, int, int, int] | None:
    """The wall two rooms share: (runs along x?, its fixed coordinate, from, to), or None."""
    if a.y1 == b.y0 or a.y0 == b.y1:
        lo, hi = max(a.x0, b.x0), min(a.x1, b.x1)
        if hi > lo:
            return True, a.y1 if a.y1 == b.y0 else a.y0, lo, hi
    if a.x1 == b.x0 or a.x0 == b.x1:
        lo, hi = max(a.y0, b.y0), min(a.y1, b.y1)
        if hi > lo:
            return False, a.x1 if a.x1 == b.x0 else a.x0, lo, hi
    return None


def _door_on(rng: random.Random, wall: tuple[bool, int, int, int], width: int, name: str,
             rooms: tuple[str, str]) -> DoorPlan | None:
    """A door somewhere along a shared wall, clear of its corners; None if it does not fit."""
    horizontal, fixed, lo, hi = wall
    first, last = lo + width // 2 + DOOR_CORNER_GAP, hi - width // 2 - DOOR_CORNER_GAP
    if last < first:
        return None
    along = _snap(rng.uniform(first, last), 50)
    along = min(max(along, first), last)
    center = (along, fixed) if horizontal else (fixed, along)
    return DoorPlan(name, rooms, center, width, horizontal)


def _bands(rng: random.Random, count: int) -> tuple[list[Rect], Rect | None] | None:
    """Room rectangles (corridor excluded) and the corridor, in the canonical orientation:
    a bottom band, the corridor (if any), a top band, and maybe a room at the east end
    spanning the whole depth."""
    corridor = count >= 5 or (count == 4 and rng.random() < 0.5)
    rooms = count - int(corridor)
    end_room = corridor and rooms >= 4 and rng.random() < 0.4
    in_bands = rooms - int(end_room)
    bottom = in_bands // 2 if rng.random() < 0.5 else (in_bands + 1) // 2
    top = in_bands - bottom
    per_band = max(bottom, top)
    total = _snap(rng.uniform(per_band * 3000, per_band * 4300))
    depth_bottom, depth_top = _snap(rng.uniform(2800, 4200)), _snap(rng.uniform(2800, 4200))
    corridor_width = _snap(rng.uniform(1500, 2000)) if corridor else 0
    widths_bottom = _split(rng, total, bottom, 2500)
    widths_top = _split(rng, total, top, 2500)
    if widths_bottom is None or widths_top is None:
        return None
    rects: list[Rect] = []
    x = 0
    for w in widths_bottom:
        rects.append(Rect(x, 0, x + w, depth_bottom))
        x += w
    y_top = depth_bottom + corridor_width
    x = 0
    for w in widths_top:
        rects.append(Rect(x, y_top, x + w, y_top + depth_top))
        x += w
    hall = Rect(0, depth_bottom, total, y_top) if corridor else None
    if end_room:
        rects.append(Rect(total, 0, total + _snap(rng.uniform(3200, 4500)), y_top + depth_top))
    return rects, hall


def _kinds(rng: random.Random, rects: list[Rect]) -> list[str]:
    """A kind for each room: the largest is the living room, the smallest a bathroom (when the
    home has one), the rest shuffled."""
    extra = rng.sample(EXTRA_KINDS, len(rects) - len(MAIN_KINDS))
    kinds: list[str | None] = [None] * len(rects)
    order = sorted(range(len(rects)), key=lambda i: (-rects[i].area, i))
    kinds[order[0]] = "living_room"
    left = ["kitchen", "bedroom"] + [k for k in extra if k != "bathroom"]
    if "bathroom" in extra:
        kinds[order[-1]] = "bathroom"
    rng.shuffle(left)
    for i in order:
        if kinds[i] is None:
            kinds[i] = left.pop()
    return [k for k in kinds if k is not None]


def _connect(rng: random.Random, rooms: list[RoomPlan], hub: str | None,
             living: str) -> list[DoorPlan] | None:
    """Doors so every room can be reached: from the corridor to each room along it, else a
    random spanning tree from the living room; plus now and then one more door between two
    neighbouring rooms (a kitchen with a door to the dining room)."""
    by_name = {r.name: r for r in rooms}
    doors: list[DoorPlan] = []
    joined: set[tuple[str, str]] = set()

    def add(a: str, b: str, name: str) -> bool:
        wall = _shared_wall(by_name[a].rect, by_name[b].rect)
        if wall is None:
            return False
        door = _door_on(rng, wall, rng.choice(INNER_DOOR_WIDTHS), name, (a, b))
        if door is None:
            return False
        doors.append(door)
        joined.add((a, b))
        joined.add((b, a))
        return True

    names = [r.name for r in rooms]
    if hub is not None:
        for name in names:
            if name != hub:
                add(hub, name, f"{name}_door")
    reached = {hub} if hub is not None else {living}
    reached |= {b for a, b in joined}
    kinds = {r.name: r.kind for r in rooms}
    while len(reached) < len(names):
        options = [(a, b) for a in names if a in reached for b in names if b not in reached
                   and _fits_door(by_name[a].rect, by_name[b].rect)]
        through = [(a, b) for a, b in options if kinds[a] not in LEAF_KINDS]
        options = through or options   # nobody walks through the bathroom to the kitchen
        if not options:
            return None
        a, b = rng.choice(options)
        add(a, b, f"{b}_door")
        reached.add(b)
    if rng.random() < 0.35:
        options = [(a, b) for i, a in enumerate(names) for b in names[i + 1:]
                   if hub not in (a, b) and (a, b) not in joined
                   and kinds[a] not in LEAF_KINDS and kinds[b] not in LEAF_KINDS
                   and _fits_door(by_name[a].rect, by_name[b].rect)]
        if options:
            a, b = rng.choice(options)
            add(a, b, f"{a}_{b}_door")
    return doors


def _fits_door(a: Rect, b: Rect) -> bool:
    wall = _shared_wall(a, b)
    return wall is not None and wall[3] - wall[2] >= max(INNER_DOOR_WIDTHS) + 2 * DOOR_CORNER_GAP


def _exterior_sides(rect: Rect, bounds: Rect) -> list[str]:
    sides = []
    if rect.y0 == bounds.y0:
        sides.append("south")
    if rect.y1 == bounds.y1:
        sides.append("north")
    if rect.x0 == bounds.x0:
        sides.append("west")
    if rect.x1 == bounds.x1:
        sides.append("east")
    return sides


def _entrance(rng: random.Random, room: RoomPlan, bounds: Rect) -> tuple[DoorPlan, tuple[int, int], str] | None:
    """The entrance on an outer wall of `room`, the robot's start outside it and the direction
    the robot faces there."""
    r = room.rect
    width = rng.choice(ENTRANCE_WIDTHS)
    sides = _exterior_sides(r, bounds)
    rng.shuffle(sides)
    for side in sides:
        horizontal = side in ("south", "north")
        lo, hi = (r.x0, r.x1) if horizontal else (r.y0, r.y1)
        fixed = {"south": r.y0, "north": r.y1, "west": r.x0, "east": r.x1}[side]
        if hi - lo < width + 2 * DOOR_CORNER_GAP:
            along = (lo + hi) // 2   # a corridor's end wall: the door in the middle
            if hi - lo < width + 300:
                continue
            door = DoorPlan("entrance", (room.name, "outside"), (along, fixed) if horizontal else (fixed, along),
                            width, horizontal)
        else:
            placed = _door_on(rng, (horizontal, fixed, lo, hi), width, "entrance", (room.name, "outside"))
            if placed is None:
                continue
            door = placed
        opens_at = float(rng.choice((1, 2, 3)))
        door = replace(door, entrance=True, opens_at=opens_at)
        cx, cy = door.center
        start, facing = {
            "south": ((cx, cy - START_DISTANCE), "north"), "north": ((cx, cy + START_DISTANCE), "south"),
            "west": ((cx - START_DISTANCE, cy), "east"), "east": ((cx + START_DISTANCE, cy), "west"),
        }[side]
        return door, start, facing
    return None


def _bounds(rects: list[Rect]) -> Rect:
    return Rect(min(r.x0 for r in rects), min(r.y0 for r in rects),
                max(r.x1 for r in rects), max(r.y1 for r in rects))


def _turn(rng: random.Random, rects: list[Rect]) -> Callable[[tuple[int, int]], tuple[int, int]]:
    """A random quarter turn and mirror of the plan, moved back to the origin."""
    quarter = rng.randrange(4)
    mirror = rng.random() < 0.5

    def raw(p: tuple[int, int]) -> tuple[int, int]:
        x, y = (-p[0], p[1]) if mirror else p
        for _ in range(quarter):
            x, y = -y, x
        return x, y

    corners = [raw(c) for r in rects for c in r.outline()]
    dx, dy = -min(c[0] for c in corners), -min(c[1] for c in corners)

    def turn(p: tuple[int, int]) -> tuple[int, int]:
        x, y = raw(p)
        return x + dx, y + dy
    return turn


def _turn_rect(turn: Callable[[tuple[int, int]], tuple[int, int]], r: Rect) -> Rect:
    (ax, ay), (bx, by) = turn((r.x0, r.y0)), turn((r.x1, r.y1))
    return Rect(min(ax, bx), min(ay, by), max(ax, bx), max(ay, by))


def plan_floor(rng: random.Random, count: int) -> FloorPlan | None:
    """A floor plan of `count` rooms (corridor included), or None when this draw does not
    work out (the caller draws again)."""
    if not MIN_ROOMS <= count <= MAX_ROOMS:
        raise ValueError(f"a home has {MIN_ROOMS} to {MAX_ROOMS} rooms, not {count}")
    drawn = _bands(rng, count)
    if drawn is None:
        return None
    rects, hall = drawn
    kinds = _kinds(rng, rects)
    rooms = [RoomPlan(kind, kind, rect) for kind, rect in zip(kinds, rects, strict=True)]
    hub: str | None = None
    if hall is not None:
        hub = "corridor" if rng.random() < 0.7 else "hall"
        rooms.insert(0, RoomPlan(hub, "corridor", hall))
    doors = _connect(rng, rooms, hub, "living_room")
    if doors is None:
        return None
    bounds = _bounds([r.rect for r in rooms])
    entrance = _entrance(rng, next(r for r in rooms if r.name == (hub or "living_room")), bounds)
    if entrance is None:
        return None
    door, start, facing = entrance
    turn = _turn(rng, [r.rect for r in rooms])
    turned_rooms = tuple(RoomPlan(r.name, r.kind, _turn_rect(turn, r.rect)) for r in rooms)
    turned_doors = []
    for d in [door] + doors:
        a, b = turn(d.center), turn((d.center[0] + (1 if d.horizontal else 0), d.center[1] + (0 if d.horizontal else 1)))
        turned_doors.append(replace(d, center=a, horizontal=a[1] == b[1]))
    toward = {"east": (1, 0), "north": (0, 1), "west": (-1, 0), "south": (0, -1)}[facing]
    s0, s1 = turn(start), turn((start[0] + toward[0], start[1] + toward[1]))
    facing_now = {(1, 0): "east", (0, 1): "north", (-1, 0): "west", (0, -1): "south"}[
        (s1[0] - s0[0], s1[1] - s0[1])]
    return FloorPlan(turned_rooms, tuple(turned_doors), s0, facing_now)
