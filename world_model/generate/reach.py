"""Whether a robot can drive an arena, generated or written by hand (the reach check of
`ARENA_FORMAT.md`): every stand pose, room pose and the waiting pose reachable from the start
through the doors on an occupancy grid (`world_model.floorplan`), with the present people and
the operator standing in the way; nothing inside reachable with the entrance closed; with a
margin over the robot's radius like the simulator's planner keeps.

`occupancy_grid` builds the same `floorplan.OccupancyGrid` as `OccupancyGrid.from_arena` (the
same cells, the same blocking rule, cell by cell), visiting only the cells near each obstacle,
so a candidate layout is checked in a fraction of a second. The way through a door is checked
on the plan instead (`_doorways`): whether a door's opening has a cell centre far enough from
both jambs depends on where the grid lines fall, whether the robot fits through does not. The
simulator's planner measures its door cells on the axis too (`sim_bridge.planner`), so the
door check keeps the simulator's own margin, without what the grid adds for its cells.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable
from dataclasses import dataclass, field

from world_model import geometry
from world_model.arena import Arena, Door, Pose2D
from world_model.floorplan import WALL_HALF_THICKNESS, OccupancyGrid, wall_segments
from world_model.geometry import Point

#: Clearance over the robot's radius the reach check asks for: the simulator plans with 0.03 m,
#: on a grid whose points lie half a cell off these cells' centres, so a passage a little wider
#: is needed.
PLAN_MARGIN = 0.08
#: What `PLAN_MARGIN` adds to the simulator's 0.03 m for where its grid points fall (half a
#: cell). Along a door's axis both checks measure at the axis points themselves, so the way
#: through a door is checked with the margin less this: the simulator's own.
GRID_SLACK = 0.05
#: A person's radius in the arena checks (the validator's).
PERSON_RADIUS = 0.25
#: How near (m) the robot must get to a person's standing spot to meet them there.
PERSON_REACH = 1.0
#: How far (m) past a door's wall band the check of the way through it looks for open floor.
DOORWAY_REACH = 1.0


def occupancy_grid(arena: Arena, resolution: float = 0.1, clearance: float | None = None,
                   people: Iterable[Pose2D] = (), person_radius: float = 0.25,
                   closed_doors: Iterable[str] = (), margin: float = 1.5) -> OccupancyGrid:
    """`OccupancyGrid.from_arena` with the same arguments and the same result, faster."""
    radius = arena.robot_radius if clearance is None else clearance
    xs = [p[0] for r in arena.rooms.values() for p in r.outline]
    ys = [p[1] for r in arena.rooms.values() for p in r.outline]
    origin = (min(xs) - margin, min(ys) - margin)
    width = int(math.ceil((max(xs) - min(xs) + 2 * margin) / resolution))
    height = int(math.ceil((max(ys) - min(ys) + 2 * margin) / resolution))
    blocked = [[False] * width for _ in range(height)]

    def mark(xmin: float, ymin: float, xmax: float, ymax: float, hit: Callable[[Point], bool]) -> None:
        i0 = max(0, int(math.floor((xmin - origin[0]) / resolution - 0.5)) - 1)
        i1 = min(width - 1, int(math.ceil((xmax - origin[0]) / resolution - 0.5)) + 1)
        j0 = max(0, int(math.floor((ymin - origin[1]) / resolution - 0.5)) - 1)
        j1 = min(height - 1, int(math.ceil((ymax - origin[1]) / resolution - 0.5)) + 1)
        for j in range(j0, j1 + 1):
            y = origin[1] + (j + 0.5) * resolution
            row = blocked[j]
            for i in range(i0, i1 + 1):
                if not row[i] and hit((origin[0] + (i + 0.5) * resolution, y)):
                    row[i] = True

    reach = radius + WALL_HALF_THICKNESS
    for w in wall_segments(arena, closed_doors):
        mark(min(w.start[0], w.end[0]) - reach, min(w.start[1], w.end[1]) - reach,
             max(w.start[0], w.end[0]) + reach, max(w.start[1], w.end[1]) + reach,
             _near_segment(w.start, w.end, reach))
    for loc in arena.locations.values():
        f = loc.footprint
        mark(min(c[0] for c in f) - radius, min(c[1] for c in f) - radius,
             max(c[0] for c in f) + radius, max(c[1] for c in f) + radius, _near_polygon(f, radius))
    body = radius + person_radius
    for person in people:
        bx, by = person.point
        mark(bx - body, by - body, bx + body, by + body, _near_point(person.point, body))
    return OccupancyGrid(origin, resolution, width, height, blocked)


# from_arena's blocking rule, one obstacle at a time (the same expressions, so the same cells)
def _near_segment(a: Point, b: Point, reach: float) -> Callable[[Point], bool]:
    return lambda p: geometry.segment_distance(p, a, b) < reach


def _near_polygon(polygon: tuple[Point, ...], radius: float) -> Callable[[Point], bool]:
    return lambda p: geometry.distance_to_polygon(polygon, p) < radius


def _near_point(c: Point, radius: float) -> Callable[[Point], bool]:
    return lambda p: math.hypot(p[0] - c[0], p[1] - c[1]) < radius


def places(arena: Arena) -> dict[str, Pose2D]:
    """Every place the robot is sent to: furniture and room stand poses, the waiting pose."""
    out = {f"the stand pose of location '{n}'": loc.stand_pose for n, loc in arena.locations.items()}
    out.update({f"the stand pose of room '{n}'": room.stand_pose for n, room in arena.rooms.items()})
    out["the waiting pose"] = arena.waiting_pose
    return out


def obstacles_in_scene(arena: Arena) -> list[Pose2D]:
    """Who stands in the robot's way: the present people and the operator."""
    return [p.pose for p in arena.people.values() if p.present] + [arena.operator_pose]


