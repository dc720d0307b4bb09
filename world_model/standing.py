"""Where a person plausibly stands at a piece of furniture or in a room, as a referee staging
a GPSR test would put them: the spots a staging chooses from and a people search must cover.

The rule, on the arena map alone (no simulator, no ROS):

- at a piece (a `Location`): on free floor of its room beside or in front of it, no other
  piece clearly nearer (by `NEARER_SLACK`), the person's centre `MIN_FROM_EDGE` to
  `MAX_FROM_EDGE` from its footprint's edge; in a room: on its free floor, `MIN_FROM_EDGE`
  off every piece;
- never inside a footprint, `WALL_CLEARANCE` off the walls, their body out of every door's
  opening (`DOOR_SIDE` beyond the jambs, `DOOR_DEPTH` deep on either side), `PEOPLE_GAP` off the
  people of the scene, and far enough from every stand pose that the robot still stops there;
- facing the room: away from the piece (in a room: towards its middle), turned no more than
  needed (at most `MAX_TURN`) to have `OPEN_AHEAD` of free floor ahead (no wall, piece or
  person of the scene), so never behind the piece against a wall;
- never on the only way between places: with the person there, the robot (the arena's radius
  plus `ROBOT_MARGIN`, on the occupancy grid of `world_model.generate.reach`) still reaches its
  start, the waiting pose and every stand pose of the rooms and the furniture, and can come
  within `PERSON_REACH` of the person. Spots where the robot can pass the person close by come
  first; only where fewer than `MIN_SPOTS` of those exist do spots that leave a detour count,
  and only where none at all fits may a person crowd another piece's or a room's stand pose
  (never the place's own, the waiting pose or the start): the robot then stops short of it.
  A piece boxed in so that nothing fits beside it has spots of its room's rule (below, the
  robot seeing them from anywhere) within `FALLBACK_FROM_EDGE` of it instead;
- where the robot can see their face: from a free pose it can drive to in the room, a few
  metres in front of them (`watch_poses`); in a room, preferably where the robot arriving at
  the room's stand pose and looking round sees them (those alone when there are
  `MIN_SPOTS` of them).

Candidates come from the geometry and the free floor, never from offsets of the stand pose:
rings round the piece's footprint (beside each side, arcs round its corners) at `RINGS` from
its edge, or a grid over the room's floor. Results are kept per (arena, place): the occupancy
work is the expensive part.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable, Iterator
from dataclasses import dataclass, field

from world_model import camera, geometry
from world_model.arena import Arena, Location, Pose2D, Room
from world_model.floorplan import WALL_HALF_THICKNESS, OccupancyGrid, wall_segments
from world_model.generate.reach import (
    GRID_SLACK,
    PERSON_RADIUS,
    PERSON_REACH,
    PLAN_MARGIN,
    obstacles_in_scene,
    occupancy_grid,
    open_doorways,
    places,
    shuts_a_way,
    with_person,
)
from world_model.geometry import Point
from world_model.memo import per_arena

#: A person's centre keeps this far from the edge of the piece they stand at (their radius and
#: a hand's breadth: a referee does not press them against it), and at most this far.
MIN_FROM_EDGE = PERSON_RADIUS + 0.1
MAX_FROM_EDGE = 1.5
#: Where nothing fits at a piece (boxed in by walls, furniture and the ways to other places),
#: the spots of its room this near its edge stand in.
FALLBACK_FROM_EDGE = 2.5
#: Distances from the piece's edge the candidate rings run at, and their spacing along a ring.
RINGS = (0.45, 0.65, 0.85, 1.05, 1.25, 1.45)
RING_STEP = 0.2
#: Spacing of the candidate grid over a room's floor.
ROOM_STEP = 0.25
#: A person's centre keeps this far from a wall's centre line (radius, half the wall, a gap)...
WALL_CLEARANCE = PERSON_RADIUS + WALL_HALF_THICKNESS + 0.05
#: ... and at least their radius and a little from any other piece of furniture.
OTHER_FURNITURE_CLEARANCE = PERSON_RADIUS + 0.05
#: Another piece may be this much nearer than the one a person stands at (a bedside by a bed).
NEARER_SLACK = 0.25
#: A door's opening, which a person's body keeps out of: this far beyond each jamb along the
#: wall, and (their centre) this deep on both sides.
DOOR_SIDE, DOOR_DEPTH = 0.1, 0.6
#: Free floor ahead of a person (the room they face), and how far their heading may turn
#: from "away from the piece" (in a room: from "towards its middle") to find it.
OPEN_AHEAD = 1.5
MAX_TURN = math.radians(75.0)
MAX_TURN_IN_ROOM = math.radians(90.0)
TURN_STEP = math.radians(15.0)
#: Where the robot may see a person's face from (`watch_poses`): this far in front of them
#: (beyond the image's top edge close up, within face range far off) and this far off their
#: heading either way.
WATCH_DISTANCES = (1.4, 1.9, 2.5, 3.2, 4.0)
WATCH_ANGLES = tuple(math.radians(a) for a in (0, 20, -20, 40, -40, 60, -60))
#: Clearance over its radius the robot keeps from walls and furniture where it stands to look.
ROBOT_FREE = 0.05
#: Gap kept between two people (their bodies and a little).
PEOPLE_GAP = 2 * PERSON_RADIUS + 0.1
#: Clearance the robot keeps over its radius on this rule's grid: the arena check's
#: (`reach.PLAN_MARGIN`: the simulator's planning margin and half a cell for where its grid
#: points fall), so a way this rule keeps open is one the simulator's planner finds; through
#: a door along its axis with the simulator's own margin (`DOOR_MARGIN`, `open_doorways`).
ROBOT_MARGIN = PLAN_MARGIN
DOOR_MARGIN = PLAN_MARGIN - GRID_SLACK
#: How near a stand pose a person crowds (allowed only where nothing else fits) the robot
#: must still stop.
STOP_SHORT = 0.6
#: Gap over the robot's and the person's bodies kept between a person and the grid cell of any
#: place the robot stops at, so that cell stays free.
STAND_POSE_GAP = 0.02
#: How far round a person (beyond their disc) the robot's way past them may go.
PASS_WINDOW = 1.0
#: Spots kept at least this far apart (neighbouring candidates say the same).
SPOT_SPACING = 0.35
#: Below this many spots that leave a way past the person close by, spots that leave only a
#: detour (round by another door) count too.
MIN_SPOTS = 3

Box = tuple[float, float, float, float]


# ---------------------------------------------------------------------------- the map


@dataclass(frozen=True)
class _Piece:
    name: str
    footprint: tuple[Point, ...]
    box: Box


@dataclass(frozen=True)
class _DoorZone:
    center: Point
    along: Point
    across: Point
    half: float


@dataclass(frozen=True)
class _Map:
    """What the rule measures against, worked out once per arena."""

    walls: tuple[tuple[Point, Point, Box], ...]
    #: each room's outline, doorways closed: where the room a person faces ends
    outlines: dict[str, tuple[tuple[Point, Point, Box], ...]]
    pieces: tuple[_Piece, ...]
    doors: tuple[_DoorZone, ...]
    people: tuple[Point, ...]


def _box_of(points: Iterable[Point]) -> Box:
    pts = list(points)
    return (min(p[0] for p in pts), min(p[1] for p in pts), max(p[0] for p in pts), max(p[1] for p in pts))


def _box_distance(box: Box, p: Point) -> float:
    """A lower bound of the distance from ``p`` to what ``box`` bounds."""
    dx = max(box[0] - p[0], 0.0, p[0] - box[2])
    dy = max(box[1] - p[1], 0.0, p[1] - box[3])
    return math.hypot(dx, dy)


def _map(arena: Arena) -> _Map:
    def build() -> _Map:
        walls = tuple((w.start, w.end, _box_of((w.start, w.end))) for w in wall_segments(arena))
        pieces = tuple(_Piece(loc.name, loc.footprint, _box_of(loc.footprint)) for loc in arena.locations.values())
        doors = []
        for door in arena.doors.values():
            along = _wall_direction(arena, door.center, door.rooms)
            doors.append(_DoorZone(door.center, along, (-along[1], along[0]), door.width / 2 + DOOR_SIDE + PERSON_RADIUS))
        people = tuple(p.point for p in obstacles_in_scene(arena))
        outlines = {name: tuple((o[i], o[(i + 1) % len(o)], _box_of((o[i], o[(i + 1) % len(o)])))
                                for i in range(len(o)))
                    for name, o in ((r.name, r.outline) for r in arena.rooms.values())}
        return _Map(walls, outlines, pieces, tuple(doors), people)
    return per_arena(arena, "standing.map", build)


def _wall_direction(arena: Arena, point: Point, rooms: Iterable[str]) -> Point:
    """The direction (a unit vector) of the room wall nearest ``point``."""
    best = (math.inf, (1.0, 0.0))
    for name in rooms:
        room = arena.rooms.get(name)
        if room is None:
            continue
        outline = room.outline
        for i in range(len(outline)):
            a, b = outline[i], outline[(i + 1) % len(outline)]
            length = math.dist(a, b)
            if length > 1e-9 and (d := geometry.segment_distance(point, a, b)) < best[0]:
                best = (d, ((b[0] - a[0]) / length, (b[1] - a[1]) / length))
    return best[1]


def in_door_opening(arena: Arena, point: Point) -> bool:
    """Whether ``point`` lies in a door's opening (a person there stands in everyone's way)."""
    for zone in _map(arena).doors:
        dx, dy = point[0] - zone.center[0], point[1] - zone.center[1]
        if abs(dx * zone.along[0] + dy * zone.along[1]) <= zone.half \
                and abs(dx * zone.across[0] + dy * zone.across[1]) <= DOOR_DEPTH:
            return True
    return False


def _open_run(arena: Arena, start: Point, heading: float, limit: float, room: str) -> float:
    """How far (up to ``limit``) free floor of ``room`` runs from ``start`` along ``heading``:
    the distance to the first wall, doorway, piece of furniture or person of the scene on the
    way (a person does not stand facing someone's back, and would hide their face)."""
    m = _map(arena)
    end = (start[0] + limit * math.cos(heading), start[1] + limit * math.sin(heading))
    ray = _box_of((start, end))
    t = 1.0
    for a, b, box in m.outlines[room]:
        if _boxes_meet(ray, box):
            t = min(t, _crossing(start, end, a, b))
    for piece in m.pieces:
        if _boxes_meet(ray, piece.box):
            fp = piece.footprint
            for i in range(len(fp)):
                t = min(t, _crossing(start, end, fp[i], fp[(i + 1) % len(fp)]))
    ux, uy = math.cos(heading), math.sin(heading)
    for px, py in m.people:
        along = (px - start[0]) * ux + (py - start[1]) * uy
        off = abs((px - start[0]) * uy - (py - start[1]) * ux)
        if 0.0 < along < limit + PERSON_RADIUS and off < PERSON_RADIUS:
            t = min(t, max(0.0, along - math.sqrt(PERSON_RADIUS ** 2 - off ** 2)) / limit)
    return t * limit


def _boxes_meet(a: Box, b: Box) -> bool:
    return a[0] <= b[2] and b[0] <= a[2] and a[1] <= b[3] and b[1] <= a[3]


def _crossing(p: Point, q: Point, a: Point, b: Point) -> float:
    """Where (t in [0, 1] along p-q) the segment p-q crosses a-b; 1 when it does not."""
    rx, ry = q[0] - p[0], q[1] - p[1]
    sx, sy = b[0] - a[0], b[1] - a[1]
    den = rx * sy - ry * sx
    if abs(den) < 1e-12:
        return 1.0
    t = ((a[0] - p[0]) * sy - (a[1] - p[1]) * sx) / den
    u = ((a[0] - p[0]) * ry - (a[1] - p[1]) * rx) / den
    return t if 0.0 <= t <= 1.0 and 0.0 <= u <= 1.0 else 1.0


def _wrap(angle: float) -> float:
    return math.atan2(math.sin(angle), math.cos(angle))


def _facing(arena: Arena, room: str, spot: Point, towards: float, max_turn: float,
            seen: Callable[[Pose2D], bool]) -> Pose2D | None:
    """The pose of a person at ``spot``: heading ``towards`` or the least turn from it (left
    first) with `OPEN_AHEAD` of the room's free floor ahead and ``seen`` true (the robot can
    see their face); None when no heading within ``max_turn`` has both."""
    for k in range(int(round(max_turn / TURN_STEP)) + 1):
        for sign in (1,) if k == 0 else (1, -1):
            heading = towards + sign * k * TURN_STEP
            if _open_run(arena, spot, heading, OPEN_AHEAD, room) < OPEN_AHEAD - 1e-9:
                continue
            pose = _pose(spot, _wrap(heading))
            if seen(pose):
                return pose
    return None


def _robot_fits(arena: Arena, room: Room, point: Point) -> bool:
    """Whether the robot can stand at ``point``: `ROBOT_FREE` over its radius off the room's
    walls and every piece (the executor's test of a free spot)."""
    clear = arena.robot_radius + ROBOT_FREE
    if geometry.distance_to_outline(room.outline, point) < clear:
        return False
    return all(_box_distance(p.box, point) >= clear or geometry.distance_to_polygon(p.footprint, point) >= clear
               for p in _map(arena).pieces)


def _watchable(arena: Arena, room: str) -> Callable[[Pose2D], bool]:
    """Whether the robot can see the face of a person at a pose from somewhere in ``room``."""
    return lambda pose: next(iter(watch_poses(arena, room, pose)), None) is not None


def watch_poses(arena: Arena, room: str, person: Pose2D,
                face_height: float = camera.FACE_HEIGHT["standing"]) -> Iterator[Pose2D]:
    """Robot poses in ``room``, free and reachable for it, from which it sees the face of a person
    at ``person`` with its head ahead: `WATCH_DISTANCES` in front of them, within
    `WATCH_ANGLES` of their heading (nearest their heading first), facing them."""
    where = arena.rooms[room]
    for angle in WATCH_ANGLES:
        for distance in WATCH_DISTANCES:
            a = person.yaw + angle
            point = (person.x + distance * math.cos(a), person.y + distance * math.sin(a))
            if not where.contains(point) or not robot_can_reach(arena, point) or not _robot_fits(arena, where, point):
                continue
            pose = Pose2D(point[0], point[1], math.atan2(person.y - point[1], person.x - point[0]))
            if camera.sees_face(arena, camera.View(pose), person, face_height):
                yield pose


# ---------------------------------------------------------------------------- the ways


@dataclass
class _Reach:
    """The arena's occupancy for the robot with nobody staged: the grid, the cells reachable
    from the start, the places that must stay reachable, and the whole-grid checks made."""

    grid: OccupancyGrid
    reached: set[tuple[int, int]]
    start: Point
    targets: list[Point]
    body: float
    cuts: dict[tuple[tuple[int, int], frozenset[Point]], bool] = field(default_factory=dict)


def _reach(arena: Arena) -> _Reach:
    def build() -> _Reach:
        clearance = arena.robot_radius + ROBOT_MARGIN
        grid = occupancy_grid(arena, clearance=clearance, people=obstacles_in_scene(arena))
        # a door is passed along its axis, as the simulator's planner passes it (not on cells)
        grid = open_doorways(arena, grid, DOOR_MARGIN)
        start = arena.robot_start.point
        reached = grid.reachable_from(start)
        targets = [start] + [p.point for p in places(arena).values()]
        # places the robot cannot reach even with nobody staged are no one's fault
        return _Reach(grid, reached, start, [t for t in targets if grid.cell_of(t) in reached],
                      clearance + PERSON_RADIUS)
    return per_arena(arena, "standing.reach", build)


def robot_can_reach(arena: Arena, point: Point) -> bool:
    """Whether the robot can drive to ``point`` with nobody staged (this rule's grid)."""
    r = _reach(arena)
    return r.grid.cell_of(point) in r.reached


def keeps_ways_open(arena: Arena, spot: Point, detours: bool = True, spare: frozenset[Point] = frozenset()) -> bool:
    """Whether a person at ``spot`` leaves every place reachable for the robot and lets it
    come within `PERSON_REACH` of them; a place in ``spare`` may be crowded by them if the
    robot can still stop within `STOP_SHORT` of it. With ``detours`` false the robot must
    also get past them close by (within `PASS_WINDOW`): they cut no floor in two."""
    r = _reach(arena)
    grid = r.grid
    crowded = [t for t in r.targets if math.dist(spot, _centre(grid, grid.cell_of(t))) < r.body + STAND_POSE_GAP]
    if any(t not in spare for t in crowded):
        return False  # the robot could not stop at that place beside them
    ci, cj = grid.cell_of(spot)
    span = int(math.ceil((PERSON_REACH + r.body) / grid.resolution))
    near = [c for c in ((ci + di, cj + dj) for di in range(-span, span + 1) for dj in range(-span, span + 1))
            if c in r.reached and math.dist(_centre(grid, c), spot) >= r.body]
    if not any(math.dist(_centre(grid, c), spot) <= PERSON_REACH for c in near):
        return False  # the robot could not come up to them

    def stops_short(cells: Iterable[tuple[int, int]]) -> bool:
        free = list(cells)
        return all(any(math.dist(_centre(grid, c), t) <= STOP_SHORT for c in free) for t in crowded)
    # a way round them within a cell and a half, or within `PASS_WINDOW`, is a way
    if not shuts_a_way(grid, r.reached, spot, r.body, window=1.5 * grid.resolution) \
            or not shuts_a_way(grid, r.reached, spot, r.body, window=PASS_WINDOW):
        return stops_short(near)
    if not detours:
        return False
    key = ((ci, cj), spare)
    if key not in r.cuts:
        still = with_person(grid, spot, r.body).reachable_from(r.start)
        r.cuts[key] = any(grid.cell_of(t) not in still for t in r.targets if t not in crowded) \
            or not stops_short(c for c in near if c in still)
    return not r.cuts[key]


def _centre(grid: OccupancyGrid, cell: tuple[int, int]) -> Point:
    return (grid.origin[0] + (cell[0] + 0.5) * grid.resolution, grid.origin[1] + (cell[1] + 0.5) * grid.resolution)


# ---------------------------------------------------------------------------- the spots


def _clear_of_things(arena: Arena, room: Room, point: Point, own: Location | None) -> bool:
    """The cheap tests of the rule: in the room and off its walls; off the furniture (at a
    piece: that piece the nearest, within reach of it); out of doorways; off the people."""
    if not room.contains(point) or geometry.distance_to_outline(room.outline, point) < WALL_CLEARANCE:
        return False
    m = _map(arena)
    own_gap = math.inf
    if own is not None:
        own_gap = geometry.distance_to_polygon(own.footprint, point)
        if not MIN_FROM_EDGE - 1e-9 <= own_gap <= MAX_FROM_EDGE + 1e-9:
            return False
    # at a piece, no other clearly nearer (else they stand at that one); in a room, off them all
    limit = MIN_FROM_EDGE if own is None else max(OTHER_FURNITURE_CLEARANCE, own_gap - NEARER_SLACK)
    for piece in m.pieces:
        if own is not None and piece.name == own.name or _box_distance(piece.box, point) >= limit:
            continue
        if geometry.distance_to_polygon(piece.footprint, point) < limit:
            return False
    if in_door_opening(arena, point):
        return False
    return all(math.dist(point, p) >= PEOPLE_GAP for p in m.people)


def around(loc: Location, distance: float, step: float = RING_STEP) -> list[tuple[Point, Point]]:
    """Points ``distance`` off the footprint's edge all round it, about ``step`` apart (beside
    each side, then on the arc round the corner after it), each with the nearest point of
    the footprint."""
    corners = loc.footprint
    out: list[tuple[Point, Point]] = []
    n = len(corners)
    for i in range(n):
        a, b = corners[i], corners[(i + 1) % n]
        length = math.dist(a, b)
        ux, uy = (b[0] - a[0]) / length, (b[1] - a[1]) / length
        nx, ny = uy, -ux  # outward: the corners run counter-clockwise
        count = max(1, round(length / step))
        for k in range(count):
            t = (k + 0.5) * length / count
            base = (a[0] + ux * t, a[1] + uy * t)
            out.append(((base[0] + distance * nx, base[1] + distance * ny), base))
        # the arc round the corner b, from this side's outward normal to the next side's
        c = corners[(i + 2) % n]
        start = math.atan2(ny, nx)
        turn = _wrap(math.atan2(-(c[0] - b[0]), c[1] - b[1]) - start)
        arcs = max(1, round(abs(turn) * distance / step))
        for k in range(arcs):
            angle = start + turn * (k + 0.5) / arcs
            out.append(((b[0] + distance * math.cos(angle), b[1] + distance * math.sin(angle)), b))
    return out


def _pose(point: Point, heading: float) -> Pose2D:
    return Pose2D(round(point[0], 4), round(point[1], 4), round(heading, 4))


def _keep_open(arena: Arena, groups: Iterable[Callable[[], list[Pose2D]]],
               crowdable: frozenset[Point]) -> tuple[Pose2D, ...]:
    """The candidates that block no way, each `SPOT_SPACING` from those taken before it: of
    the groups in turn (the next is made only while fewer than `MIN_SPOTS` are taken), those
    that let the robot pass the person close by; then, still with too few, those that leave
    a detour too (after them); and with none at all, those that only crowd the stand poses
    in ``crowdable`` (the robot stops short of those)."""
    out: list[Pose2D] = []
    made: list[list[Pose2D]] = []

    def pick(candidates: list[Pose2D], detours: bool, spare: frozenset[Point] = frozenset()) -> None:
        for p in candidates:
            if all(math.dist(p.point, q.point) >= SPOT_SPACING for q in out) \
                    and keeps_ways_open(arena, p.point, detours=detours, spare=spare):
                out.append(p)
    for group in groups:
        made.append(group())
        pick(made[-1], detours=False)
        if len(out) >= MIN_SPOTS:
            return tuple(out)
    for candidates in made:
        pick(candidates, detours=True)
    if not out:
        for candidates in made:
            pick(candidates, detours=True, spare=crowdable)
    return tuple(out)


def _crowdable(arena: Arena) -> frozenset[Point]:
    """The stand poses a person may crowd where nothing else fits: every piece's and room's
    (the caller takes out the place's own); never the waiting pose or the start."""
    return frozenset([loc.stand_pose.point for loc in arena.locations.values()]
                     + [room.stand_pose.point for room in arena.rooms.values()]) \
        - {arena.waiting_pose.point, arena.robot_start.point}


def _location_spots(arena: Arena, loc: Location) -> tuple[Pose2D, ...]:
    room = arena.rooms[loc.room]
    stand = loc.stand_pose
    front = math.atan2(stand.y - loc.center[1], stand.x - loc.center[0])
    seen = _watchable(arena, loc.room)
    ranked: list[tuple[tuple[int, float, float, float], Pose2D]] = []
    for ring, distance in enumerate(RINGS):
        for point, nearest in around(loc, distance):
            if not _clear_of_things(arena, room, point, loc):
                continue
            pose = _facing(arena, loc.room, point, math.atan2(point[1] - nearest[1], point[0] - nearest[0]), MAX_TURN,
                           seen)
            if pose is None:
                continue
            # nearer rings first, and on a ring the front (the side the robot works from) first
            bearing = math.atan2(point[1] - loc.center[1], point[0] - loc.center[0])
            key = (ring, round(geometry.angle_difference(bearing, front), 6), round(point[0], 6), round(point[1], 6))
            ranked.append((key, pose))
    return _keep_open(arena, [lambda: [p for _, p in sorted(ranked, key=lambda r: r[0])]],
                      _crowdable(arena) - {loc.stand_pose.point})


def _boxed_in_spots(arena: Arena, loc: Location) -> tuple[Pose2D, ...]:
    """Free floor of the room near a piece nothing fits beside (the room's rule, wherever the
    robot sees them), nearest first."""
    near = [(round(geometry.distance_to_polygon(loc.footprint, p.point), 6), p)
            for p in spots_at(arena, loc.room) + _room_spots(arena, arena.rooms[loc.room], anywhere=True)]
    return tuple(dict.fromkeys(p for d, p in sorted(near, key=lambda n: n[0]) if d <= FALLBACK_FROM_EDGE))


def _room_spots(arena: Arena, room: Room, anywhere: bool = False) -> tuple[Pose2D, ...]:
    """The room rule's spots; with ``anywhere``, wherever the robot can see them (not only
    from the room's stand pose)."""
    x0, y0, x1, y1 = _box_of(room.outline)
    middle = geometry.centroid(room.outline)
    stand = room.stand_pose
    candidates: list[tuple[tuple[float, float, float], Point, float]] = []
    for i in range(int((x1 - x0) / ROOM_STEP)):
        for j in range(int((y1 - y0) / ROOM_STEP)):
            point = (x0 + (i + 0.5) * ROOM_STEP, y0 + (j + 0.5) * ROOM_STEP)
            if _clear_of_things(arena, room, point, None):
                target = middle if math.dist(point, middle) > 0.3 else stand.point
                key = (round(math.dist(point, stand.point), 6), round(point[0], 6), round(point[1], 6))
                candidates.append((key, point, math.atan2(target[1] - point[1], target[0] - point[0])))
    candidates.sort(key=lambda c: c[0])

    def facing(seen: Callable[[Pose2D], bool]) -> list[Pose2D]:
        poses = (_facing(arena, room.name, point, towards, MAX_TURN_IN_ROOM, seen) for _, point, towards in candidates)
        return [p for p in poses if p is not None]
    # where the robot arriving at the room's stand pose and looking round sees them; only
    # where too few such spots exist, anywhere it can see them from
    in_view = [lambda: facing(lambda pose: camera.looking_round_sees_face(arena, stand, pose))]
    return _keep_open(arena, [*([] if anywhere else in_view), lambda: facing(_watchable(arena, room.name))],
                      _crowdable(arena) - {stand.point})


def spots_at(arena: Arena, place: str) -> tuple[Pose2D, ...]:
    """Where a person staged at ``place`` (a location or a room, any spelling) plausibly
    stands, most plausible first, each heading the way they face (see the module's rule);
    empty for another kind of name, or where nothing fits."""
    name = arena.resolve(place) or place
    if name in arena.locations:
        loc = arena.locations[name]
        if boxed_in(arena, name):
            return per_arena(arena, ("standing.boxed_in_spots", name), lambda: _boxed_in_spots(arena, loc))
        return per_arena(arena, ("standing.spots", name), lambda: _location_spots(arena, loc))
    if name in arena.rooms:
        room = arena.rooms[name]
        return per_arena(arena, ("standing.spots", name), lambda: _room_spots(arena, room))
    return ()


def boxed_in(arena: Arena, place: str) -> bool:
    """Whether nothing fits beside a piece (so `spots_at` gives its room's spots near it)."""
    name = arena.resolve(place) or place
    loc = arena.locations.get(name)
    return loc is not None and not per_arena(arena, ("standing.spots", name), lambda: _location_spots(arena, loc))
