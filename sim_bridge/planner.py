"""Occupancy grid made from the arena and A* on it: the robot's (and walking people's) planner.

The grid covers the arena's rooms plus a margin outside (the robot starts outside the
entrance). Obstacles are wall segments (room outlines less door gaps), closed door panels,
furniture footprints and round obstacles (people, blocking boxes). A cell is free for a body of
radius r when every obstacle is farther than r from the cell's point (its centre; for doors see
below), so planning on the grid inflated by the robot's radius plus a safety margin gives paths
the base can drive. Pure numpy and Python, no pybullet, no ROS, so it is unit-tested on its own.

Doors: whether a door's opening has a cell centre far enough from both jambs depends on where
the grid lines fall, whether the robot fits through does not. So the cells along each door's
axis (through its centre, square to the wall) measure their distance at a point of the axis
they cover rather than at their centre (`add_doorways`), and a point off the axis counts as
that much nearer the jambs: a door wide enough for a body passes wherever it lies, and paths
through a narrow one run along its axis.
"""

from __future__ import annotations

import heapq
import math
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field

import numpy as np

from world_model.geometry import Point, footprint

Segment = tuple[Point, Point]

#: Grid resolution in metres.
RESOLUTION = 0.1
#: Free space kept around the arena's outer walls (the robot starts outside the entrance).
MARGIN = 2.0
#: Wall thickness in metres (outlines are wall centre lines).
WALL_THICKNESS = 0.1
#: How far either side of the wall line a door's axis is sampled: a robot's length, well past
#: where the cells beside the axis are free again for any body that fits through the door.
DOOR_AXIS_REACH = 0.6
#: Rounding allowed in the free test: a passage exactly as wide as a body needs (a door of
#: the loader's minimum width on its axis) passes whatever the last bits of the arithmetic.
FREE_TOLERANCE = 1e-9


@dataclass(frozen=True)
class Obstacle:
    """One obstacle on the floor: a convex polygon (furniture, a box) or a disc (a person)."""

    name: str
    polygon: tuple[Point, ...] = ()
    center: Point = (0.0, 0.0)
    radius: float = 0.0

    @staticmethod
    def box(name: str, center: Point, size: tuple[float, float], yaw: float = 0.0) -> Obstacle:
        return Obstacle(name, polygon=footprint(center, size, yaw))

    @staticmethod
    def disc(name: str, center: Point, radius: float) -> Obstacle:
        return Obstacle(name, center=center, radius=radius)


def wall_segments(outlines: Iterable[Sequence[Point]], doors: Iterable[tuple[Point, float]]) -> list[Segment]:
    """Wall centre-line segments of the room outlines, with a gap cut at every door.

    Shared walls of neighbouring rooms appear twice; that does no harm to the grid or the scene.
    `doors` are (centre, width) pairs; a door cuts every segment passing within 0.15 m of its
    centre."""
    segments: list[Segment] = []
    door_list = list(doors)
    for outline in outlines:
        n = len(outline)
        for i in range(n):
            pieces: list[Segment] = [(outline[i], outline[(i + 1) % n])]
            for center, width in door_list:
                pieces = [p for seg in pieces for p in _cut(seg, center, width)]
            segments.extend(pieces)
    return segments


def _cut(seg: Segment, center: Point, width: float) -> list[Segment]:
    (ax, ay), (bx, by) = seg
    dx, dy = bx - ax, by - ay
    length = math.hypot(dx, dy)
    if length < 1e-9:
        return []
    ux, uy = dx / length, dy / length
    t = (center[0] - ax) * ux + (center[1] - ay) * uy
    off = abs((center[0] - ax) * uy - (center[1] - ay) * ux)
    if off > 0.15 or t < -width / 2 or t > length + width / 2:
        return [seg]
    t0, t1 = max(0.0, t - width / 2), min(length, t + width / 2)
    out: list[Segment] = []
    if t0 > 1e-6:
        out.append(((ax, ay), (ax + ux * t0, ay + uy * t0)))
    if length - t1 > 1e-6:
        out.append(((ax + ux * t1, ay + uy * t1), (bx, by)))
    return out


def wall_direction(outlines: Iterable[Sequence[Point]], point: Point) -> Point:
    """The unit vector along the outline segment nearest to `point` (a door's wall)."""
    best = (math.inf, (1.0, 0.0))
    for pts in outlines:
        for i in range(len(pts)):
            (ax, ay), (bx, by) = pts[i], pts[(i + 1) % len(pts)]
            length = math.hypot(bx - ax, by - ay)
            if length < 1e-9:
                continue
            ux, uy = (bx - ax) / length, (by - ay) / length
            t = max(0.0, min(length, (point[0] - ax) * ux + (point[1] - ay) * uy))
            d = math.hypot(point[0] - (ax + ux * t), point[1] - (ay + uy * t))
            if d < best[0]:
                best = (d, (ux, uy))
    return best[1]


