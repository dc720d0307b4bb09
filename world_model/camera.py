"""The robot's head camera as the executor may know it: the image, what it can recognise at
what range, the pans of a people scan, and a geometric test of whether a point (a person's
face, an object) is in view from a robot pose and head pan.

The simulator renders with these constants (`sim_bridge.perception` and the people scan of
`sim_bridge.skills.sensing` import them from here), so the robot's search plans and the
simulated camera agree on one set of facts. The visibility test works on the arena alone
(walls and furniture footprints with their heights, and the people the arena puts in the
scene, who hide whoever stands behind them), with a small margin so that what it calls
visible the renderer shows clearly.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from world_model import geometry
from world_model.arena import Arena, Pose2D
from world_model.floorplan import WALL_HALF_THICKNESS, wall_segments
from world_model.geometry import Point
from world_model.memo import per_arena

Point3 = tuple[float, float, float]

#: Image size in pixels and the vertical field of view (pybullet's projection takes the
#: vertical one; the horizontal follows from the aspect ratio, about 58 degrees at 4:3).
WIDTH, HEIGHT = 160, 120
FOV_DEG = 45.0
HALF_FOV_V = math.radians(FOV_DEG) / 2.0
HALF_FOV_H = math.atan(math.tan(HALF_FOV_V) * WIDTH / HEIGHT)
#: Objects farther than this are too small to recognise.
OBJECT_RANGE = 3.2
#: Faces farther than this are too small to recognise.
FACE_RANGE = 5.0
#: A face shows when the person's heading is within this of the direction to the camera.
FACE_TURN_LIMIT = math.radians(95.0)
#: Head pans (radians, from where the head points) a people search renders in turn.
PEOPLE_SCAN = (0.0, 0.75, -0.75)
#: Head tilt (radians down) of a people search: people's faces are above the camera.
PEOPLE_TILT = 0.15
#: Head pans of the robot's head turns when it looks round for people (left, right): with
#: the scan around each and the look ahead they sweep almost all round.
HEAD_TURNS = (1.6, -1.6)

#: Where the eye is (the simulated robot's: `sim_bridge.robot`, pinned by the tests): this
#: high above the floor, on the pan axis this far behind the base's centre, so a head pan
#: turns the view but does not move the eye.
CAMERA_HEIGHT = 1.34
CAMERA_BEHIND = 0.1
#: How far the head pans either way (the simulated robot's joint limit).
PAN_LIMIT = 2.6
#: Height of a person's face (the centre of the head) by posture (a lying person lies with the
#: head at their spot, `sim_bridge.bodies`), and the head's radius.
FACE_HEIGHT = {"standing": 1.6, "sitting": 1.13, "lying": 0.45}
HEAD_RADIUS = 0.11

#: Margins of the geometric test over the renderer's rules, so that a robot stopping a little
#: off its goal still sees what the plan says it sees: an angle kept inside the image's edge,
#: the facing limit narrowed, the range shortened, and a gap kept from walls and tall furniture
#: by the line of sight.
IMAGE_MARGIN = math.radians(1.5)
FACING_MARGIN = math.radians(10.0)
RANGE_MARGIN = 0.3
SIGHT_GAP = 0.05
#: The radius of a person's body as the simulator draws it (`sim_bridge.scene` takes it from
#: here), and as an occluder of the line of sight, with the sight gap.
PERSON_BODY_RADIUS = 0.22
PERSON_OCCLUDER_RADIUS = PERSON_BODY_RADIUS + SIGHT_GAP


@dataclass(frozen=True)
class View:
    """Where the robot looks from: its base pose and the head's pan (radians, positive left)."""

    pose: Pose2D
    pan: float = 0.0


def eye(pose: Pose2D) -> Point3:
    """The camera's position for a robot base pose."""
    return (pose.x - CAMERA_BEHIND * math.cos(pose.yaw), pose.y - CAMERA_BEHIND * math.sin(pose.yaw), CAMERA_HEIGHT)


def clamp_pan(pan: float) -> float:
    return max(-PAN_LIMIT, min(PAN_LIMIT, pan))


def scan_pans(pan: float) -> tuple[float, ...]:
    """The pans a people search renders from a head pointing at ``pan`` (at the joint limit
    the head stops there, so two frames may look the same way)."""
    return tuple(clamp_pan(pan + offset) for offset in PEOPLE_SCAN)