def _components(cells: set[tuple[int, int]]) -> dict[tuple[int, int], int]:
    """Each cell's 8-connected component (numbered in no particular order)."""
    label: dict[tuple[int, int], int] = {}
    for first in sorted(cells):
        if first in label:
            continue
        mark = len(label)
        label[first] = mark
        todo = [first]
        while todo:
            i, j = todo.pop()
            for di in (-1, 0, 1):
                for dj in (-1, 0, 1):
                    n = (i + di, j + dj)
                    if n in cells and n not in label:
                        label[n] = mark
                        todo.append(n)
    return label


def with_person(grid: OccupancyGrid, spot: Point, body: float) -> OccupancyGrid:
    """A copy of `grid` with a person at `spot` (cells within `body` of it blocked)."""
    blocked = [list(row) for row in grid.blocked]
    ci, cj = grid.cell_of(spot)
    span = int(math.ceil(body / grid.resolution)) + 1
    for j in range(max(0, cj - span), min(grid.height, cj + span + 1)):
        y = grid.origin[1] + (j + 0.5) * grid.resolution
        for i in range(max(0, ci - span), min(grid.width, ci + span + 1)):
            x = grid.origin[0] + (i + 0.5) * grid.resolution
            if math.hypot(x - spot[0], y - spot[1]) < body:
                blocked[j][i] = True
    return OccupancyGrid(grid.origin, grid.resolution, grid.width, grid.height, blocked)


def shuts_a_way(grid: OccupancyGrid, reached: set[tuple[int, int]], spot: Point, body: float,
                window: float = 1.5) -> bool:
    """Whether a person standing at `spot` (blocking the cells within `body` of it) cuts
    reachable floor in two near them: some floor connected within `window` of their disc
    without them falls apart with them. (A way cut nearby might join again further off, so
    this errs on the side of refusing the spot.)"""
    ci, cj = grid.cell_of(spot)
    span = int(math.ceil((body + window) / grid.resolution))
    near = {(i, j) for i in range(ci - span, ci + span + 1) for j in range(cj - span, cj + span + 1)
            if (i, j) in reached}
    disc = {c for c in near if math.dist((grid.origin[0] + (c[0] + 0.5) * grid.resolution,
                                          grid.origin[1] + (c[1] + 0.5) * grid.resolution), spot) < body}
    if not disc:
        return False
    before, after = _components(near), _components(near - disc)
    parts: dict[int, set[int]] = {}
    for cell, part in after.items():
        parts.setdefault(before[cell], set()).add(part)
    return any(len(p) > 1 for p in parts.values())


@dataclass
class Reachability:
    """What a check of an arena found: places the robot cannot get to (or an entrance that
    does not keep it out), and the people not in the scene whose spot would cut some off."""

    missing: list[str] = field(default_factory=list)
    #: person -> the first place they cut off when standing at their spot
    blocking: dict[str, str] = field(default_factory=dict)

    @property
    def problems(self) -> list[str]:
        return self.missing + [f"{what}, with person '{name}' at their spot" for name, what in self.blocking.items()]