@dataclass
class OccupancyGrid:
    """Distance-to-nearest-obstacle field on a regular grid; free/occupied for a given radius.

    `static` obstacles (walls, furniture) are computed once; `dynamic` ones (closed doors,
    people, blocking boxes) are added per query through `with_obstacles`. Each cell's distance
    is measured at its point (`px`, `py`): its centre, or on a door's axis the point of the
    axis it covers (`add_doorways`: `on_axis` marks those cells, `wall_ux`, `wall_uy` hold the
    direction of their door's wall)."""

    origin: Point
    shape: tuple[int, int]  # (nx, ny)
    resolution: float
    distance: np.ndarray  # (nx, ny) metres to the nearest obstacle
    xs: np.ndarray = field(repr=False, default_factory=lambda: np.zeros(0))
    ys: np.ndarray = field(repr=False, default_factory=lambda: np.zeros(0))
    px: np.ndarray = field(repr=False, default_factory=lambda: np.zeros(0))
    py: np.ndarray = field(repr=False, default_factory=lambda: np.zeros(0))
    on_axis: np.ndarray = field(repr=False, default_factory=lambda: np.zeros(0, dtype=bool))
    wall_ux: np.ndarray = field(repr=False, default_factory=lambda: np.zeros(0))
    wall_uy: np.ndarray = field(repr=False, default_factory=lambda: np.zeros(0))

    def __post_init__(self) -> None:
        nx, ny = self.shape
        if self.xs.shape != (nx,) or self.ys.shape != (ny,):
            self.xs = self.origin[0] + np.arange(nx) * self.resolution
            self.ys = self.origin[1] + np.arange(ny) * self.resolution
        if self.px.shape != (nx, ny) or self.py.shape != (nx, ny):
            self.px, self.py = np.meshgrid(self.xs, self.ys, indexing="ij")
        if self.on_axis.shape != (nx, ny) or self.wall_ux.shape != (nx, ny) or self.wall_uy.shape != (nx, ny):
            self.on_axis = np.zeros((nx, ny), dtype=bool)
            self.wall_ux, self.wall_uy = np.zeros((nx, ny)), np.zeros((nx, ny))

    @staticmethod
    def empty(bounds: tuple[float, float, float, float], resolution: float = RESOLUTION) -> OccupancyGrid:
        """A grid covering bounds (xmin, ymin, xmax, ymax) with no obstacle."""
        xmin, ymin, xmax, ymax = bounds
        nx = int(math.ceil((xmax - xmin) / resolution)) + 1
        ny = int(math.ceil((ymax - ymin) / resolution)) + 1
        dist = np.full((nx, ny), np.inf)
        return OccupancyGrid((xmin, ymin), (nx, ny), resolution, dist)

    def copy(self) -> OccupancyGrid:
        # the points are never changed in place (`add_doorways` makes new ones), so they are shared
        return OccupancyGrid(self.origin, self.shape, self.resolution, self.distance.copy(), self.xs, self.ys,
                             self.px, self.py, self.on_axis, self.wall_ux, self.wall_uy)

    def add_doorways(self, doors: Iterable[tuple[Point, Point]], reach: float = DOOR_AXIS_REACH) -> None:
        """Let the cells along each door's axis measure their distance on the axis: `doors` are
        (centre, unit vector along the wall) pairs; the cells the axis passes through, out to
        `reach` either side of the wall line, take the point of the axis they cover nearest the
        wall line, where the jambs are nearest (the door's centre for the cells the wall line
        crosses). So a door is passable for a body exactly when its axis is, wherever the grid
        lines fall. Comes before any obstacle is added (distances already taken are not taken
        again)."""
        if np.isfinite(self.distance).any():
            raise ValueError("add_doorways must come before the grid's obstacles")
        px, py, moved = self.px.copy(), self.py.copy(), self.on_axis.copy()
        wall_ux, wall_uy = self.wall_ux.copy(), self.wall_uy.copy()
        cx, cy = np.meshgrid(self.xs, self.ys, indexing="ij")
        half = self.resolution / 2
        for (dx, dy), (ux, uy) in doors:
            ax, ay = -uy, ux  # the axis: square to the wall
            s = (cx - dx) * ax + (cy - dy) * ay  # along the axis
            q = (cx - dx) * ux + (cy - dy) * uy  # across it
            # a cell's square meets the axis line when its centre is this near it, and covers
            # this much of the axis either side of its centre's projection
            extent = half * (abs(ux) + abs(uy)), half * (abs(ax) + abs(ay))
            hit = (np.abs(s) <= reach) & (np.abs(q) <= extent[0] + 1e-9)
            hit &= ~moved  # where two doors' axes cross, the first keeps the cell
            nearest = np.sign(s) * np.maximum(np.abs(s) - extent[1], 0.0)
            px[hit] = dx + nearest[hit] * ax
            py[hit] = dy + nearest[hit] * ay
            wall_ux[hit], wall_uy[hit] = ux, uy
            moved |= hit
        self.px, self.py, self.on_axis, self.wall_ux, self.wall_uy = px, py, moved, wall_ux, wall_uy

    def add_segments(self, segments: Iterable[Segment], thickness: float = WALL_THICKNESS) -> None:
        gx, gy = self.px, self.py
        for (ax, ay), (bx, by) in segments:
            dx, dy = bx - ax, by - ay
            ll = dx * dx + dy * dy
            if ll < 1e-12:
                t = np.zeros_like(gx)
            else:
                t = np.clip(((gx - ax) * dx + (gy - ay) * dy) / ll, 0.0, 1.0)
            d = np.hypot(gx - (ax + t * dx), gy - (ay + t * dy)) - thickness / 2
            np.minimum(self.distance, np.maximum(d, 0.0), out=self.distance)

    def add_obstacle(self, obstacle: Obstacle) -> None:
        gx, gy = self.px, self.py
        if obstacle.polygon:
            poly = obstacle.polygon
            n = len(poly)
            inside = np.ones_like(gx, dtype=bool)
            d = np.full_like(gx, np.inf)
            area2 = sum(poly[i][0] * poly[(i + 1) % n][1] - poly[(i + 1) % n][0] * poly[i][1] for i in range(n))
            sign = 1.0 if area2 >= 0 else -1.0
            for i in range(n):
                (ax, ay), (bx, by) = poly[i], poly[(i + 1) % n]
                ex, ey = bx - ax, by - ay
                cross = ex * (gy - ay) - ey * (gx - ax)
                inside &= sign * cross >= 0
                ll = ex * ex + ey * ey
                t = np.clip(((gx - ax) * ex + (gy - ay) * ey) / ll, 0.0, 1.0)
                d = np.minimum(d, np.hypot(gx - (ax + t * ex), gy - (ay + t * ey)))
            d[inside] = 0.0
        else:
            cx, cy = obstacle.center
            d = np.maximum(np.hypot(gx - cx, gy - cy) - obstacle.radius, 0.0)
        np.minimum(self.distance, d, out=self.distance)

    def with_obstacles(self, obstacles: Iterable[Obstacle]) -> OccupancyGrid:
        """A copy with more obstacles (the static grid stays as it is)."""
        grid = self.copy()
        for ob in obstacles:
            grid.add_obstacle(ob)
        return grid

    # ------------------------------------------------------------------ queries
    def cell(self, point: Point) -> tuple[int, int]:
        return (int(round((point[0] - self.origin[0]) / self.resolution)),
                int(round((point[1] - self.origin[1]) / self.resolution)))

    def center(self, cell: tuple[int, int]) -> Point:
        return (self.origin[0] + cell[0] * self.resolution, self.origin[1] + cell[1] * self.resolution)

    def point(self, cell: tuple[int, int]) -> Point:
        """Where a cell's distance holds: its centre, or its point on a door's axis."""
        return (float(self.px[cell]), float(self.py[cell]))

    def inside(self, cell: tuple[int, int]) -> bool:
        return 0 <= cell[0] < self.shape[0] and 0 <= cell[1] < self.shape[1]

    def _off_axis(self, cell: tuple[int, int], point: Point) -> float:
        """How far `point` is off the axis of its axis cell's door: that much nearer a jamb it
        may be. (Along the axis a cell's value holds for the cell, as everywhere on the grid.)"""
        return abs((point[0] - float(self.px[cell])) * float(self.wall_ux[cell])
                   + (point[1] - float(self.py[cell])) * float(self.wall_uy[cell]))

    def clearance(self, point: Point) -> float:
        """Distance from a point to the nearest obstacle (0 off the grid), bilinear-free: the
        nearest cell's value less half a cell diagonal, so it never overestimates by much (on
        a door's axis less how far the point is off the axis)."""
        c = self.cell(point)
        if not self.inside(c):
            return 0.0
        if self.on_axis[c]:
            return float(self.distance[c]) - self._off_axis(c, point)
        return float(self.distance[c]) - self.resolution * 0.5

    def is_free(self, point: Point, radius: float) -> bool:
        """Whether a body of `radius` fits at `point`: its cell is free (in a door's axis cells,
        with the point's distance from the axis counted, so legs through a door keep to it)."""
        c = self.cell(point)
        if not self.inside(c):
            return False
        d = float(self.distance[c])
        if self.on_axis[c]:
            d -= self._off_axis(c, point)
        return d >= radius - FREE_TOLERANCE

    def nearest_free(self, point: Point, radius: float, search: float) -> Point | None:
        """The point (see `point`) of the free cell nearest to `point` within `search` metres, or None."""
        c = self.cell(point)
        r = int(math.ceil(search / self.resolution))
        best: tuple[float, tuple[int, int]] | None = None
        for i in range(c[0] - r, c[0] + r + 1):
            for j in range(c[1] - r, c[1] + r + 1):
                if not self.inside((i, j)) or self.distance[i, j] < radius - FREE_TOLERANCE:
                    continue
                d = math.hypot(i - c[0], j - c[1]) * self.resolution
                if d <= search and (best is None or d < best[0]):
                    best = (d, (i, j))
        return None if best is None else self.point(best[1])

    def line_free(self, a: Point, b: Point, radius: float) -> bool:
        """Whether a body of `radius` can move straight from a to b: `is_free` at points half a
        cell apart along the way (all at once: smoothing asks this for every leg it tries)."""
        length = math.hypot(b[0] - a[0], b[1] - a[1])
        steps = max(1, int(math.ceil(length / (self.resolution * 0.5))))
        t = np.arange(steps + 1) / steps
        x, y = a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])
        i = np.rint((x - self.origin[0]) / self.resolution).astype(int)
        j = np.rint((y - self.origin[1]) / self.resolution).astype(int)
        if i.min() < 0 or j.min() < 0 or i.max() >= self.shape[0] or j.max() >= self.shape[1]:
            return False
        d = self.distance[i, j]
        if self.on_axis[i, j].any():  # off a door's axis, that much nearer its jambs (0 elsewhere)
            d = d - np.abs((x - self.px[i, j]) * self.wall_ux[i, j] + (y - self.py[i, j]) * self.wall_uy[i, j])
        return bool((d >= radius - FREE_TOLERANCE).all())

    def astar(self, start: Point, goal: Point, radius: float) -> list[Point] | None:
        """Shortest 8-connected path of free cells from start to goal, smoothed to the fewest
        straight legs, as points from start to goal; None when there is none. Start and goal
        must be free (see `nearest_free`)."""
        s, g = self.cell(start), self.cell(goal)
        if not (self.inside(s) and self.inside(g)):
            return None
        free = self.distance >= radius - FREE_TOLERANCE
        if not (free[s] and free[g]):
            return None
        nx, ny = self.shape
        free_flat = free.ravel().tolist()
        si, gi = s[0] * ny + s[1], g[0] * ny + g[1]
        gx_, gy_ = g
        came: dict[int, int] = {si: -1}
        cost: dict[int, float] = {si: 0.0}
        heap: list[tuple[float, int]] = [(0.0, si)]
        diag = math.sqrt(2.0)
        moves = [(1, 0, 1.0), (-1, 0, 1.0), (0, 1, 1.0), (0, -1, 1.0),
                 (1, 1, diag), (1, -1, diag), (-1, 1, diag), (-1, -1, diag)]
        closed: set[int] = set()
        while heap:
            _, cur = heapq.heappop(heap)
            if cur == gi:
                break
            if cur in closed:
                continue
            closed.add(cur)
            ci, cj = divmod(cur, ny)
            base = cost[cur]
            for di, dj, w in moves:
                ni, nj = ci + di, cj + dj
                if ni < 0 or nj < 0 or ni >= nx or nj >= ny:
                    continue
                idx = ni * ny + nj
                if not free_flat[idx]:
                    continue
                if di and dj and not (free_flat[ci * ny + nj] and free_flat[ni * ny + cj]):
                    continue
                nc = base + w
                if nc < cost.get(idx, math.inf):
                    cost[idx] = nc
                    came[idx] = cur
                    h = math.hypot(ni - gx_, nj - gy_)
                    heapq.heappush(heap, (nc + h, idx))
        if gi not in came:
            return None
        cells: list[int] = []
        cur = gi
        while cur != -1:
            cells.append(cur)
            cur = came[cur]
        cells.reverse()
        points = [self.point(divmod(c, ny)) for c in cells]
        points[0], points[-1] = start, goal
        return self.smooth(points, radius)

    def smooth(self, points: list[Point], radius: float) -> list[Point]:
        """String-pulling: keep only the points needed for straight legs through free space."""
        if len(points) <= 2:
            return list(points)
        out = [points[0]]
        i = 0
        while i < len(points) - 1:
            j = i + 1
            while j + 1 < len(points) and self.line_free(points[i], points[j + 1], radius):
                j += 1
            out.append(points[j])
            i = j
        return out


def path_length(points: Sequence[Point]) -> float:
    return sum(math.hypot(b[0] - a[0], b[1] - a[1]) for a, b in zip(points, points[1:], strict=False))
