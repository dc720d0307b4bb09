"""Occupancy grid made from the arena and A* on it: the robot's (and walking people's) planner.

The grid covers the arena's rooms plus a margin outside (the robot starts outside the
entrance). Obstacles are wall segments (room outlines less door gaps), closed door panels,
furniture footprints and round obstacles (people, blocking boxes). A cell is free for a body of
radius r when every obstacle is farther than r from the cell centre, so planning on the grid
inflated by the robot's radius plus a safety margin gives paths the base can drive. Pure numpy
and Python, no pybullet, no ROS, so it is unit-tested on its own.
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


@dataclass
class OccupancyGrid:
    """Distance-to-nearest-obstacle field on a regular grid; free/occupied for a given radius.

    `static` obstacles (walls, furniture) are computed once; `dynamic` ones (closed doors,
    people, blocking boxes) are added per query through `with_obstacles`."""

    origin: Point
    shape: tuple[int, int]  # (nx, ny)
    resolution: float
    distance: np.ndarray  # (nx, ny) metres to the nearest obstacle
    xs: np.ndarray = field(repr=False, default_factory=lambda: np.zeros(0))
    ys: np.ndarray = field(repr=False, default_factory=lambda: np.zeros(0))

    @staticmethod
    def empty(bounds: tuple[float, float, float, float], resolution: float = RESOLUTION) -> OccupancyGrid:
        """A grid covering bounds (xmin, ymin, xmax, ymax) with no obstacle."""
        xmin, ymin, xmax, ymax = bounds
        nx = int(math.ceil((xmax - xmin) / resolution)) + 1
        ny = int(math.ceil((ymax - ymin) / resolution)) + 1
        xs = xmin + np.arange(nx) * resolution
        ys = ymin + np.arange(ny) * resolution
        dist = np.full((nx, ny), np.inf)
        return OccupancyGrid((xmin, ymin), (nx, ny), resolution, dist, xs, ys)

    def copy(self) -> OccupancyGrid:
        return OccupancyGrid(self.origin, self.shape, self.resolution, self.distance.copy(), self.xs, self.ys)

    def add_segments(self, segments: Iterable[Segment], thickness: float = WALL_THICKNESS) -> None:
        gx, gy = np.meshgrid(self.xs, self.ys, indexing="ij")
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
        gx, gy = np.meshgrid(self.xs, self.ys, indexing="ij")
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

    def inside(self, cell: tuple[int, int]) -> bool:
        return 0 <= cell[0] < self.shape[0] and 0 <= cell[1] < self.shape[1]

    def clearance(self, point: Point) -> float:
        """Distance from a point to the nearest obstacle (0 off the grid), bilinear-free: the
        nearest cell's value less half a cell diagonal, so it never overestimates by much."""
        c = self.cell(point)
        if not self.inside(c):
            return 0.0
        return float(self.distance[c]) - self.resolution * 0.5

    def is_free(self, point: Point, radius: float) -> bool:
        c = self.cell(point)
        return self.inside(c) and bool(self.distance[c] >= radius)

    def nearest_free(self, point: Point, radius: float, search: float) -> Point | None:
        """The free cell centre nearest to `point` within `search` metres, or None."""
        c = self.cell(point)
        r = int(math.ceil(search / self.resolution))
        best: tuple[float, tuple[int, int]] | None = None
        for i in range(c[0] - r, c[0] + r + 1):
            for j in range(c[1] - r, c[1] + r + 1):
                if not self.inside((i, j)) or self.distance[i, j] < radius:
                    continue
                d = math.hypot(i - c[0], j - c[1]) * self.resolution
                if d <= search and (best is None or d < best[0]):
                    best = (d, (i, j))
        return None if best is None else self.center(best[1])

    def line_free(self, a: Point, b: Point, radius: float) -> bool:
        """Whether a body of `radius` can move straight from a to b."""
        length = math.hypot(b[0] - a[0], b[1] - a[1])
        steps = max(1, int(math.ceil(length / (self.resolution * 0.5))))
        for k in range(steps + 1):
            t = k / steps
            if not self.is_free((a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])), radius):
                return False
        return True

    def astar(self, start: Point, goal: Point, radius: float) -> list[Point] | None:
        """Shortest 8-connected path of free cells from start to goal, smoothed to the fewest
        straight legs, as points from start to goal; None when there is none. Start and goal
        must be free (see `nearest_free`)."""
        s, g = self.cell(start), self.cell(goal)
        if not (self.inside(s) and self.inside(g)):
            return None
        free = self.distance >= radius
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
        points = [self.center(divmod(c, ny)) for c in cells]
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