def in_image(pose: Pose2D, pan: float, tilt: float, point: Point3, margin: float = IMAGE_MARGIN) -> bool:
    """Whether ``point`` projects into the image of the camera on ``pose`` with the head at
    ``pan`` and ``tilt`` (radians down), at least ``margin`` inside its edges."""
    ex, ey, ez = eye(pose)
    yaw = pose.yaw + pan
    vx, vy, vz = point[0] - ex, point[1] - ey, point[2] - ez
    ct, st, cy, sy = math.cos(tilt), math.sin(tilt), math.cos(yaw), math.sin(yaw)
    depth = vx * ct * cy + vy * ct * sy - vz * st
    if depth <= 1e-6:
        return False
    left = -vx * sy + vy * cy
    up = vx * st * cy + vy * st * sy + vz * ct
    return (abs(math.atan2(left, depth)) <= HALF_FOV_H - margin
            and abs(math.atan2(up, depth)) <= HALF_FOV_V - margin)


@dataclass(frozen=True)
class _Occluders:
    """The map's occluders: wall segments (doors open) and furniture as (footprint, height)."""

    walls: tuple[tuple[Point, Point], ...]
    furniture: tuple[tuple[tuple[Point, ...], float], ...]
    #: Where the arena's people in the scene (and the operator) stand.
    people: tuple[Point, ...] = ()


def _occluders(arena: Arena) -> _Occluders:
    def build() -> _Occluders:
        walls = tuple((w.start, w.end) for w in wall_segments(arena))
        grown = tuple((geometry.footprint(loc.center, (loc.size[0] + 2 * SIGHT_GAP, loc.size[1] + 2 * SIGHT_GAP),
                                          loc.yaw), loc.height) for loc in arena.locations.values())
        people = tuple(p.pose.point for p in arena.people.values() if p.present) + (arena.operator_pose.point,)
        return _Occluders(walls, grown, people)
    return per_arena(arena, "camera.occluders", build)


def clear_line(arena: Arena, start: Point3, end: Point3) -> bool:
    """Whether the straight line from ``start`` to ``end`` misses every wall (walls stand
    higher than the camera and any face) and passes above every piece of furniture it crosses."""
    occ = _occluders(arena)
    a, b = (start[0], start[1]), (end[0], end[1])
    reach = WALL_HALF_THICKNESS + SIGHT_GAP
    lo_x, hi_x = min(a[0], b[0]) - reach, max(a[0], b[0]) + reach
    lo_y, hi_y = min(a[1], b[1]) - reach, max(a[1], b[1]) + reach
    for p, q in occ.walls:
        if max(p[0], q[0]) < lo_x or min(p[0], q[0]) > hi_x or max(p[1], q[1]) < lo_y or min(p[1], q[1]) > hi_y:
            continue
        if _segments_distance(a, b, p, q) < reach:
            return False
    low = min(start[2], end[2])
    for polygon, height in occ.furniture:
        if height <= low:
            continue  # the line runs above it all the way
        span = _clip(a, b, polygon)
        if span is None:
            continue
        z0 = start[2] + span[0] * (end[2] - start[2])
        z1 = start[2] + span[1] * (end[2] - start[2])
        if min(z0, z1) < height:
            return False
    return True


def sees_point(arena: Arena, view: View, point: Point3, tilt: float = 0.0, reach: float = OBJECT_RANGE) -> bool:
    """Whether ``point`` (an object) is in one frame from ``view``: in the image, within
    ``reach`` of the eye and not hidden by a wall or by furniture."""
    e = eye(view.pose)
    return (math.dist(e, point) <= reach - RANGE_MARGIN and in_image(view.pose, view.pan, tilt, point)
            and clear_line(arena, e, point))


def faces_camera(person: Pose2D, camera: Point3, margin: float = FACING_MARGIN) -> bool:
    """Whether a person standing at ``person`` (heading = where they face) shows their face
    to a camera at ``camera``."""
    towards = math.atan2(camera[1] - person.y, camera[0] - person.x)
    return geometry.angle_difference(towards, person.yaw) < FACE_TURN_LIMIT - margin


