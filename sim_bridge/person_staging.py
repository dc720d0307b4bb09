"""How a staging puts one person into the scene: where (`at`), and optionally how they look
(posture, gesture, clothes), whether the robot knows their face, and how they walk when the
robot guides them (their pace, and after how many sim seconds of guiding they stop).

One parser for both forms a staging comes in:

- a scenario's ``staging.people`` mapping: ``name: place`` or ``name: {at: place, posture:
  sitting, gesture: waving, clothes: red jacket | {colour: red, garment: jacket}, known:
  false, pace: 0.4, stops_after: 6, after_met: living_room}``;
- the Stage service's strings: ``"name=place"``, optionally followed by ``;key=value`` pairs
  (``"anna=kitchen;posture=lying;gesture=waving;clothes=red jacket;known=false;pace=0.5;
  stops_after=4"``).

Every bad value raises `PersonStagingError` naming the person and the key.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

from world_model.attributes import Clothes, Colour, Garment, Gesture, Posture, parse_value

#: The keys of a person's staging besides `at`.
LOOK_KEYS = ("posture", "gesture", "clothes", "known", "pace", "stops_after", "after_met")
KEYS = ("at", *LOOK_KEYS)
#: What a gesture is set to for arms hanging down.
NO_GESTURE = "none"


class PersonStagingError(ValueError):
    """A bad person staging; the message names the person and the key."""


@dataclass(frozen=True)
class PersonStaging:
    """One person's staging. ``at``: a place (room, placement, beacon, door, waiting_pose,
    "x,y[,yaw]") or "absent"; "" keeps them where they are. Every other field None keeps
    what the person has; ``gesture`` "" puts the arms down. ``pace``: walking speed (m/s)
    while guided; ``stops_after``: sim seconds of guiding (counted over the guides since the
    staging) after which they stop once, until the next guide asks them along again.
    ``after_met``: a place they walk to once the robot has met them (learnt their face), as
    "meet Anna at the dining table, then find her in the living room" presumes."""

    at: str = ""
    posture: Posture | None = None
    gesture: Gesture | str | None = None  # a Gesture, "" for none, None to keep
    clothes: Clothes | None = None
    known: bool | None = None
    pace: float | None = None
    stops_after: float | None = None
    after_met: str | None = None

    @property
    def guided_style(self) -> bool:
        """Whether the staging sets how the person walks when guided."""
        return self.pace is not None or self.stops_after is not None


def parse_person(raw: Any, where: str) -> PersonStaging:
    """A person's staging from a scenario's value: a place string (which may carry
    ``;key=value`` pairs) or a mapping with ``at`` and the keys of `LOOK_KEYS`."""
    if isinstance(raw, PersonStaging):
        return raw
    if isinstance(raw, dict):
        unknown = sorted(str(k) for k in raw if k not in KEYS)
        if unknown:
            raise PersonStagingError(f"{where}: unknown key(s) {unknown}; known: {', '.join(KEYS)}")
        return _build({str(k): v for k, v in raw.items()}, where)
    if raw is None or isinstance(raw, bool | list):
        raise PersonStagingError(f"{where}: expected a place or a mapping {{at: place, ...}}, got {raw!r}")
    text = str(raw)
    place, *pairs = text.split(";")
    fields: dict[str, Any] = {"at": place.strip()}
    for pair in pairs:
        if not pair.strip():
            continue
        if "=" not in pair:
            raise PersonStagingError(f"{where}: expected 'key=value' after ';', got {pair.strip()!r}")
        key, value = (s.strip() for s in pair.split("=", 1))
        if key not in LOOK_KEYS:
            raise PersonStagingError(f"{where}: unknown key {key!r}; known: {', '.join(LOOK_KEYS)}")
        if key in fields:
            raise PersonStagingError(f"{where}: key {key!r} given twice")
        fields[key] = value
    return _build(fields, where)


def parse_item(item: Any, where: str = "people") -> tuple[str, PersonStaging]:
    """One Stage service string ``"name=place[;key=value...]"``: the name and its staging."""
    if not isinstance(item, str) or "=" not in item.split(";", 1)[0]:
        raise PersonStagingError(f"{where}: expected 'name=place[;key=value...]', got {item!r}")
    name, rest = item.split("=", 1)
    name = name.strip()
    if not name:
        raise PersonStagingError(f"{where}: no name before '=' in {item!r}")
    return name, parse_person(rest, f"{where}.{name}")


def format_item(name: str, staging: PersonStaging) -> str:
    """The Stage service string of a person's staging (`parse_item` reads it back)."""
    parts = [f"{name}={staging.at}"]
    if staging.posture is not None:
        parts.append(f"posture={staging.posture}")
    if staging.gesture is not None:
        parts.append(f"gesture={staging.gesture or NO_GESTURE}")
    if staging.clothes is not None:
        parts.append(f"clothes={staging.clothes.colour} {staging.clothes.garment}")
    if staging.known is not None:
        parts.append(f"known={str(staging.known).lower()}")
    if staging.pace is not None:
        parts.append(f"pace={staging.pace:g}")
    if staging.stops_after is not None:
        parts.append(f"stops_after={staging.stops_after:g}")
    if staging.after_met is not None:
        parts.append(f"after_met={staging.after_met}")
    return ";".join(parts)


