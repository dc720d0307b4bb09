"""The arena as a floor plan: walls with their door openings, and an occupancy grid.

The simulator builds its walls from `wall_segments`; planners and the arena
tests use `OccupancyGrid` to ask whether the robot (a disc of the arena's
robot radius) can drive from one pose to another between walls, furniture
and the people standing in the scene.
"""

from __future__ import annotations

import math
from collections import deque
from collections.abc import Iterable
from dataclasses import dataclass

from world_model import geometry
from world_model.arena import Arena, Pose2D
from world_model.geometry import Point

#: Half the thickness of a wall around its centre line.
WALL_HALF_THICKNESS = 0.05


@dataclass(frozen=True)
class WallSegment:
    """A straight stretch of wall (centre line) of a room."""

    room: str
    start: Point
    end: Point


def wall_segments(arena: Arena, closed_doors: Iterable[str] = ()) -> list[WallSegment]:
    """Every room's outline cut open where a door (not listed in `closed_doors`) is."""
    closed = set(closed_doors)
    segments: list[WallSegment] = []
    for room in arena.rooms.values():
        outline = room.outline
        for i in range(len(outline)):
            a, b = outline[i], outline[(i + 1) % len(outline)]
            length = math.hypot(b[0] - a[0], b[1] - a[1])
            if length == 0:
                continue
            cuts: list[tuple[float, float]] = []
            for door in arena.doors.values():
                if door.name in closed or room.name not in door.rooms:
                    continue
                if geometry.segment_distance(door.center, a, b) > 0.05:
                    continue
                t = ((door.center[0] - a[0]) * (b[0] - a[0]) + (door.center[1] - a[1]) * (b[1] - a[1])) / length
                cuts.append((t - door.width / 2.0, t + door.width / 2.0))
            position = 0.0
            for lo, hi in sorted(cuts):
                if lo > position:
                    segments.append(WallSegment(room.name, _along(a, b, position / length), _along(a, b, lo / length)))
                position = max(position, hi)
            if position < length:
                segments.append(WallSegment(room.name, _along(a, b, position / length), b))
    return segments


def _along(a: Point, b: Point, t: float) -> Point:
    t = max(0.0, min(1.0, t))
    return (a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t)


@dataclass
class OccupancyGrid:
    """Cells of `resolution` metres over the arena plus a margin outside it; a cell is blocked
    when a disc of `clearance` metres around its centre touches a wall, furniture or a person."""

    origin: Point
    resolution: float
    width: int
    height: int
    blocked: list[list[bool]]

    @classmethod
    def from_arena(cls, arena: Arena, resolution: float = 0.1, clearance: float | None = None,
                   people: Iterable[Pose2D] = (), person_radius: float = 0.25,
                   closed_doors: Iterable[str] = (), margin: float = 1.5) -> OccupancyGrid:
        radius = arena.robot_radius if clearance is None else clearance
        xs = [p[0] for r in arena.rooms.values() for p in r.outline]
        ys = [p[1] for r in arena.rooms.values() for p in r.outline]
        origin = (min(xs) - margin, min(ys) - margin)
        width = int(math.ceil((max(xs) - min(xs) + 2 * margin) / resolution))
        height = int(math.ceil((max(ys) - min(ys) + 2 * margin) / resolution))
        walls = wall_segments(arena, closed_doors)
        furniture = [loc.footprint for loc in arena.locations.values()]
        bodies = [p.point for p in people]
        blocked = [[False] * width for _ in range(height)]
        reach = radius + WALL_HALF_THICKNESS
        for j in range(height):
            y = origin[1] + (j + 0.5) * resolution
            for i in range(width):
                x = origin[0] + (i + 0.5) * resolution
                point = (x, y)
                if any(geometry.segment_distance(point, w.start, w.end) < reach for w in walls) or any(
                        geometry.distance_to_polygon(f, point) < radius for f in furniture) or any(
                        math.hypot(x - bx, y - by) < radius + person_radius for bx, by in bodies):
                    blocked[j][i] = True
        return cls(origin, resolution, width, height, blocked)

    def cell_of(self, point: Point) -> tuple[int, int]:
        return (int((point[0] - self.origin[0]) / self.resolution),
                int((point[1] - self.origin[1]) / self.resolution))

    def is_free(self, point: Point) -> bool:
        i, j = self.cell_of(point)
        return 0 <= i < self.width and 0 <= j < self.height and not self.blocked[j][i]

    def reachable_from(self, start: Point) -> set[tuple[int, int]]:
        """Cells reachable from `start` by 8-connected moves through free cells."""
        first = self.cell_of(start)
        if not self.is_free(start):
            return set()
        seen = {first}
        queue = deque([first])
        while queue:
            i, j = queue.popleft()
            for di in (-1, 0, 1):
                for dj in (-1, 0, 1):
                    n = (i + di, j + dj)
                    if n in seen or not (0 <= n[0] < self.width and 0 <= n[1] < self.height):
                        continue
                    if self.blocked[n[1]][n[0]]:
                        continue
                    seen.add(n)
                    queue.append(n)
        return seen
