"""Simulated perception: render the head camera with TinyRenderer and decide from the
segmentation mask what is seen.

An object counts as seen when enough of its pixels are in the mask: at least `MIN_PIXELS` and
a fair share of the pixels it would cover unoccluded at that distance, so an object hidden
behind another (or out of view) is not seen, and looking from elsewhere matters. A person is
seen when their body shows; their face (and so their name) only when the head shows and they
face the camera. Nothing here reads positions the camera could not see. The camera's facts
(image size, field of view, recognition ranges, when a face shows) are `world_model.camera`'s,
the ones the executor plans its views with.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pybullet as pb

from sim_bridge.bodies import HEAD_FRONT_AREA, HEAD_LINKS
from sim_bridge.scene import Scene
from world_model.camera import FACE_RANGE, FACE_TURN_LIMIT, FOV_DEG, HEIGHT, OBJECT_RANGE, WIDTH

#: The near clipping plane lies beyond the robot's own head: the eye sits on the tilt joint,
#: 6 cm above the pan cylinder, whose rim (about 6 cm away) otherwise shows as a dark band
#: across the lower part of the view when the head tilts down to a table, hiding what lies
#: behind it (an object on the table seen or not by a pixel or two).
NEAR, FAR = 0.12, 15.0
MIN_PIXELS = 6
#: Share of its unoccluded projected area an object must show to be recognised.
VISIBLE_SHARE = 0.3
PERSON_MIN_PIXELS = 40


@dataclass
class Frame:
    """One rendered camera frame: RGB (H x W x 3, uint8), the segmentation mask (body and
    link per pixel, `pixel_counts`), the depth along the optical axis in metres (H x W) and
    the view and projection matrices (pybullet's, 16 floats, column-major) it was drawn with,
    so `points` can put pixels back into the map."""

    rgb: np.ndarray
    mask: np.ndarray
    eye: tuple[float, float, float]
    depth: np.ndarray
    view: tuple[float, ...]
    proj: tuple[float, ...]

    def points(self, rows: np.ndarray, cols: np.ndarray) -> np.ndarray:
        """The map points (N x 3) the pixels at ``rows``, ``cols`` show (from the depth)."""
        f = focal_pixels()
        d = self.depth[rows, cols]
        h, w = self.depth.shape
        eye_space = np.stack([(cols + 0.5 - w / 2.0) / f * d, -(rows + 0.5 - h / 2.0) / f * d, -d,
                              np.ones_like(d)])
        to_map = np.linalg.inv(np.asarray(self.view, dtype=float).reshape(4, 4).T)
        return (to_map @ eye_space)[:3].T


@dataclass
class Seen:
    """Something perception saw in a frame."""

    kind: str  # "object" | "person"
    name: str
    position: tuple[float, float, float]
    pixels: int
    share: float  # of its expected unoccluded pixel count
    face_visible: bool = False
    distance: float = 0.0


def focal_pixels() -> float:
    return (HEIGHT / 2.0) / math.tan(math.radians(FOV_DEG) / 2.0)


def render(client: int, eye: tuple[float, float, float], target: tuple[float, float, float],
           up: tuple[float, float, float]) -> Frame:
    """Render the camera headless with TinyRenderer: RGB and the segmentation mask."""
    view = pb.computeViewMatrix(eye, target, up, physicsClientId=client)
    proj = pb.computeProjectionMatrixFOV(FOV_DEG, WIDTH / HEIGHT, NEAR, FAR, physicsClientId=client)
    _, _, rgba, buffer, seg = pb.getCameraImage(
        WIDTH, HEIGHT, view, proj, renderer=pb.ER_TINY_RENDERER,
        flags=pb.ER_SEGMENTATION_MASK_OBJECT_AND_LINKINDEX, shadow=0, physicsClientId=client)
    rgb = np.asarray(rgba, dtype=np.uint8).reshape(HEIGHT, WIDTH, 4)[:, :, :3].copy()
    mask = np.asarray(seg, dtype=np.int64).reshape(HEIGHT, WIDTH)
    z = np.asarray(buffer, dtype=float).reshape(HEIGHT, WIDTH)
    depth = FAR * NEAR / (FAR - (FAR - NEAR) * z)
    return Frame(rgb, mask, eye, depth, tuple(view), tuple(proj))


def pixel_counts(mask: np.ndarray) -> dict[tuple[int, int], int]:
    """Pixels per (body, link) in a segmentation mask (link -1 is the base)."""
    valid = mask[mask >= 0]
    values, counts = np.unique(valid, return_counts=True)
    out: dict[tuple[int, int], int] = {}
    for v, n in zip(values.tolist(), counts.tolist(), strict=False):
        body = v & ((1 << 24) - 1)
        link = (v >> 24) - 1
        out[(body, link)] = out.get((body, link), 0) + n
    return out


def analyse(frame: Frame, scene: Scene, now: float) -> list[Seen]:
    """What the frame shows: objects and people, nearest first."""
    counts = pixel_counts(frame.mask)
    by_body: dict[int, dict[int, int]] = {}
    for (body, link), n in counts.items():
        by_body.setdefault(body, {})[link] = n
    f = focal_pixels()
    seen: list[Seen] = []
    ex, ey, ez = frame.eye
    for body, links in by_body.items():
        thing = scene.things.get(body)
        if thing is None:
            continue
        if thing.kind == "object":
            pos, _ = scene.object_pose(thing.name)
            d = math.dist(frame.eye, pos)
            spec = scene.object_specs[thing.name]
            width = max(spec.size[0], spec.size[1])
            expected = max(1.0, width * spec.size[2] * f * f / max(d * d, 1e-6))
            n = links.get(-1, 0)
            share = n / expected
            if n >= MIN_PIXELS and share >= VISIBLE_SHARE and d <= OBJECT_RANGE:
                seen.append(Seen("object", thing.name, pos, n, min(share, 1.0), distance=d))
        elif thing.kind in ("person", "operator"):
            st = scene.people[thing.name]
            if not st.present(now):
                continue
            total = sum(links.values())
            if total < PERSON_MIN_PIXELS:
                continue
            head = st.head_point()
            d = math.dist(frame.eye, head)
            expected_head = HEAD_FRONT_AREA * f * f / max(d * d, 1e-6)
            head_share = sum(links.get(k, 0) for k in HEAD_LINKS) / max(expected_head, 1.0)
            to_camera = math.atan2(ey - st.pose.y, ex - st.pose.x)
            facing = abs((to_camera - st.pose.yaw + math.pi) % (2 * math.pi) - math.pi) < FACE_TURN_LIMIT
            face = head_share >= 0.4 and facing and d <= FACE_RANGE
            seen.append(Seen(thing.kind, thing.name, (st.pose.x, st.pose.y, st.height / 2), total,
                             min(1.0, head_share), face_visible=face, distance=d))
    seen.sort(key=lambda s: s.distance)
    return seen
