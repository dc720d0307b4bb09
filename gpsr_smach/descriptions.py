"""A person's description as a task says it (the words after the place of ``find-object man
PLACE ...``: a gesture, a posture, or a colour and a garment) and as the robot says it back.

Pure functions of the words (no ROS, no states): the builders, the plan explanation and the
counting sentences read the same description.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from gpsr_smach.errors import CompileError
from world_model.attributes import Colour, Garment, Gesture, Posture, parse_value
from world_model.queries import clothes_phrase

#: The parts of a person's description, each with the values that say it.
DESCRIPTION_KINDS: tuple[tuple[str, Any], ...] = (
    ("gesture", Gesture), ("posture", Posture), ("colour", Colour), ("garment", Garment))
#: 2016's wording of two gestures, which the person search knows by their 2024 values.
OLD_GESTURES = {"rising_left_arm": Gesture.RAISING_LEFT_ARM, "rising_right_arm": Gesture.RAISING_RIGHT_ARM}


def description_of(words: tuple[str, ...]) -> dict[str, str]:
    """What a person is searched by (the words after the place of ``find-object man PLACE
    ...``): ``{"gesture": "waving"}``, ``{"colour": "red", "garment": "jacket"}``. Raises
    `CompileError` for a word that is no gesture, posture, colour or garment."""
    out: dict[str, str] = {}
    for word in words:
        value = OLD_GESTURES.get(word)
        key = "gesture" if value is not None else ""
        for kind_key, kind in DESCRIPTION_KINDS:
            if value is None and (value := parse_value(kind, word)) is not None:
                key = kind_key
        if value is None:
            raise CompileError(f"I cannot look for a person by {word.replace('_', ' ')}")
        out[key] = str(value)
    return out


def people_words(description: Mapping[str, str]) -> tuple[str, str]:
    """How one and many people of a description are said: ("person who is sitting", "people
    who are sitting"), ("person wearing a red jacket", "people wearing red jackets")."""
    states = " and ".join(description[k].replace("_", " ") for k in ("posture", "gesture") if k in description)
    one, many = "person", "people"
    if states:
        one, many = f"{one} who is {states}", f"{many} who are {states}"
    if "garment" in description:
        one, many = f"{one} wearing {clothes_phrase(description)}", \
            f"{many} wearing {clothes_phrase(description, plural=True)}"
    return one, many
