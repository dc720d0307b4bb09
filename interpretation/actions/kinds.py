"""The kinds of a task's params, as the records' conditions name them (``when: {first: KIND}``).

One word has several kinds: an umbrella kind (``object``, ``place``, ``person``, ...) that the
older records test, and the arena's own noun type (``category``, ``room``, ``placement``,
...) for a record that must tell them apart ("a snacks" is searched for, "the coke" is
fetched; "in the kitchen" is a room to search, "on the desk" a placement). The compiler
chooses decomposition variants with `param_kinds`, the plan explanation and the skip
announcement their phrases; the interpreter's paraphrase has kinds of its own (the
vocabulary's noun types).

A `Marker` is a literal word of a param that stands for what the command left unsaid and
the robot asks the operator before it starts ("guide Noah from the kitchen to the room":
``ask_operator [room]`` first, then ``guide_person [noah, room]``).
"""

from __future__ import annotations

import enum
from collections.abc import Callable

from world_model.arena import Arena
from world_model.arena.model import POSTURES


class Marker(enum.StrEnum):
    """A param word for something the command did not name, which the robot asks the
    operator for; its value is also the arena noun type of the names that answer it."""

    ROOM = "room"


#: Param words that name a person without naming anyone in particular.
PERSON_WORDS = frozenset({"man", "man_call", "person", "woman", "operator", "me"})
#: The param word for where the command was given ("bring it to me").
COMMAND_POSITION = "current_loc"
#: The param word for the way out of the home ("guide him to the exit"): its entrance door.
EXIT = "exit"

#: The umbrella kind of each arena noun type (`Arena.kind_of`).
_UMBRELLA = {"room": "place", "placement": "place", "beacon": "place", "door": "place",
             "object": "object", "category": "object", "person": "person"}
_MARKERS = frozenset(m.value for m in Marker)
_POSTURES = frozenset(POSTURES)


def word_kinds(arena: Arena, word: str) -> frozenset[str]:
    """Every kind of a param word: ``current_loc``; ``person`` (an arena person or a person
    word); ``posture``; for an arena name its umbrella kind and its noun type (``object``
    and ``category``; ``place`` and ``room`` / ``placement`` / ``beacon`` / ``door``);
    ``marker`` for a `Marker` the arena does not know; ``other`` for anything else."""
    if word == COMMAND_POSITION:
        return frozenset({"current_loc"})
    if word in PERSON_WORDS:
        return frozenset({"person"})
    if word in _POSTURES:
        return frozenset({"posture"})
    if word == EXIT and arena.kind_of(word) is None:
        return frozenset({"place", "door"})
    kind = arena.kind_of(word)
    if kind is not None:
        return frozenset({_UMBRELLA.get(kind, "other"), kind})
    if word in _MARKERS:
        return frozenset({"marker"})
    return frozenset({"other"})


def param_kinds(arena: Arena) -> Callable[[str], frozenset[str]]:
    """The kinds of params in this arena, for `When.matches` (a `KindOf`)."""
    return lambda word: word_kinds(arena, word)


def is_marker(arena: Arena, word: str | None) -> bool:
    """Whether a param word is a `Marker` (and not a name the arena knows)."""
    return bool(word) and word in _MARKERS and arena.kind_of(word or "") is None
