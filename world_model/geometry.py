"""Plane geometry for the arena map: polygons, furniture footprints, distances.

Small and dependency-free so the arena validator, the simulator and the
planner measure the map the same way. Coordinates are metres in the arena
frame; angles are radians, counter-clockwise from the x axis.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

Point = tuple[float, float]


def footprint(center: Point, size: tuple[float, float], yaw: float) -> tuple[Point, ...]:
    """Corners (counter-clockwise) of a rectangle of `size` (width along its own x, depth along
    its own y) centred on `center` and turned by `yaw`."""
    cx, cy = center
    hw, hd = size[0] / 2.0, size[1] / 2.0
    c, s = math.cos(yaw), math.sin(yaw)
    corners = ((-hw, -hd), (hw, -hd), (hw, hd), (-hw, hd))
    return tuple((cx + c * x - s * y, cy + s * x + c * y) for x, y in corners)


def contains(polygon: Sequence[Point], point: Point) -> bool:
    """Whether `point` lies inside `polygon` (even-odd rule; points on an edge count as inside)."""
    if distance_to_outline(polygon, point) < 1e-9:
        return True
    x, y = point
    inside = False
    n = len(polygon)
    for i in range(n):
        x1, y1 = polygon[i]
        x2, y2 = polygon[(i + 1) % n]
        if (y1 > y) != (y2 > y):
            x_cross = x1 + (y - y1) * (x2 - x1) / (y2 - y1)
            if x < x_cross:
                inside = not inside
    return inside


def segment_distance(point: Point, a: Point, b: Point) -> float:
    """Distance from `point` to the segment `a`-`b`."""
    px, py = point
    ax, ay = a
    bx, by = b
    dx, dy = bx - ax, by - ay
    length_sq = dx * dx + dy * dy
    t = 0.0 if length_sq == 0 else max(0.0, min(1.0, ((px - ax) * dx + (py - ay) * dy) / length_sq))
    return math.hypot(px - (ax + t * dx), py - (ay + t * dy))


def distance_to_outline(polygon: Sequence[Point], point: Point) -> float:
    """Distance from `point` to the nearest edge of `polygon` (a wall, for a room outline)."""
    n = len(polygon)
    return min(segment_distance(point, polygon[i], polygon[(i + 1) % n]) for i in range(n))


def distance_to_polygon(polygon: Sequence[Point], point: Point) -> float:
    """Distance from `point` to the area of `polygon`: 0 inside, else to the nearest edge."""
    if contains(polygon, point):
        return 0.0
    return distance_to_outline(polygon, point)


def convex_overlap(a: Sequence[Point], b: Sequence[Point]) -> bool:
    """Whether two convex polygons share interior area (separating axis test; touching is not
    overlapping)."""
    for poly in (a, b):
        n = len(poly)
        for i in range(n):
            x1, y1 = poly[i]
            x2, y2 = poly[(i + 1) % n]
            axis = (y1 - y2, x2 - x1)
            pa = [axis[0] * x + axis[1] * y for x, y in a]
            pb = [axis[0] * x + axis[1] * y for x, y in b]
            if max(pa) <= min(pb) + 1e-9 or max(pb) <= min(pa) + 1e-9:
                return False
    return True


def centroid(polygon: Sequence[Point]) -> Point:
    """Area centroid of a simple polygon (falls back to the vertex mean for a degenerate one)."""
    area = 0.0
    cx = cy = 0.0
    n = len(polygon)
    for i in range(n):
        x1, y1 = polygon[i]
        x2, y2 = polygon[(i + 1) % n]
        cross = x1 * y2 - x2 * y1
        area += cross
        cx += (x1 + x2) * cross
        cy += (y1 + y2) * cross
    if abs(area) < 1e-12:
        return (sum(p[0] for p in polygon) / n, sum(p[1] for p in polygon) / n)
    area *= 0.5
    return (cx / (6.0 * area), cy / (6.0 * area))


def polygon_area(polygon: Sequence[Point]) -> float:
    """Unsigned area of a simple polygon."""
    n = len(polygon)
    return abs(
        sum(polygon[i][0] * polygon[(i + 1) % n][1] - polygon[(i + 1) % n][0] * polygon[i][1] for i in range(n))
    ) / 2.0


def angle_difference(a: float, b: float) -> float:
    """Smallest absolute difference between two angles, in [0, pi]."""
    d = (a - b) % (2.0 * math.pi)
    return min(d, 2.0 * math.pi - d)
