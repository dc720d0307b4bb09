"""The fixed values that describe people and compare objects: postures, gestures, clothes
(colour and garment) and the comparisons "the biggest", "the heaviest" ...

They are facts of the world, the same in every arena (the 2024-2026 GPSR command set fixes
them), so they are enums here rather than words an arena file defines. Each value is its
canonical name (lower case, words joined by `_`: `raising_left_arm`), the form every task
list, belief and arena field uses. How commands SAY them ("person raising their left arm",
"pointing to the left", "jackets") is the interpretation lexicon's business, not this module's.

`comparison_key` and `extreme_object` say which object wins a comparison, from what an arena
file already gives every object: its `shape`, `size` and `mass`.
"""

from __future__ import annotations

import math
import re
from collections.abc import Iterable
from dataclasses import dataclass
from enum import StrEnum
from typing import Protocol, TypeVar

__all__ = ["GESTURE_PHRASES", "Clothes", "Colour", "Comparison", "Garment", "Gesture", "Measured", "Posture",
           "comparison_key", "extreme_object", "horizontal_width", "parse_value", "volume"]


class Posture(StrEnum):
    """How a person holds their body (the command set's "pose")."""

    STANDING = "standing"
    SITTING = "sitting"
    LYING = "lying"


class Gesture(StrEnum):
    """What a person does with their arms: what the robot can tell them apart by."""

    WAVING = "waving"
    RAISING_LEFT_ARM = "raising_left_arm"
    RAISING_RIGHT_ARM = "raising_right_arm"
    POINTING_LEFT = "pointing_left"
    POINTING_RIGHT = "pointing_right"


#: How the robot says a gesture in a sentence ("The person at the desk is raising their left
#: arm."): its own words, one for each value, not the many wordings commands use.
GESTURE_PHRASES: dict[Gesture, str] = {
    Gesture.WAVING: "waving", Gesture.RAISING_LEFT_ARM: "raising their left arm",
    Gesture.RAISING_RIGHT_ARM: "raising their right arm", Gesture.POINTING_LEFT: "pointing to the left",
    Gesture.POINTING_RIGHT: "pointing to the right"}


class Colour(StrEnum):
    """The colour of a person's garment."""

    BLUE = "blue"
    YELLOW = "yellow"
    BLACK = "black"
    WHITE = "white"
    RED = "red"
    ORANGE = "orange"
    GRAY = "gray"


class Garment(StrEnum):
    """The garment whose colour describes a person (one garment: the one on top)."""

    T_SHIRT = "t_shirt"
    SHIRT = "shirt"
    BLOUSE = "blouse"
    SWEATER = "sweater"
    COAT = "coat"
    JACKET = "jacket"


class Comparison(StrEnum):
    """Which object of several a command asks for; `comparison_key` says how each is judged."""

    BIGGEST = "biggest"
    LARGEST = "largest"
    SMALLEST = "smallest"
    HEAVIEST = "heaviest"
    LIGHTEST = "lightest"
    THINNEST = "thinnest"


@dataclass(frozen=True)
class Clothes:
    """What a person wears, as far as describing them goes: a colour and a garment
    (`red jacket`)."""

    colour: Colour
    garment: Garment


E = TypeVar("E", bound=StrEnum)


def parse_value(kind: type[E], written: str) -> E | None:
    """The value of `kind` a text names, written any way (`raising left arm`,
    `Raising_Left_Arm`, `t-shirt`), or None if it names none. Only the canonical values
    themselves, not other wordings: the arena format reads its fields with this."""
    key = "_".join(w for w in re.split(r"[\s_\-]+", written.strip().lower()) if w)
    try:
        return kind(key)
    except ValueError:
        return None


class Measured(Protocol):
    """What a comparison reads of an object (an arena's `ObjectSpec` has it): its shape (box,
    cylinder or sphere), its size x, y, z in metres (z up) and its mass in kg."""

    @property
    def name(self) -> str: ...

    @property
    def shape(self) -> str: ...

    @property
    def size(self) -> tuple[float, float, float]: ...

    @property
    def mass(self) -> float: ...


def volume(obj: Measured) -> float:
    """The object's volume in m³ by its shape, as the arena format reads `size`: a box is x by y
    by z; a cylinder is x across and z high (y unused); a sphere's diameter is the largest of
    the three."""
    x, y, z = obj.size
    if obj.shape == "cylinder":
        return math.pi * (x / 2) ** 2 * z
    if obj.shape == "sphere":
        return math.pi / 6 * max(x, y, z) ** 3
    return x * y * z


def horizontal_width(obj: Measured) -> float:
    """How thin the object is, standing as it stands in the scene: its narrowest extent across
    the floor. A box's smaller of x and y; a cylinder's diameter x; a sphere's diameter. Its
    height does not count: a flat plate is not thin, a narrow bottle is."""
    x, y, z = obj.size
    if obj.shape == "cylinder":
        return x
    if obj.shape == "sphere":
        return max(x, y, z)
    return min(x, y)


def comparison_key(comparison: Comparison | str, obj: Measured) -> float:
    """The object's score for a comparison: the object with the HIGHEST key wins.

    - biggest, largest: the largest volume (`volume`);
    - smallest: the smallest volume (the key is minus the volume);
    - heaviest: the largest mass; lightest: the smallest mass (minus the mass);
    - thinnest: the smallest horizontal width (minus `horizontal_width`).

    Raises ValueError for a text that is no comparison."""
    which = Comparison(comparison)
    if which in (Comparison.BIGGEST, Comparison.LARGEST):
        return volume(obj)
    if which is Comparison.SMALLEST:
        return -volume(obj)
    if which is Comparison.HEAVIEST:
        return obj.mass
    if which is Comparison.LIGHTEST:
        return -obj.mass
    return -horizontal_width(obj)


M = TypeVar("M", bound=Measured)


def extreme_object(comparison: Comparison | str, objects: Iterable[M]) -> M | None:
    """The object that wins the comparison (highest `comparison_key`), None if there is none.
    Ties go to the first name in alphabetical order, so the answer never depends on the order
    the objects come in."""
    best: M | None = None
    for obj in objects:
        if best is None:
            best = obj
            continue
        key, best_key = comparison_key(comparison, obj), comparison_key(comparison, best)
        if key > best_key or (key == best_key and obj.name < best.name):
            best = obj
    return best
