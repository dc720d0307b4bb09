"""The strict reader of a grammar file's commands: a line in the grammar's exact wording back
to its derivation and ground truth (``--truth-of FILE --grammar 2016-cat2``).

A code path of its own, not the interpreter: the line's words are matched against the
grammar's rules with backtracking, each wildcard trying the arena's words of its kind (`ArenaWords`,
the table the generator draws from) and, when obfuscated (``{object?}``), also the vaguer word the
command may say instead (its category, its room, "room", "a person"); the truth comes from the
derivation (``data/ground_truth.yaml``), as for generated commands. Punctuation is ignored, as a
listener would. A line no derivation matches, or that two derivations with different truths
match, is said so.
"""

from __future__ import annotations

import re
from collections.abc import Iterator, Sequence
from dataclasses import dataclass
from typing import Any

from ..tasks import TaskList
from .expand import ArenaWords, Word, wildcard_node
from .grammar import Element, Grammar, Group, Literal, RuleRef, Wildcard
from .truth import TruthError, TruthTable

MAX_READINGS = 16
MAX_DEPTH = 40
_NOT_WORD = re.compile(r"[^\w\s'-]")

Tree = dict[str, Any]
Bound = dict[tuple[str, str], str]


class NoReading(ValueError):
    """A line no derivation of the grammar matches (or two with different truths)."""


@dataclass(frozen=True)
class GrammarReading:
    """A line read: its derivation and the truth task list."""

    text: str
    derivation: Tree
    tasks: TaskList
    structure: str

    def to_dict(self) -> dict[str, Any]:
        return {"ok": True, "text": self.text, "structure": self.structure,
                "tasks": self.tasks.to_list(), "derivation": self.derivation}


@dataclass(frozen=True)
class _Candidate:
    words: tuple[str, ...]
    word: Word
    vaguer: bool  # the obfuscated form was said


def words_of(text: str) -> tuple[str, ...]:
    """A line's words as the reader compares them: lower case, no punctuation."""
    return tuple(_NOT_WORD.sub(" ", text.lower()).split())


class GrammarReader:
    """Reads lines of one grammar's commands in one arena."""

    def __init__(self, grammar: Grammar, arena: Any, truth: TruthTable | None = None) -> None:
        self.grammar = grammar
        self.words = ArenaWords(arena)
        self.truth = truth or TruthTable.load()
        self._candidates: dict[Wildcard, dict[str, list[_Candidate]]] = {}

    def read(self, line: str) -> GrammarReading:
        """The reading of one line; `NoReading` when there is none or two disagree."""
        words = words_of(line)
        text = " ".join(words)
        if not words:
            raise NoReading("an empty line")
        readings: list[GrammarReading] = []
        for end, tree, _ in self._rule(self.grammar.root, words, 0, {}, 0):
            if end != len(words):
                continue
            try:
                tasks = self.truth.tasks_of(tree)
            except TruthError as exc:
                raise NoReading(f"'{text}': {exc}") from None
            readings.append(GrammarReading(text, tree, tasks, self.structure_of(tree)))
            if len(readings) >= MAX_READINGS:
                break
        if not readings:
            raise NoReading(f"'{text}' matches no command of the grammar {self.grammar.name}")
        first = readings[0]
        for other in readings[1:]:
            if other.tasks.compact() != first.tasks.compact():
                raise NoReading(f"'{text}' reads as {first.structure} and as {other.structure}, "
                                "with different tasks")
        return first

    def structure_of(self, tree: Tree) -> str:
        """The task rules of a derivation, in order (``take+deliverf+followf``)."""
        names: list[str] = []
        stack = [tree]
        while stack:
            node = stack.pop()
            if node.get("rule") in self.truth.rules:
                names.append(str(node["rule"]))
                continue
            stack.extend(reversed(node.get("children", ())))
        return "+".join(names)

    # --- matching: each yields (end position, tree, bound wildcard values) --------------

    def _rule(self, name: str, words: Sequence[str], at: int, bound: Bound,
              depth: int) -> Iterator[tuple[int, Tree, Bound]]:
        if depth > MAX_DEPTH:
            return
        for index, alternative in enumerate(self.grammar.rules.get(name, ())):
            for end, children, now in self._sequence(alternative, 0, words, at, bound, depth):
                yield end, {"rule": name, "alt": index, "children": children}, now

    def _sequence(self, elements: Sequence[Element], k: int, words: Sequence[str], at: int,
                  bound: Bound, depth: int) -> Iterator[tuple[int, list[Tree], Bound]]:
        if k == len(elements):
            yield at, [], bound
            return
        for end, node, now in self._element(elements[k], words, at, bound, depth):
            for last, rest, after in self._sequence(elements, k + 1, words, end, now, depth):
                yield last, ([node] if node is not None else []) + rest, after

    def _element(self, el: Element, words: Sequence[str], at: int, bound: Bound,
                 depth: int) -> Iterator[tuple[int, Tree | None, Bound]]:
        if isinstance(el, Literal):
            said = words_of(el.text)
            if not said:  # punctuation: not compared
                yield at, {"text": el.text}, bound
            elif tuple(words[at:at + len(said)]) == said:
                yield at + len(said), {"text": el.text}, bound
        elif isinstance(el, RuleRef):
            yield from self._rule(el.name, words, at, bound, depth + 1)
        elif isinstance(el, Group):
            for index, alternative in enumerate(el.alternatives):
                for end, children, now in self._sequence(alternative, 0, words, at, bound, depth + 1):
                    yield end, {"group": index, "children": children}, now
        else:
            yield from self._wildcard(el, words, at, bound)

    def _wildcard(self, el: Wildcard, words: Sequence[str], at: int,
                  bound: Bound) -> Iterator[tuple[int, Tree | None, Bound]]:
        if el.kind == "void":
            yield at, {"wildcard": "void", "value": ""}, bound
            return
        if at >= len(words):
            return
        key = (el.kind, el.id) if el.id else None
        for cand in self._fitting(el, words[at]):
            n = len(cand.words)
            if tuple(words[at:at + n]) != cand.words:
                continue
            if key is not None and bound.get(key, cand.word.name) != cand.word.name:
                continue
            node = wildcard_node(el, cand.word.name, cand.vaguer)
            yield at + n, node, ({**bound, key: cand.word.name} if key is not None else bound)

    def _fitting(self, el: Wildcard, first: str) -> list[_Candidate]:
        index = self._candidates.get(el)
        if index is None:
            index = {}
            for cand in self._all_candidates(el):
                if cand.words:
                    index.setdefault(cand.words[0], []).append(cand)
            self._candidates[el] = index
        return index.get(first, [])

    def _all_candidates(self, el: Wildcard) -> list[_Candidate]:
        plain = self.words.choices(el)
        out = [_Candidate(words_of(w.said), w, False) for w in plain]
        if el.obfuscated:
            seen = {c.words for c in out}
            for w in plain:
                vaguer = self.words.obfuscate(el.kind, w)
                said = words_of(vaguer.said)
                if vaguer.name != w.name and said not in seen:
                    seen.add(said)
                    out.append(_Candidate(said, Word(vaguer.name, vaguer.said), True))
        return out
