"""What the camera can tell of a person from the pixels alone: posture, gesture, the colour and
the garment of their clothes.

`judge` reads one frame: the rendered RGB, the depth (put back into map points) and the
per-link segmentation mask of one body. The mask names the body's parts by the fixed link
layout of `sim_bridge.bodies` (as a part-segmenting person detector would), never what the
person is: nothing here reads a `PersonState`, an arena spec or any label.

- posture: the height of the head's points (standing above 1.35 m, sitting above 0.8 m,
  else lying); without the head, the height of the torso's top;
- gesture: per arm, whether its points reach above the torso's top along the body's axis
  (raised) or far out from it (pointing); one frame never says waving: `combine` calls a
  raised forearm that turned (its long axis, which no change of view turns) between frames
  waving (frames a whole wave apart see it alike);
- colour: the torso's median RGB; chromatic colours by their chromaticity (RGB over its
  maximum, which TinyRenderer's shading scales away), white, gray and black by brightness,
  with thresholds between the measured ranges (white 0.57-0.73, gray 0.30-0.38, black about
  0.05 of full scale over every facing);
- garment: coat tails show all round; an open front (jacket, coat) and a collar (shirt,
  blouse) only from the front; sleeves by how much of the forearms the sleeve covers. So
  from behind a shirt passes for a sweater and a blouse for a t-shirt.
"""

from __future__ import annotations

import math
from collections import Counter
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from itertools import combinations
from typing import TypeVar

import numpy as np

from sim_bridge import bodies
from sim_bridge.perception import Frame
from sim_bridge.scene import CLOTHES_RGBA
from world_model.attributes import Colour, Garment, Gesture, Posture

Vec3 = tuple[float, float, float]

#: Fewer pixels than this of a body: too little to judge anything.
MIN_PIXELS = 40
#: Pixels of a part needed to count it as seen (head, torso, arm, garment cue).
HEAD_PIXELS, TORSO_PIXELS, ARM_PIXELS, CUE_PIXELS = 8, 15, 4, 3
#: Head heights (m) between the postures, and torso tops without a head in view.
STANDING_HEAD, SITTING_HEAD = 1.35, 0.8
STANDING_TORSO, SITTING_TORSO = 1.2, 0.8
#: An arm is raised when it reaches this far past the torso's top along the body's axis, and
#: points when it reaches this far out from the axis.
RAISED_BY, POINTING_OUT = 0.12, 0.5
#: A share of sleeve in the forearms' pixels above this: long sleeves.
LONG_SLEEVE_SHARE = 0.35
#: A raised forearm that turned this far (radians) between frames is waving (seen from
#: elsewhere, a still one turns by less than 4 degrees; a wave swings it by up to 90).
WAVE_TURN = math.radians(7.0)
#: Colour thresholds (brightness = the largest channel, 0..1; saturation = (max-min)/max).
ACHROMATIC_SATURATION = 0.35
BLACK_BELOW, GRAY_BELOW = 0.17, 0.47
_CHROMATIC = (Colour.BLUE, Colour.YELLOW, Colour.RED, Colour.ORANGE)


@dataclass(frozen=True)
class PersonLooks:
    """What one frame (or several, `combine`) shows of one person."""

    posture: Posture | None      # None: not enough of the body seen to judge
    gesture: Gesture | None      # None: arms down or not judged; WAVING only from >= 2 frames
    colour: Colour | None
    garment: Garment | None
    from_front: bool             # the face side was in view (front-only cues could be seen)
    position: Vec3               # centre of the person's visible points, map frame, from depth
    #                              (the median of those not on the arms)
    pixels: int
    #: The centre of the head's visible points (map frame), None when it is hardly seen: the
    #: head is above the person's spot in every posture (`sim_bridge.bodies`).
    head: Vec3 | None = None
    #: The top of each raised arm (left, right) relative to the torso's centre, map frame.
    raised_hands: tuple[Vec3 | None, Vec3 | None] = (None, None)
    #: The direction (a unit vector, map frame) of each raised forearm, elbow to hand; what
    #: `combine` compares (no change of view turns it).
    raised_forearms: tuple[Vec3 | None, Vec3 | None] = (None, None)


