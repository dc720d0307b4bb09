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
    verb: Token | None = None  # the clause's first verb (`clauses` knows it; else looked up)

    def __post_init__(self) -> None:
        if self.verb is None:
            object.__setattr__(self, "verb", next((t for t in self.tokens if t.tag == "vrb"), None))

    @property
    def text(self) -> str:
        """The clause as said (for messages)."""
        return " ".join(t.text for t in self.tokens)

    @property
    def has_verb(self) -> bool:
        return self.verb is not None

    @property
    def verb_classes(self) -> frozenset[str]:
        """The verb classes of the clause's first verb (empty without a verb)."""
        return self.verb.verbs if self.verb is not None else frozenset()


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
    verb: Token | None = None
    for tok in tokens:
        tag = tok.tag
        if tag == "det":
            continue
        if tag == "seq":
            if current:
                out.append(Clause(tuple(current), verb))
                current, verb = [], None
            continue
        if tag == "vrb":
            if verb is not None:
                out.append(Clause(tuple(current), verb))
                current = []
            verb = tok
        current.append(tok)
    if current:
        out.append(Clause(tuple(current), verb))
    return out
