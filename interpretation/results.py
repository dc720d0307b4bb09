"""What the interpreter returns: a task list with how it was found, or an error.

Both are plain dataclasses with ``ok`` and ``to_dict()``; an error is a value,
never raised, so a caller always gets something it can say to a person.
"""

from __future__ import annotations

import functools
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

from .tasks import TaskList
from .tokens import Token


@dataclass(frozen=True)
class ClauseReading:
    """How one clause of the command was read: its text, template and score."""

    text: str
    template: str
    score: float
    absorbed: bool = False

    def to_dict(self) -> dict[str, Any]:
        return {"text": self.text, "template": self.template, "score": round(self.score, 4),
                "absorbed": self.absorbed}


@dataclass
class InterpretationResult:
    """A command understood: its task list, and the tokens, syntax and templates behind it.

    ``template`` names the templates of the clauses in order, joined by "+";
    ``score`` is the lowest clause score (the weakest part of the reading).
    ``structure`` names the 2024-2026 command set's structure and follow-ups the clauses are
    ("takeObjFromPlcmt+deliverObjToMe"; empty when a clause is none of them).
    Not frozen (a frozen dataclass's eleven fields cost 4 us a command to set); treat it as
    a value all the same.
    ``low_confidence`` is set when the task list comes from the trained-parser
    fallback rather than the grammar: the executor must always confirm it.
    ``confidence`` is 1 for a command read as said with every word used; below 1 when words
    were left over or the command was reworded into the grammars' wording (``reworded``, by
    the rules ``rewording``): such a reading is confirmed before it runs.
    """

    text: str
    tasks: TaskList
    template: str
    score: float
    tokens: tuple[Token, ...]
    syntax: tuple[str, ...]
    wording: Callable[..., str] = field(default=lambda sure=True: "", repr=False, compare=False)
    clauses: tuple[ClauseReading, ...] = ()
    low_confidence: bool = False
    structure: str = ""  # the 2024 structure and follow-ups said ("takeObjFromPlcmt+deliverObjToMe")
    confidence: float = 1.0  # below 1: confirm before running (see `interpretation.rewording`)
    reworded: str = ""  # the command in the grammars' wording, when it was said in other words
    rewording: tuple[str, ...] = ()  # the rewording rules that gave ``reworded``

    ok = True

    @property
    def sure(self) -> bool:
        """Whether the reading may run without asking (full confidence, not the fallback's)."""
        return self.confidence >= 1.0 and not self.low_confidence

    @functools.cached_property
    def paraphrase(self) -> str:
        """The confirmation question ("You want me to ... Is that right?"; "Did you mean:
        ...?" when the reading is not `sure`), worded by ``wording`` when first asked for:
        understanding a command does not wait for it."""
        return self.wording(sure=self.sure)

    @property
    def words(self) -> list[str]:
        """The thesis's WORDS list (keywords after substitution)."""
        return [t.word for t in self.tokens if t.tag != "det"]

    def to_dict(self) -> dict[str, Any]:
        """Plain data for JSON output (tasks in the JSON contract's form)."""
        return {
            "ok": True,
            "text": self.text,
            "tasks": self.tasks.to_list(),
            "sexpr": self.tasks.to_sexpr(),
            "template": self.template,
            "structure": self.structure,
            "score": round(self.score, 4),
            "paraphrase": self.paraphrase,
            "words": self.words,
            "syntax": list(self.syntax),
            "tokens": [t.to_dict() for t in self.tokens],
            "clauses": [c.to_dict() for c in self.clauses],
            "low_confidence": self.low_confidence,
            "confidence": round(self.confidence, 4),
            "reworded": self.reworded,
            "rewording": list(self.rewording),
        }


@dataclass(frozen=True)
class InterpretationError:
    """A command not understood, with a reason a person can act on. Returned, not raised."""

    text: str
    reason: str
    tokens: tuple[Token, ...] = ()
    syntax: tuple[str, ...] = ()
    clauses: tuple[ClauseReading, ...] = field(default_factory=tuple)

    ok = False
    low_confidence = False

    def to_dict(self) -> dict[str, Any]:
        """Plain data for JSON output."""
        return {
            "ok": False,
            "text": self.text,
            "error": self.reason,
            "syntax": list(self.syntax),
            "tokens": [t.to_dict() for t in self.tokens],
            "clauses": [c.to_dict() for c in self.clauses],
        }


Interpretation = InterpretationResult | InterpretationError