@dataclass(frozen=True)
class _Doorway:
    """The straight way through one open door along its axis: the cells it crosses out to open
    floor on both sides, and why the robot cannot take it (None: it can)."""

    door: str
    cells: tuple[tuple[int, int], ...]
    problem: str | None


def _door_normal(arena: Arena, door: Door) -> Point | None:
    """The unit normal of the wall a door is in (None if it is on no wall, which the validator
    reports)."""
    best: tuple[float, Point] | None = None
    for name in door.rooms:
        room = arena.rooms.get(name)
        if room is None:
            continue
        outline = room.outline
        for a, b in zip(outline, outline[1:] + outline[:1], strict=True):
            length = math.dist(a, b)
            gap = geometry.segment_distance(door.center, a, b)
            if length > 0 and gap <= 0.05 and (best is None or gap < best[0]):
                best = (gap, (-(b[1] - a[1]) / length, (b[0] - a[0]) / length))
    return None if best is None else best[1]


def _doorways(arena: Arena, grid: OccupancyGrid, margin: float, closed: Iterable[str] = ()) -> list[_Doorway]:
    """The way through every open door, checked on the floor plan itself rather than on grid
    cells: a door lets the robot through when a disc of its radius plus `margin`, moved along
    the door's axis from open floor on one side to open floor on the other, touches no wall,
    furniture, present person or the operator. Cells lie where they lie, so a door exactly
    wide enough may have no cell centre far enough from both jambs; this does not depend on
    that."""
    shut = set(closed)
    clearance = arena.robot_radius + margin
    walls = wall_segments(arena, shut)
    furniture = [(f"location '{name}'", loc.footprint) for name, loc in arena.locations.items()]
    people = [(f"person '{name}'", p.pose.point) for name, p in arena.people.items() if p.present]
    people.append(("the operator", arena.operator_pose.point))
    needed = 2 * (clearance + WALL_HALF_THICKNESS)
    # past the wall's band the way joins the grid's open floor (and must, within DOORWAY_REACH)
    band = clearance + WALL_HALF_THICKNESS
    step = grid.resolution / 4   # consecutive samples fall in the same or neighbouring cells
    tolerance = 1e-9             # a door exactly as wide as needed passes

    def in_the_way(p: Point) -> str | None:
        for w in walls:
            if geometry.segment_distance(p, w.start, w.end) < band - tolerance:
                return f"a wall of room '{w.room}'"
        for what, polygon in furniture:
            if geometry.distance_to_polygon(polygon, p) < clearance - tolerance:
                return what
        for what, spot in people:
            if math.dist(p, spot) < clearance + PERSON_RADIUS - tolerance:
                return what
        return None

    out: list[_Doorway] = []
    for door in arena.doors.values():
        normal = _door_normal(arena, door)
        if door.name in shut or normal is None:
            continue
        problem = None
        if door.width < needed - tolerance:
            problem = (f"{door.width:g} m wide, too narrow for the robot: it needs {needed:.2f} m, twice its "
                       f"radius {arena.robot_radius:g} m + margin {margin:g} m + half a wall {WALL_HALF_THICKNESS:g} m")
        cells: list[tuple[int, int]] = []
        for side in (1.0, -1.0):
            k = 0
            while True:
                t = k * step
                p = (door.center[0] + side * t * normal[0], door.center[1] + side * t * normal[1])
                if problem is None:
                    what = in_the_way(p)
                    if what is not None:
                        problem = f"{what} is in the way of the robot going straight through it"
                cells.append(grid.cell_of(p))
                if t >= band and grid.is_free(p):
                    break
                if t > band + DOORWAY_REACH:
                    if problem is None:
                        problem = f"there is no open floor within {DOORWAY_REACH:g} m of it"
                    break
                k += 1
        out.append(_Doorway(door.name, tuple(dict.fromkeys(cells)), problem))
    return out


def open_doorways(arena: Arena, grid: OccupancyGrid, margin: float) -> OccupancyGrid:
    """A copy of `grid` with the way along the axis of every door the robot (a disc of its
    radius plus `margin`) fits through open (see `_doorways`): for a check on a grid of its own
    that must let the robot through every door the simulator's planner does."""
    return _through_doors(grid, _doorways(arena, grid, margin))


def _opened(grid: OccupancyGrid, cells: Iterable[tuple[int, int]]) -> OccupancyGrid:
    """A copy of `grid` with `cells` free."""
    blocked = [list(row) for row in grid.blocked]
    for i, j in cells:
        if 0 <= i < grid.width and 0 <= j < grid.height:
            blocked[j][i] = False
    return OccupancyGrid(grid.origin, grid.resolution, grid.width, grid.height, blocked)


