"""Syntactic analysis (thesis figure 3-2): tokens become tags and clauses.

The thesis's automaton turns ``find a person in the kitchen and answer a
question`` into ``[vrb, noun, noun, seq, vrb, noun]``. Here the same tags
(``vrb``, ``noun`` with its noun type, ``prep``, ``pron``, ``seq``, ``unk``)
are computed, words that carry nothing (articles, "please") are dropped, and
the stream is cut into clauses: one action each, starting at a verb or after a
``seq`` (``and``, ``then``, a comma). Cutting at verbs means commands without
punctuation ("go to the bar take the coke and ...") still split correctly.
"""

from __future__ import annotations

from dataclasses import dataclass

from .tokens import Token


@dataclass(frozen=True, slots=True)
class Clause:
    """The tokens of one action of the command (no ``seq`` or ``det`` tokens)."""

    tokens: tuple[Token, ...]

    @property
    def text(self) -> str:
        """The clause as said (for messages)."""
        return " ".join(t.text for t in self.tokens)

    @property
    def has_verb(self) -> bool:
        return any(t.tag == "vrb" for t in self.tokens)

    @property
    def verb_classes(self) -> frozenset[str]:
        """The verb classes of the clause's first verb (empty without a verb)."""
        for t in self.tokens:
            if t.tag == "vrb":
                return t.verbs
        return frozenset()


def syntax_tags(tokens: list[Token]) -> list[str]:
    """The thesis's SINTAX list: one tag per meaningful token (``det`` dropped)."""
    return [t.tag for t in tokens if t.tag != "det"]


def keywords(tokens: list[Token]) -> list[str]:
    """The thesis's WORDS list: the keywords after substitution (``det`` dropped)."""
    return [t.word for t in tokens if t.tag != "det"]


def clauses(tokens: list[Token]) -> list[Clause]:
    """Cut the token stream into clauses at ``seq`` tokens and before every verb."""
    out: list[Clause] = []
    current: list[Token] = []
    for tok in tokens:
        if tok.tag == "det":
            continue
        if tok.tag == "seq":
            if current:
                out.append(Clause(tuple(current)))
                current = []
            continue
        if tok.tag == "vrb" and any(t.tag == "vrb" for t in current):
            out.append(Clause(tuple(current)))
            current = []
        current.append(tok)
    if current:
        out.append(Clause(tuple(current)))
    return out