def sees_face(arena: Arena, view: View, person: Pose2D, face_height: float = FACE_HEIGHT["standing"],
              tilt: float = PEOPLE_TILT) -> bool:
    """Whether one frame from ``view`` shows the face of a person standing at ``person``: the
    head's centre in the image (so most of the head shows), within face range, unoccluded,
    and the person facing the camera (the simulator's "face visible")."""
    return _shows_face(arena, view.pose, (view.pan,), person, face_height, tilt)


def scan_sees_face(arena: Arena, view: View, person: Pose2D, face_height: float = FACE_HEIGHT["standing"]) -> bool:
    """Whether a people search from ``view`` (the head's pan the scan starts at) shows the
    person's face in one of its frames."""
    return _shows_face(arena, view.pose, scan_pans(view.pan), person, face_height, PEOPLE_TILT)


def looking_round_sees_face(arena: Arena, pose: Pose2D, person: Pose2D,
                            face_height: float = FACE_HEIGHT["standing"]) -> bool:
    """Whether the robot on ``pose`` sees the person's face in a people search ahead or after
    one of its `HEAD_TURNS`."""
    pans = tuple(p for pan in (0.0, *HEAD_TURNS) for p in scan_pans(pan))
    return _shows_face(arena, pose, pans, person, face_height, PEOPLE_TILT)


def _shows_face(arena: Arena, pose: Pose2D, pans: tuple[float, ...], person: Pose2D, face_height: float,
                tilt: float) -> bool:
    e = eye(pose)
    head = (person.x, person.y, face_height)
    if math.dist(e, head) > FACE_RANGE - RANGE_MARGIN or not faces_camera(person, e):
        return False
    # the eye does not move with the pan: one line of sight serves every frame
    return any(in_image(pose, pan, tilt, head) for pan in pans) and clear_line(arena, e, head) \
        and not hidden_by_people(arena, e, person.point)


def hidden_by_people(arena: Arena, eye_at: Point3, target: Point) -> bool:
    """Whether one of the arena's people in the scene stands in the line of sight from the eye
    to ``target`` (people stand taller than the camera and any face; whoever stands at the
    target itself is the person looked at)."""
    a = (eye_at[0], eye_at[1])
    for who in _occluders(arena).people:
        if math.dist(who, target) < 2 * PERSON_OCCLUDER_RADIUS:
            continue
        if geometry.segment_distance(who, a, target) < PERSON_OCCLUDER_RADIUS:
            return True
    return False


def _cross(o: Point, a: Point, b: Point) -> float:
    return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])


def _segments_distance(a: Point, b: Point, p: Point, q: Point) -> float:
    """Distance between the segments a-b and p-q (0 when they cross)."""
    d1, d2 = _cross(p, q, a), _cross(p, q, b)
    d3, d4 = _cross(a, b, p), _cross(a, b, q)
    if ((d1 > 0) != (d2 > 0)) and ((d3 > 0) != (d4 > 0)) and d1 != 0 and d2 != 0 and d3 != 0 and d4 != 0:
        return 0.0
    return min(geometry.segment_distance(a, p, q), geometry.segment_distance(b, p, q),
               geometry.segment_distance(p, a, b), geometry.segment_distance(q, a, b))


def _clip(a: Point, b: Point, polygon: tuple[Point, ...]) -> tuple[float, float] | None:
    """The part [t0, t1] of the segment a + t (b - a), t in [0, 1], inside a convex polygon
    (counter-clockwise), or None when it misses it (Cyrus-Beck)."""
    t0, t1 = 0.0, 1.0
    dx, dy = b[0] - a[0], b[1] - a[1]
    n = len(polygon)
    for i in range(n):
        p, q = polygon[i], polygon[(i + 1) % n]
        # inside is to the left of p->q: cross(q - p, x - p) >= 0
        ex, ey = q[0] - p[0], q[1] - p[1]
        num = ex * (a[1] - p[1]) - ey * (a[0] - p[0])
        den = ex * dy - ey * dx
        if abs(den) < 1e-12:
            if num < 0:
                return None
            continue
        t = -num / den
        if den > 0:
            t0 = max(t0, t)
        else:
            t1 = min(t1, t)
        if t0 > t1:
            return None
    return t0, t1
