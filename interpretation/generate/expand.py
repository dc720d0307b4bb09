"""Seeded expansion of a grammar with an arena's vocabulary, keeping the derivation.

Every expansion step is recorded, so a command comes with the tree of rules
(and wildcard values) that produced it: the ground truth is read from that
tree, never from the text.
"""

from __future__ import annotations

import random
import re
from dataclasses import dataclass
from typing import Any

from ..vocabulary import Lexicon
from .grammar import Element, Grammar, Group, Literal, RuleRef, Wildcard, parse_wildcard

MAX_DEPTH = 40


class ExpansionError(ValueError):
    """A grammar that cannot be expanded with an arena (a missing rule, no words of a kind)."""


@dataclass(frozen=True)
class Word:
    """One wildcard value: its canonical name and how it is said; ``hidden`` is the value an
    obfuscated wildcard stands for (the command says ``name``, the world has ``hidden``)."""

    name: str
    said: str
    hidden: str = ""


#: What an obfuscated person name is said as (``{name?}``), and its canonical word.
SOMEONE = Word("man", "a person")
#: What an obfuscated room is said as (``{room?}``): the word itself, which room is not said.
SOME_ROOM = "room"


def _display(name: str) -> str:
    return name.replace("_", " ")


def wildcard_node(el: Wildcard, value: str, obfuscated: bool = False,
                  hidden: str | None = None) -> dict[str, Any]:
    """A filled wildcard's node of a derivation (the generator's and the strict reader's):
    its kind, the value said, type and id; an obfuscated one is marked, with the value it
    stands for when that is known."""
    node: dict[str, Any] = {"wildcard": el.kind, "value": value}
    if el.type:
        node["type"] = el.type
    if el.id:
        node["id"] = el.id
    if obfuscated:
        node["obfuscated"] = True
        if hidden is not None:
            node["hidden"] = hidden
    return node


class ArenaWords:
    """The values each wildcard kind takes in an arena, in a stable order."""

    def __init__(self, arena: Any) -> None:
        self.arena = arena
        self.rooms = sorted(arena.rooms)
        self.placements = sorted(arena.placements)
        self.beacons = sorted(arena.beacons)
        self.locations = sorted(set(self.rooms) | set(arena.locations))
        self.objects = {
            None: sorted(arena.objects),
            "known": sorted(n for n, o in arena.objects.items() if o.kind == "known"),
            "alike": sorted(n for n, o in arena.objects.items() if o.kind == "alike"),
        }
        self.names = {
            None: sorted(arena.people),
            "female": sorted(n for n, p in arena.people.items() if p.gender == "female"),
            "male": sorted(n for n, p in arena.people.items() if p.gender == "male"),
        }
        self.categories = sorted(arena.categories)
        # gestures are the grammar's fixed values (lexicon), not the arena's
        self.gestures = sorted(Lexicon.load().gestures)

    def choices(self, wildcard: Wildcard) -> list[Word]:
        """Every value the wildcard may take (objects or names of a missing type: all)."""
        kind = wildcard.kind
        if kind == "question":
            return [Word("question", "question")]
        if kind == "void":
            return [Word("", "")]
        if kind in ("object", "name"):
            table = self.objects if kind == "object" else self.names
            names = table.get(wildcard.type) or table[None]
            if kind == "name":
                return [Word(n, _display(n).title()) for n in names]
            return [Word(n, _display(n)) for n in names]
        table2 = {
            "room": self.rooms, "placement": self.placements, "beacon": self.beacons,
            "location": self.locations, "category": self.categories,
            "gesture": self.gestures,
        }
        names2 = table2.get(kind)
        if names2 is None:
            raise ExpansionError(f"unknown wildcard kind {{{kind}}}")
        return [Word(n, _display(n)) for n in names2]

    def obfuscate(self, kind: str, word: Word) -> Word:
        """The vaguer word an obfuscated wildcard says (the format specification's rules): an
        object its category, a placement or a beacon its room, a room the word "room", a
        person's name "a person". Kinds with nothing vaguer keep their word."""
        arena = self.arena
        vaguer: str | None = None
        if kind == "object" and word.name in arena.objects:
            vaguer = arena.objects[word.name].category or None
        elif kind in ("placement", "beacon", "location") and word.name in arena.locations:
            vaguer = arena.locations[word.name].room
        elif kind == "room":
            vaguer = SOME_ROOM
        elif kind == "name":
            return Word(SOMEONE.name, SOMEONE.said, word.name)
        if not vaguer:
            return word
        return Word(vaguer, _display(vaguer), word.name)