def parse_clothes(raw: Any, where: str) -> Clothes:
    """``"red jacket"`` (a colour, then a garment: ``"white t-shirt"``) or ``{colour, garment}``."""
    if isinstance(raw, dict):
        extra = sorted(str(k) for k in raw if k not in ("colour", "garment"))
        if extra or "colour" not in raw or "garment" not in raw:
            raise PersonStagingError(f"{where}: expected {{colour, garment}}, got {raw!r}")
        colour_text, garment_text = str(raw["colour"]), str(raw["garment"])
    elif isinstance(raw, str) and len(raw.split(None, 1)) == 2:
        colour_text, garment_text = raw.split(None, 1)
    else:
        raise PersonStagingError(f"{where}: expected 'colour garment' (e.g. 'red jacket') or "
                                 f"{{colour, garment}}, got {raw!r}")
    colour, garment = parse_value(Colour, colour_text), parse_value(Garment, garment_text)
    if colour is None:
        raise PersonStagingError(f"{where}: unknown colour {colour_text!r}; known: {', '.join(Colour)}")
    if garment is None:
        raise PersonStagingError(f"{where}: unknown garment {garment_text!r}; known: {', '.join(Garment)}")
    return Clothes(colour, garment)


def _build(fields: dict[str, Any], where: str) -> PersonStaging:
    at = fields.get("at", "")
    if not isinstance(at, str):
        raise PersonStagingError(f"{where}.at: expected a place name or 'x,y,yaw', got {at!r}")
    posture: Posture | None = None
    if fields.get("posture") is not None:
        posture = parse_value(Posture, str(fields["posture"]))
        if posture is None:
            raise PersonStagingError(f"{where}.posture: unknown posture {fields['posture']!r}; "
                                     f"known: {', '.join(Posture)}")
    gesture: Gesture | str | None = None
    if "gesture" in fields:
        text = "" if fields["gesture"] is None else str(fields["gesture"])
        if text.strip().lower() in ("", NO_GESTURE):
            gesture = ""
        else:
            gesture = parse_value(Gesture, text)
            if gesture is None:
                raise PersonStagingError(f"{where}.gesture: unknown gesture {text!r}; "
                                         f"known: {', '.join(Gesture)} or {NO_GESTURE}")
    clothes = parse_clothes(fields["clothes"], f"{where}.clothes") if fields.get("clothes") is not None else None
    known = _bool(fields["known"], f"{where}.known") if fields.get("known") is not None else None
    pace = _number(fields["pace"], f"{where}.pace", positive=True) if fields.get("pace") is not None else None
    stops = (_number(fields["stops_after"], f"{where}.stops_after", positive=False)
             if fields.get("stops_after") is not None else None)
    after_met = fields.get("after_met")
    if after_met is not None and (not isinstance(after_met, str) or not after_met.strip()):
        raise PersonStagingError(f"{where}.after_met: expected a place name, got {after_met!r}")
    return PersonStaging(at.strip(), posture, gesture, clothes, known, pace, stops,
                         after_met.strip() if after_met is not None else None)


def _bool(value: Any, where: str) -> bool:
    if isinstance(value, bool):
        return value
    text = str(value).strip().lower()
    if text in ("true", "yes", "1"):
        return True
    if text in ("false", "no", "0"):
        return False
    raise PersonStagingError(f"{where}: expected true or false, got {value!r}")


def _number(value: Any, where: str, positive: bool) -> float:
    if isinstance(value, bool):
        raise PersonStagingError(f"{where}: expected a number, got {value!r}")
    try:
        number = float(value)
    except (TypeError, ValueError):
        raise PersonStagingError(f"{where}: expected a number, got {value!r}") from None
    if not math.isfinite(number) or number < 0 or (positive and number == 0):
        raise PersonStagingError(f"{where}: expected a number {'>' if positive else '>='} 0, got {value!r}")
    return number
