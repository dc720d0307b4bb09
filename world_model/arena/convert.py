"""Converters from parsed YAML values to the model's typed values (numbers, names, points,
poses, sizes, outlines). Each either returns the value or raises `FieldProblem` with what
is wrong with it in a person's words; the loader turns that into a line naming the entry and
the field, so one bad value never stops the rest of the file being checked.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from enum import StrEnum
from typing import Any, TypeVar

from world_model.arena.model import OUTSIDE, Pose2D, canonical
from world_model.attributes import Clothes, Colour, Garment, parse_value
from world_model.geometry import Point

E = TypeVar("E", bound=StrEnum)


class FieldProblem(Exception):
    """One problem in one field; collected by the loader."""


def value_kind(value: Any) -> str:
    """What a value is, as a message says it: "a mapping", "text", "nothing", ..."""
    return {dict: "a mapping", list: "a list", str: "text", bool: "true/false", int: "a number",
            float: "a number", type(None): "nothing"}.get(type(value), type(value).__name__)


def as_string(value: Any) -> str:
    if not isinstance(value, str):
        raise FieldProblem(f"must be text, not {value_kind(value)}")
    return value


def as_text(value: Any) -> str:
    if isinstance(value, bool) or not isinstance(value, (str, int, float)):
        raise FieldProblem(f"must be text, not {value_kind(value)}")
    return str(value)


def as_name(value: Any) -> str:
    if not isinstance(value, str) or not value.strip():
        raise FieldProblem(f"must be a name, not {value_kind(value)}")
    return canonical(value)


def as_string_list(value: Any) -> list[str]:
    if not isinstance(value, list) or not all(isinstance(v, str) for v in value):
        raise FieldProblem(f"must be a list of words, not {value_kind(value)}")
    return list(value)


def as_mapping(value: Any) -> dict[str, Any]:
    if not isinstance(value, dict):
        raise FieldProblem(f"must be a mapping, not {value_kind(value)}")
    return value


def as_number(value: Any) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise FieldProblem(f"must be a number, not {value_kind(value)} ({value!r})")
    return float(value)


def as_positive(value: Any) -> float:
    number = as_number(value)
    if number <= 0:
        raise FieldProblem(f"must be greater than 0, not {number}")
    return number


def as_non_negative(value: Any) -> float:
    number = as_number(value)
    if number < 0:
        raise FieldProblem(f"must not be negative, not {number}")
    return number


def as_bool(value: Any) -> bool:
    if not isinstance(value, bool):
        raise FieldProblem(f"must be true or false, not {value_kind(value)} ({value!r})")
    return value


def one_of(options: tuple[str, ...]) -> Callable[[Any], str]:
    def convert(value: Any) -> str:
        if not isinstance(value, str) or value.strip().lower() not in options:
            raise FieldProblem(f"must be one of {', '.join(options)}, not {value!r}")
        return value.strip().lower()
    return convert


def fixed_value(kind: type[E]) -> Callable[[Any], E]:
    """A converter to one of the fixed values of `kind` (`world_model.attributes`), written
    either way (`raising left arm` or `raising_left_arm`)."""
    def convert(value: Any) -> E:
        found = parse_value(kind, value) if isinstance(value, str) else None
        if found is None:
            raise FieldProblem(f"must be one of {', '.join(kind)} (written with spaces or '_'), not {value!r}")
        return found
    return convert


def as_clothes(value: Any) -> Clothes:
    """A person's clothes: `{colour: <Colour>, garment: <Garment>}`, both required."""
    if not isinstance(value, dict):
        raise FieldProblem(f"must be a mapping {{colour: ..., garment: ...}}, not {value_kind(value)}")
    unknown = sorted(str(k) for k in value if k not in ("colour", "garment"))
    if unknown:
        raise FieldProblem(f"unknown field '{unknown[0]}' (known: colour, garment)")
    parts = []
    for key, kind in (("colour", Colour), ("garment", Garment)):
        if value.get(key) is None:
            raise FieldProblem(f"its {key} is missing (clothes are {{colour: ..., garment: ...}})")
        try:
            parts.append(fixed_value(kind)(value[key]))
        except FieldProblem as exc:
            raise FieldProblem(f"its {key} {exc}") from None
    colour, garment = parts
    assert isinstance(colour, Colour) and isinstance(garment, Garment)
    return Clothes(colour, garment)


def as_phrase(value: Any) -> str:
    """A word or phrase that names something (`soft drink`), canonical (`soft_drink`)."""
    if not isinstance(value, str) or not canonical(value):
        raise FieldProblem(f"must be a word or phrase, not {value_kind(value)} ({value!r})")
    return canonical(value)


def as_numbers(value: Any, count: tuple[int, ...], what: str) -> tuple[float, ...]:
    if not isinstance(value, (list, tuple)) or len(value) not in count:
        raise FieldProblem(f"must be {what}, not {value_kind(value)} ({value!r})")
    try:
        return tuple(as_number(v) for v in value)
    except FieldProblem:
        raise FieldProblem(f"must be {what} (numbers), not {value!r}") from None


def as_point(value: Any) -> Point:
    x, y = as_numbers(value, (2,), "a point [x, y]")
    return (x, y)


def as_size2(value: Any) -> tuple[float, float]:
    w, d = as_numbers(value, (2,), "a size [width, depth]")
    if w <= 0 or d <= 0:
        raise FieldProblem(f"must be positive, not {value!r}")
    return (w, d)


def as_size3(value: Any) -> tuple[float, float, float]:
    x, y, z = as_numbers(value, (3,), "a size [x, y, z]")
    if min(x, y, z) <= 0:
        raise FieldProblem(f"must be positive, not {value!r}")
    return (x, y, z)


def as_pose(value: Any) -> Pose2D:
    if isinstance(value, dict):
        unknown = set(value) - {"x", "y", "yaw"}
        if unknown or "x" not in value or "y" not in value:
            raise FieldProblem(f"must be a pose {{x, y, yaw}} or [x, y, yaw], not {value!r}")
        return Pose2D(as_number(value["x"]), as_number(value["y"]), as_number(value.get("yaw", 0.0)))
    numbers = as_numbers(value, (2, 3), "a pose [x, y] or [x, y, yaw]")
    return Pose2D(*numbers)


def as_pose_list(value: Any) -> tuple[Pose2D, ...]:
    if not isinstance(value, list):
        raise FieldProblem(f"must be a list of poses, not {value_kind(value)}")
    return tuple(as_pose(v) for v in value)


def as_polygon(value: Any) -> tuple[Point, ...]:
    if not isinstance(value, list) or len(value) < 3:
        raise FieldProblem("must be a list of at least three points [x, y]")
    return tuple(as_point(v) for v in value)


def as_name_pair(value: Any) -> tuple[str, str]:
    if not isinstance(value, list) or len(value) != 2:
        raise FieldProblem(f"must be two room names [a, b] ('{OUTSIDE}' allowed), not {value!r}")
    a, b = (as_name(v) for v in value)
    return (a, b)