def _through_doors(grid: OccupancyGrid, doorways: list[_Doorway]) -> OccupancyGrid:
    """`grid` with the way through every door the robot can take open."""
    return _opened(grid, [c for d in doorways if d.problem is None for c in d.cells])


def _cut_off(arena: Arena, grid: OccupancyGrid, reached: set[tuple[int, int]]) -> list[str]:
    """The places (see `places`) and people's spots the robot does not get to or near."""
    out = [what for what, pose in places(arena).items() if grid.cell_of(pose.point) not in reached]
    cells = int(math.ceil(PERSON_REACH / grid.resolution))
    for name, person in arena.people.items():
        ci, cj = grid.cell_of(person.pose.point)
        near = any((ci + di, cj + dj) in reached for di in range(-cells, cells + 1)
                   for dj in range(-cells, cells + 1)
                   if math.hypot(di, dj) * grid.resolution <= PERSON_REACH)
        if not near:
            out.append(f"person '{name}' (no free spot within {PERSON_REACH} m)")
    return out


def _name_the_doors(arena: Arena, grid: OccupancyGrid, doorways: list[_Doorway], missing: list[str]) -> list[str]:
    """`missing` with each place that only a door the robot cannot take cuts off marked with
    that door and why: the place is reached once that door's way is opened (one door alone,
    else all such doors together)."""
    stuck = [d for d in doorways if d.problem is not None]
    if not stuck or not missing:
        return missing
    start = arena.robot_start.point
    why: dict[str, list[_Doorway]] = {}
    trials = [[d] for d in stuck] + ([stuck] if len(stuck) > 1 else [])
    for doors in trials:
        opened = _opened(grid, [c for d in doors for c in d.cells])
        now_missing = set(_cut_off(arena, opened, opened.reachable_from(start)))
        for what in missing:
            if what not in why and what not in now_missing:
                why[what] = doors
    return [what if what not in why else
            f"{what}: cut off by " + "; ".join(f"door '{d.door}' ({d.problem})" for d in why[what])
            for what in missing]


def examine(arena: Arena, margin: float = PLAN_MARGIN) -> Reachability:
    """Check that the robot can get from its start to every place (see `places`) with the
    present people and the operator in the way, near every person's spot, and to every place
    still with any one person not in the scene put at their spot (staging does that when it
    names them in their own room); and that the closed entrance keeps it out. The robot is a
    disc of its radius plus `margin` on the grid; the way through each door is checked along
    the door's axis instead (see `_doorways`), with `margin` less `GRID_SLACK`, and a place
    cut off only by a door the robot cannot take names that door."""
    found = Reachability()
    clearance = arena.robot_radius + margin
    door_margin = max(0.0, margin - GRID_SLACK)
    grid = occupancy_grid(arena, clearance=clearance, people=obstacles_in_scene(arena))
    doorways = _doorways(arena, grid, door_margin)
    grid = _through_doors(grid, doorways)
    reached = grid.reachable_from(arena.robot_start.point)
    if not reached:
        found.missing.append("the robot's start is not in free space")
        return found
    targets = places(arena)
    found.missing += _name_the_doors(arena, grid, doorways, _cut_off(arena, grid, reached))
    for name, person in arena.people.items():
        if person.present or not shuts_a_way(grid, reached, person.pose.point, clearance + PERSON_RADIUS):
            continue
        there = with_person(grid, person.pose.point, clearance + PERSON_RADIUS)
        still = there.reachable_from(arena.robot_start.point)
        cut = [what for what, pose in targets.items() if there.cell_of(pose.point) not in still]
        if cut:
            found.blocking[name] = cut[0]
    closed_doors = [arena.entrance_door]
    closed = occupancy_grid(arena, clearance=clearance, people=obstacles_in_scene(arena), closed_doors=closed_doors)
    closed = _through_doors(closed, _doorways(arena, closed, door_margin, closed_doors))
    if closed.cell_of(arena.waiting_pose.point) in closed.reachable_from(arena.robot_start.point):
        found.missing.append("the waiting pose, with the entrance closed (another way in)")
    return found


def unreachable(arena: Arena, margin: float = PLAN_MARGIN) -> list[str]:
    """Every problem `examine` finds (empty: the arena is driveable)."""
    return examine(arena, margin).problems