def judge(frame: Frame, body: int) -> PersonLooks | None:
    """What one frame shows of the person drawn as ``body``; None if it shows too little (an
    arm alone, the body beside the image, among it)."""
    mask = frame.mask
    rows, cols = np.nonzero((mask >= 0) & ((mask & ((1 << 24) - 1)) == body))
    if len(rows) < MIN_PIXELS:
        return None
    links = (mask[rows, cols] >> 24) - 1
    points = frame.points(rows, cols)

    h, w = mask.shape
    inside = (rows > 0) & (rows < h - 1) & (cols > 0) & (cols < w - 1)

    def part(*which: int, whole: bool = False) -> np.ndarray:
        """The points of some links; with ``whole``, none unless all of them are in the image."""
        chosen = np.isin(links, which)
        return points[:0] if whole and not np.all(inside[chosen]) else points[chosen]

    head, torso = part(*bodies.HEAD_LINKS), part(bodies.TORSO)
    face, hair = int(np.sum(links == bodies.FACE)), int(np.sum(links == bodies.HAIR))
    posture = _posture(head, torso, touches_top=bool(np.any(rows == 0)))
    gesture, raised = _gesture(posture, head, torso, part)
    left, right = raised.get("left"), raised.get("right")
    torso_rgb = frame.rgb[rows, cols][links == bodies.TORSO]
    colour = colour_of(np.median(torso_rgb.astype(float), axis=0) / 255.0) if len(torso_rgb) >= TORSO_PIXELS else None
    count = Counter(links.tolist())
    # the body's centre, not swayed by arms held out: the median of the other parts' points;
    # an arm held out into view with the body beside the image tells nobody's place
    arms = np.isin(links, [k for links_ in bodies.ARM_LINKS.values() for k in links_])
    if np.sum(~arms) < MIN_PIXELS // 2:
        return None
    position = np.median(points[~arms], axis=0)
    return PersonLooks(posture, gesture, colour, _garment(count), face >= HEAD_PIXELS // 2 and face > hair,
                       _vec(position), len(rows),
                       _vec(np.median(head, axis=0)) if len(head) >= HEAD_PIXELS else None,
                       (left.tip if left else None, right.tip if right else None),
                       (left.forearm if left else None, right.forearm if right else None))


def _posture(head: np.ndarray, torso: np.ndarray, touches_top: bool) -> Posture | None:
    if len(head) >= HEAD_PIXELS:
        z = float(np.median(head[:, 2]))
        return Posture.STANDING if z > STANDING_HEAD else Posture.SITTING if z > SITTING_HEAD else Posture.LYING
    if len(torso) < TORSO_PIXELS:
        return None
    top = float(np.max(torso[:, 2]))
    if top > STANDING_TORSO:
        return Posture.STANDING
    if touches_top:
        return None   # the torso runs out of the image: its top is not seen
    return Posture.SITTING if top > SITTING_TORSO else Posture.LYING


@dataclass(frozen=True)
class _Arm:
    reach: float                 # past the torso's top, along the body's axis (m)
    out: float                   # farthest from the axis (m)
    tip: Vec3                    # the highest point, relative to the torso's centre
    forearm: Vec3 | None         # the forearm's direction


_NO_ARMS: tuple[Gesture | None, dict[str, _Arm]] = (None, {})


def _gesture(posture: Posture | None, head: np.ndarray, torso: np.ndarray, part: Callable[..., np.ndarray]
             ) -> tuple[Gesture | None, dict[str, _Arm]]:
    """Per arm: raised (past the torso's top along the body's axis) or pointing (far out);
    the gesture and the raised arms."""
    if posture is None or len(torso) < TORSO_PIXELS:
        return _NO_ARMS
    centre = torso.mean(axis=0)
    if posture is Posture.LYING:   # the axis runs (level) from the torso to the head
        if len(head) < HEAD_PIXELS:
            return _NO_ARMS
        axis = head.mean(axis=0) - centre
        axis[2] = 0.0
        if np.linalg.norm(axis) < 0.1:
            return _NO_ARMS
        axis /= np.linalg.norm(axis)
    else:
        axis = np.array([0.0, 0.0, 1.0])
    top = float(np.max((torso - centre) @ axis))
    arms: dict[str, _Arm] = {}
    for side, (upper, fore, sleeve) in bodies.ARM_LINKS.items():
        arm = part(upper, fore, sleeve)
        if len(arm) < ARM_PIXELS:
            continue
        rel = arm - centre
        along = rel @ axis
        out = np.linalg.norm(rel - np.outer(along, axis), axis=1)
        tip = rel[np.argsort(along)[-3:]].mean(axis=0)
        arms[side] = _Arm(float(np.max(along)) - top, float(np.max(out)), _vec(tip),
                          _direction(part(fore, sleeve, whole=True), axis))
    raised = {side: a for side, a in arms.items() if a.reach > RAISED_BY}
    if raised:
        side = max(raised, key=lambda s: raised[s].reach)
        return (Gesture.RAISING_LEFT_ARM if side == "left" else Gesture.RAISING_RIGHT_ARM), raised
    pointing = {side: a for side, a in arms.items() if a.out > POINTING_OUT}
    if pointing:
        side = max(pointing, key=lambda s: pointing[s].out)
        return (Gesture.POINTING_LEFT if side == "left" else Gesture.POINTING_RIGHT), raised
    return None, raised