class Expander:
    """Expands one grammar with one arena's words; seeded, so the same seed gives the
    same commands."""

    def __init__(self, grammar: Grammar, arena: Any) -> None:
        self.grammar = grammar
        self.words = ArenaWords(arena)

    def expand(self, rng: random.Random) -> tuple[str, dict[str, Any]]:
        """One command: its text and its derivation tree."""
        bound: dict[tuple[str, str], Word] = {}
        pieces: list[str] = []
        tree = self._rule(self.grammar.root, rng, bound, pieces, 0)
        text = " ".join(p for p in pieces if p)
        text = re.sub(r"\s+([,.;:?!])", r"\1", text)
        return text, tree

    def _rule(self, name: str, rng: random.Random, bound: dict[tuple[str, str], Word],
              pieces: list[str], depth: int) -> dict[str, Any]:
        if depth > MAX_DEPTH:
            raise ExpansionError(f"{self.grammar.name}: rule ${name} nests too deeply")
        alternatives = self.grammar.rules.get(name)
        if not alternatives:
            raise ExpansionError(f"{self.grammar.name}: no rule ${name}")
        index = rng.randrange(len(alternatives))
        children = self._sequence(alternatives[index], rng, bound, pieces, depth)
        return {"rule": name, "alt": index, "children": children}

    def _sequence(self, elements: tuple[Element, ...], rng: random.Random,
                  bound: dict[tuple[str, str], Word], pieces: list[str],
                  depth: int) -> list[dict[str, Any]]:
        out: list[dict[str, Any]] = []
        for el in elements:
            if isinstance(el, Literal):
                pieces.append(el.text)
                out.append({"text": el.text})
            elif isinstance(el, RuleRef):
                out.append(self._rule(el.name, rng, bound, pieces, depth + 1))
            elif isinstance(el, Group):
                index = rng.randrange(len(el.alternatives))
                out.append({"group": index, "children": self._sequence(
                    el.alternatives[index], rng, bound, pieces, depth + 1)})
            elif isinstance(el, Wildcard):
                word = self._fill(el, rng, bound)
                if el.obfuscated:
                    word = self.words.obfuscate(el.kind, word)
                pieces.append(word.said)
                node = wildcard_node(el, word.name, el.obfuscated, word.hidden or word.name)
                if el.meta:
                    node["meta"] = self._meta(el.meta, rng, bound)
                out.append(node)
        return out

    def _meta(self, note: str, rng: random.Random, bound: dict[tuple[str, str], Word]) -> str:
        """A wildcard's note for the referee, its own wildcards filled ("Replace with {aobject}"
        -> "Replace with bisquits")."""
        def fill(m: re.Match[str]) -> str:
            return self._fill(parse_wildcard(m.group(0)), rng, bound).said
        return re.sub(r"\{[^{}]*\}", fill, note)

    def _fill(self, wildcard: Wildcard, rng: random.Random,
              bound: dict[tuple[str, str], Word]) -> Word:
        key = (wildcard.kind, wildcard.id) if wildcard.id else None
        if key is not None and key in bound:
            return bound[key]
        choices = self.words.choices(wildcard)
        if not choices:
            raise ExpansionError(f"the arena has no words for {{{wildcard.kind}}}")
        word = choices[rng.randrange(len(choices))]
        if key is not None:
            bound[key] = word
        return word
