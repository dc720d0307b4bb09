"""Where an object stands on a placement, as a referee setting up a GPSR test puts it: on the
top, clear of the objects already there, and in sight from the placement's stand pose (the
side of it the robot reaches), neither hidden behind another object nor hiding one.

Plain geometry of the arena map and the objects on the top (no simulator): the simulator's
staging asks for a spot here, so what a test stages the robot can see from where it stops.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from world_model import camera, geometry
from world_model.arena import Location
from world_model.geometry import Point

#: Gap kept between two objects on a top, and between an object and the top's edge (m).
OBJECT_GAP = 0.06
EDGE_GAP = 0.02
#: Candidate spots lie on this grid along the top (m).
STEP = 0.05
#: A sight line passing this close (m, beyond the nearer object's radius) counts as hidden.
SIGHT_MARGIN = 0.02


@dataclass(frozen=True)
class OnTop:
    """An object standing on the top: where (floor plane), its footprint radius and height."""

    point: Point
    radius: float
    height: float


def _offsets(half: float) -> list[float]:
    """0, +STEP, -STEP, +2 STEP, ... up to ``half``: from the middle outwards."""
    out, k = [0.0], 1
    while k * STEP <= half + 1e-9:
        out += [k * STEP, -k * STEP]
        k += 1
    return out


def candidates(loc: Location, radius: float) -> list[Point]:
    """Spots on the top where an object of ``radius`` fits, on a `STEP` grid inside the top's
    edge, nearest the stand pose first: a referee stands objects where the robot that stops
    there can reach them, whichever side of the piece its stand pose faces."""
    half_w = max(0.0, loc.size[0] / 2 - radius - EDGE_GAP)
    half_d = max(0.0, loc.size[1] / 2 - radius - EDGE_GAP)
    c, s = math.cos(loc.yaw), math.sin(loc.yaw)
    spots = [(loc.center[0] + c * u - s * v, loc.center[1] + s * u + c * v)
             for v in _offsets(half_d) for u in _offsets(half_w)]
    stand = loc.stand_pose.point
    return sorted(spots, key=lambda p: round(math.dist(p, stand), 6))


def _hides(eye: camera.Point3, target: Point, target_z: float, other: OnTop, top: float) -> bool:
    """Whether ``other`` stands in the sight line from ``eye`` to the centre of an object at
    ``target`` (``target_z`` high): near the line in the floor plane, and taller than the line
    where it passes."""
    a, b = (eye[0], eye[1]), target
    length = math.dist(a, b)
    if length < 1e-9:
        return False
    t = ((other.point[0] - a[0]) * (b[0] - a[0]) + (other.point[1] - a[1]) * (b[1] - a[1])) / (length * length)
    if not 0.0 < t < 1.0:
        return False
    if geometry.segment_distance(other.point, a, b) >= other.radius + SIGHT_MARGIN:
        return False
    line_z = eye[2] + t * (target_z - eye[2])
    return line_z < top + other.height


def free_spots(loc: Location, radius: float, height: float, others: list[OnTop]) -> list[Point]:
    """The spots (best first) where an object of ``radius`` and ``height`` may stand on
    ``loc``'s top: clear of ``others``, not hidden from the stand pose's eye behind any of
    them, and not hiding any of them. When every clear spot is hidden or hides one (a crowded
    top), the clear spots alone."""
    eye = camera.eye(loc.stand_pose)
    top = loc.height
    clear = [p for p in candidates(loc, radius)
             if all(math.dist(p, o.point) >= radius + o.radius + OBJECT_GAP for o in others)]
    me_z = top + height / 2

    def in_sight(p: Point) -> bool:
        me = OnTop(p, radius, height)
        return (not any(_hides(eye, p, me_z, o, top) for o in others)
                and not any(_hides(eye, o.point, top + o.height / 2, me, top) for o in others))
    seen = [p for p in clear if in_sight(p)]
    return seen or clear