def _direction(points: np.ndarray, axis: np.ndarray) -> Vec3 | None:
    """The long axis of a forearm's points (the first principal direction), turned along the
    body's axis; None for too few points (or a forearm the image's edge cuts)."""
    if len(points) < 2 * ARM_PIXELS:
        return None
    v = np.linalg.svd(points - points.mean(axis=0), full_matrices=False)[2][0]
    return _vec(v if float(v @ axis) >= 0 else -v)


def colour_of(rgb: np.ndarray) -> Colour:
    """The clothes colour nearest an (already shaded) RGB, each channel 0..1."""
    bright = float(np.max(rgb))
    if bright <= 1e-6 or (bright - float(np.min(rgb))) / bright < ACHROMATIC_SATURATION:
        return Colour.BLACK if bright < BLACK_BELOW else Colour.GRAY if bright < GRAY_BELOW else Colour.WHITE
    chroma = rgb / bright

    def distance(c: Colour) -> float:
        ref = np.asarray(CLOTHES_RGBA[c][:3])
        return float(np.linalg.norm(chroma - ref / np.max(ref)))

    return min(_CHROMATIC, key=distance)


def _garment(count: Counter[int]) -> Garment | None:
    if sum(count[k] for k in bodies.TAIL_LINKS) >= CUE_PIXELS:
        return Garment.COAT
    if count[bodies.OPEN_FRONT] >= CUE_PIXELS:
        return Garment.JACKET
    sleeve = count[bodies.LEFT_SLEEVE] + count[bodies.RIGHT_SLEEVE]
    forearm = sleeve + count[bodies.LEFT_FORE] + count[bodies.RIGHT_FORE]
    if forearm < ARM_PIXELS:
        return None
    long_sleeves = sleeve / forearm > LONG_SLEEVE_SHARE
    if count[bodies.COLLAR] >= CUE_PIXELS:
        return Garment.SHIRT if long_sleeves else Garment.BLOUSE
    return Garment.SWEATER if long_sleeves else Garment.T_SHIRT


def combine(looks: Sequence[PersonLooks]) -> PersonLooks | None:
    """One person over several frames: a raised hand that moved between frames is WAVING, one
    that did not is RAISING_*; the other values by a vote weighted by pixels (the garment from
    the frames that saw the front, if any did)."""
    if not looks:
        return None
    best = max(looks, key=lambda lk: lk.pixels)
    gesture = _vote([lk.gesture for lk in looks], looks)
    for side in (0, 1):
        forearms = [f for f in (lk.raised_forearms[side] for lk in looks) if f is not None]
        if any(_angle(a, b) > WAVE_TURN for a, b in combinations(forearms, 2)):
            gesture = Gesture.WAVING
    front = [lk for lk in looks if lk.from_front] or list(looks)
    return PersonLooks(_vote([lk.posture for lk in looks], looks), gesture, _vote([lk.colour for lk in looks], looks),
                       _vote([lk.garment for lk in front], front), any(lk.from_front for lk in looks),
                       best.position, best.pixels, next((lk.head for lk in looks if lk.head), None), best.raised_hands,
                       best.raised_forearms)


T = TypeVar("T")


def _vote(values: Sequence[T | None], looks: Sequence[PersonLooks]) -> T | None:
    weights: Counter[T] = Counter()
    for value, lk in zip(values, looks, strict=True):
        if value is not None:
            weights[value] += lk.pixels
    return weights.most_common(1)[0][0] if weights else None


def _vec(v: np.ndarray) -> Vec3:
    return (float(v[0]), float(v[1]), float(v[2]))


def _angle(a: Vec3, b: Vec3) -> float:
    return math.acos(max(-1.0, min(1.0, float(np.dot(a, b)))))
