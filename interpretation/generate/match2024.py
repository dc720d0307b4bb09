"""The strict reader of the 2024-2026 command set: a line in the generator's exact wording
back to its structure, fillers and ground truth.

A code path of its own, not the interpreter: each structure's text (``command_set.yaml``) is
matched word by word, every slot trying each of its fillers (`SlotWords`, the table the
generator draws from), a follow-up slot each follow-up of it, with backtracking; the truth
comes from the filled parts (``truth.yaml``). A line no structure matches, or that two readings
with different truths match, is said so.
"""

from __future__ import annotations

import re
from collections.abc import Iterator, Sequence
from dataclasses import dataclass
from typing import Any

from ..tasks import TaskList
from .gpsr2024 import CommandSet, FilledPart, Filler, Part, SlotWords, structure_name, truth_of

MAX_READINGS = 16
_NOT_WORD = re.compile(r"[^\w\s'-]")


@dataclass(frozen=True)
class Reading:
    """A line read: its parts with their fillers and the truth task list."""

    text: str
    parts: tuple[FilledPart, ...]
    tasks: TaskList

    @property
    def structure(self) -> str:
        return structure_name(self.parts)

    def to_dict(self) -> dict[str, Any]:
        return {"ok": True, "text": self.text, "structure": self.structure,
                "tasks": self.tasks.to_list(), "parts": [p.to_dict() for p in self.parts]}


class NoMatch(ValueError):
    """A line that matches no structure (or two with different truths)."""


class Matcher:
    """Reads lines of one arena's generated commands."""

    def __init__(self, arena: Any, command_set: CommandSet | None = None) -> None:
        self.command_set = command_set or CommandSet.load()
        self.words = SlotWords(arena, self.command_set)
        # per slot: fillers by their first word, so a slot only tries fillers that can fit
        self._by_first: dict[str, dict[str, list[Filler]]] = {}

    def read(self, line: str) -> Reading:
        """The reading of one line; `NoMatch` when there is none or two disagree."""
        text = " ".join(_NOT_WORD.sub(" ", line.lower()).split())
        words = tuple(text.split())
        if not words:
            raise NoMatch("an empty line")
        readings: list[Reading] = []
        for part in self.command_set.main.values():
            for parts in self._part(part, words, 0):
                readings.append(Reading(text, tuple(parts), truth_of(
                    parts, self.command_set, self.words.trash_bin)))
                if len(readings) >= MAX_READINGS:
                    break
        if not readings:
            raise NoMatch(f"'{text}' matches no structure of the command set")
        first = readings[0]
        for other in readings[1:]:
            if other.tasks.compact() != first.tasks.compact():
                raise NoMatch(f"'{text}' reads as {first.structure} and as {other.structure}, "
                              "with different tasks")
        return first

    def _part(self, part: Part, words: Sequence[str], at: int) -> Iterator[list[FilledPart]]:
        for end, fillers in self._elements(part.elements, 0, words, at, {}):
            filled = FilledPart(part.name, dict(fillers))
            if part.then is None:
                if end == len(words):
                    yield [filled]
                continue
            for follow_up in self.command_set.follow_ups[part.then].values():
                for rest in self._part(follow_up, words, end):
                    yield [filled, *rest]

    def _elements(self, elements: Sequence[str], k: int, words: Sequence[str], at: int,
                  fillers: dict[str, Filler]) -> Iterator[tuple[int, dict[str, Filler]]]:
        if k == len(elements):
            yield at, fillers
            return
        element = elements[k]
        if not element.startswith("{"):
            if at < len(words) and words[at] == element:
                yield from self._elements(elements, k + 1, words, at + 1, fillers)
            return
        if at >= len(words):
            return
        slot = element[1:-1]
        for filler in self._candidates(slot, words[at]):
            n = len(filler.words)
            if tuple(words[at:at + n]) == filler.words:
                yield from self._elements(elements, k + 1, words, at + n, {**fillers, slot: filler})

    def _candidates(self, slot: str, first: str) -> list[Filler]:
        index = self._by_first.get(slot)
        if index is None:
            index = {}
            for filler in self.words.fillers(slot):
                index.setdefault(filler.words[0], []).append(filler)
            self._by_first[slot] = index
        return index.get(first, [])
