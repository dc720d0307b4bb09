"""Command generator: grammars expanded with an arena's vocabulary, with ground truth.

``generate(grammar, arena, count, seed)`` returns ``GeneratedCommand``s: the
text, the derivation that produced it, its ground-truth task list (from the
derivation, by ``data/ground_truth.yaml``, not by the interpreter) and the
staging facts (objects on placements, people at places).

Grammars by name (the data files are copied under ``interpretation/data``
with the generator's licence):

- ``thesis``       the 2015 GPSR Category II grammar (the thesis's, Appendix A)
- ``thesis-srgs``  the same grammar as the thesis printed it, in SRGS XML
- ``2016-cat1``    the 2016 Leipzig Category I grammar
- ``2016-cat2``    the 2016 Leipzig Category II grammar (finding objects in rooms, moving
                   objects, gendered deliveries, "the {gesture} person", follow, guide)
- ``2016-cat3``    the 2016 Leipzig Category III grammar: Category II with information hidden
                   (``?``: an object said as its category, a placement as its room, a room as
                   "room", a name as "a person") or wrong in the world (``meta:`` notes)
- ``gpsr2024``     the 2024-2026 command set (``data/gpsr2024``: structures, not a grammar
                   file; see ``gpsr2024``); its lines are read back by ``match2024``
- or a path to a grammar file (GPSRCmdGen text, or ``.grxml`` SRGS).
"""

from __future__ import annotations

import random
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from ..tasks import TaskList
from ..vocabulary import DATA_DIR
from .expand import Expander, ExpansionError
from .grammar import Grammar, GrammarError, load_grammar
from .truth import Staging, TruthError, TruthTable, staging_of, walk

GRAMMARS: dict[str, tuple[Path, str | None]] = {
    "thesis": (DATA_DIR / "gpsrcmdgen" / "2015" / "Category2Grammar.txt", None),
    "thesis-srgs": (DATA_DIR / "grammar_thesis.grxml", "complex"),
    "2016-cat1": (DATA_DIR / "gpsrcmdgen" / "2016_leipzig" / "Category1Grammar.txt", None),
    "2016-cat2": (DATA_DIR / "gpsrcmdgen" / "2016_leipzig" / "Category2Grammar.txt", None),
    "2016-cat3": (DATA_DIR / "gpsrcmdgen" / "2016_leipzig" / "Category3Grammar.txt", None),
}

#: The ``meta:`` note that says the object named is not where the command says: not staged.
OBJECT_NOT_THERE = "The object is not there"

__all__ = [
    "GPSR2024", "GRAMMARS", "ExpansionError", "GeneratedCommand", "GrammarError", "TruthError",
    "generate", "grammar_by_name", "truth_reader",
]


@dataclass(frozen=True)
class GeneratedCommand:
    """One generated command with everything needed to check and stage it."""

    text: str
    derivation: dict[str, Any]
    tasks: TaskList
    objects: dict[str, str]
    people: dict[str, str]
    grammar: str
    index: int
    #: the referee's notes of the derivation (``meta:``): what is wrong in the world
    notes: tuple[str, ...] = ()
    #: what the operator answers when the robot asks about a word the command left unsaid
    #: (``room`` -> the room meant: ``ask_operator [room]``)
    answers: dict[str, str] = field(default_factory=dict)

    @property
    def staging(self) -> Staging:
        return Staging(self.objects, self.people)

    def to_dict(self) -> dict[str, Any]:
        """One JSONL record."""
        return {
            "text": self.text,
            "grammar": self.grammar,
            "index": self.index,
            "tasks": self.tasks.to_list(),
            "objects": self.objects,
            "people": self.people,
            "derivation": self.derivation,
            "notes": list(self.notes),
            "answers": dict(self.answers),
        }


def grammar_by_name(grammar: str) -> Grammar:
    """A shipped grammar by name, or a grammar file by path."""
    if grammar in GRAMMARS:
        path, root = GRAMMARS[grammar]
        return load_grammar(path, name=grammar, root=root)
    return load_grammar(grammar)


GPSR2024 = "gpsr2024"


def generate(grammar: str | Grammar, arena: Any, count: int, seed: int = 0,
             truth: TruthTable | None = None, structure: str | None = None) -> list[GeneratedCommand]:
    """``count`` commands of a grammar with an arena's words; the same seed, the same list.
    ``structure``: only that main structure (``gpsr2024``)."""
    if grammar == GPSR2024:
        return _generate_2024(arena, count, seed, structure)
    g = grammar if isinstance(grammar, Grammar) else grammar_by_name(grammar)
    table = truth or TruthTable.load()
    expander = Expander(g, arena)
    rng = random.Random(seed)
    out = []
    for index in range(count):
        text, tree = expander.expand(rng)
        tasks = table.tasks_of(tree)
        # the world has what the command hides (the object a category stands for)
        staging = staging_of(table.tasks_of(tree, hidden=True), arena)
        gone = _not_there(tree)
        objects = {o: p for o, p in staging.objects.items() if o not in gone}
        answers = {str(n["value"]): str(n["hidden"]) for n in walk(tree)
                   if n.get("obfuscated") and n["value"] in table.first}
        notes = tuple(str(n["meta"]) for n in walk(tree) if n.get("meta"))
        out.append(GeneratedCommand(text, tree, tasks, objects, staging.people,
                                    g.name, index, notes, answers))
    return out


def truth_reader(grammar: str, arena: Any) -> Any:
    """The strict reader of a grammar's lines (``--truth-of``): ``read(line)`` gives the line's
    structure and truth task list (``.structure``, ``.tasks``), or raises ``ValueError`` saying
    why it matches nothing: ``match2024`` for ``gpsr2024``, ``read_grammar`` for the others."""
    if grammar == GPSR2024:
        from .match2024 import Matcher

        return Matcher(arena)
    from .read_grammar import GrammarReader

    return GrammarReader(grammar_by_name(grammar), arena)


def _not_there(tree: dict[str, Any]) -> set[str]:
    """Objects of a rule whose wildcard's note says the object is not there."""
    gone: set[str] = set()
    for node in walk(tree):
        if any(c.get("meta") == OBJECT_NOT_THERE for c in node.get("children", ())):
            gone.update(str(c.get("hidden", c["value"])) for c in walk(node) if c.get("wildcard") == "object")
    return gone


def _generate_2024(arena: Any, count: int, seed: int, structure: str | None) -> list[GeneratedCommand]:
    from .gpsr2024 import Generator, structure_name

    generator = Generator(arena)
    rng = random.Random(seed)
    out = []
    for index in range(count):
        parts = generator.draw(rng, structure)
        text, tasks = generator.text_and_truth(parts)
        staging = staging_of(tasks, arena)
        derivation = {"structure": structure_name(parts), "parts": [p.to_dict() for p in parts]}
        out.append(GeneratedCommand(text, derivation, tasks, staging.objects, staging.people,
                                    GPSR2024, index))
    return out
