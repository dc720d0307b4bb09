"""Say a task list back in plain English, so the operator can confirm it.

"You want me to get the coke from the kitchen table and hand it to anna in
the kitchen. Is that right?" The phrases follow the tasks, not the words the
operator used, so a wrong reading shows as a wrong paraphrase. Each action type's
phrases are the ``confirm`` list of its record (``interpretation/actions/``).
"""

from __future__ import annotations

import functools
from collections.abc import Sequence

from .actions import Catalogue, KindOf, default_catalogue
from .tasks import Task, TaskList
from .vocabulary import Vocabulary, display

UNNAMED_PEOPLE = {"man": "a person", "man_call": "the calling person"}


def _is_room(vocab: Vocabulary | None, word: str) -> bool:
    return vocab is not None and "room" in vocab.types_of(word)


def _place(vocab: Vocabulary | None, word: str, room_prep: str = "in", other: str = "at") -> str:
    return f"{room_prep if _is_room(vocab, word) else other} the {display(word)}"


def _person(word: str) -> str:
    return UNNAMED_PEOPLE.get(word, display(word))


def _pronoun(vocab: Vocabulary | None, word: str) -> str:
    gender = vocab.genders.get(word) if vocab is not None else None
    return {"female": "her", "male": "him"}.get(gender or "", "them")


_A_PERSON = frozenset({"person"})
_NO_KINDS: frozenset[str] = frozenset()


def _kinds_of(known: dict[str, frozenset[str]], word: str) -> frozenset[str]:
    """A word's kinds for a phrase's condition: its noun types, and person for man / man_call."""
    return _A_PERSON if word in UNNAMED_PEOPLE else known.get(word, _NO_KINDS)


def _kinds(vocab: Vocabulary | None) -> KindOf:
    return functools.partial(_kinds_of, vocab.kinds if vocab is not None else {})


def phrases(tasks: TaskList, vocab: Vocabulary | None = None, catalogue: Catalogue | None = None) -> list[str]:
    """One phrase per task (or per pair of tasks that say one thing): the first ``confirm``
    phrase of the task's record that fits; the action type's words for a task without."""
    records = (catalogue or default_catalogue()).records
    kinds = _kinds(vocab)
    out: list[str] = []
    items: Sequence[Task] = tasks.tasks if isinstance(tasks, TaskList) else list(tasks)
    last_object: str | None = None

    def word(w: str, style: str) -> str:
        """How a confirmation words a param (the styles of `interpretation.actions.STYLES`)."""
        if not style:
            return display(w)
        if style == "person":
            return _person(w)
        if style == "place":
            return _place(vocab, w)
        if style == "from":
            return _place(vocab, w, "in", "from")
        if style == "pronoun":
            return _pronoun(vocab, w)
        if style == "thing":
            return "it" if w == last_object else f"the {display(w)}"
        if style == "robot":
            return _as_robot(display(w))
        return display(w).title() if style == "title" else display(w)

    i, count = 0, len(items)
    while i < count:
        t = items[i]
        nxt = items[i + 1] if i + 1 < count else None
        record = records.get(t.action_type)
        next_action, next_params = (nxt.action_type, nxt.params) if nxt is not None else (None, ())
        phrase = record.confirm_phrase(t.params, kinds, next_action, next_params) if record is not None else None
        if phrase is None:
            out.append(" ".join([display(t.action_type)] + [display(x) for x in t.params]))
            i += 1
            continue
        out.append(phrase.render(t.params, word, next_params))
        if phrase.names_object is not None:
            last_object = t.params[phrase.names_object - 1]
        i += 2 if phrase.pairs else 1
    return out


def _as_robot(phrase: str) -> str:
    """The operator's "your name" is the robot's "my name"."""
    swap = {"your": "my", "yourself": "myself", "yours": "mine", "teams": "team's"}
    return " ".join(swap.get(w, w) for w in phrase.split())


def join(parts: list[str]) -> str:
    """English list: "a", "a and b", "a, b and c"."""
    if not parts:
        return ""
    if len(parts) == 1:
        return parts[0]
    return ", ".join(parts[:-1]) + " and " + parts[-1]


def paraphrase(tasks: TaskList, vocab: Vocabulary | None = None, catalogue: Catalogue | None = None,
               sure: bool = True) -> str:
    """The confirmation question for a task list; ``sure=False`` (a reading below full
    confidence, e.g. of a reworded command) asks whether that is what was meant."""
    if not len(tasks):
        return "I have nothing to do. Is that right?"
    said = join(phrases(tasks, vocab, catalogue))
    if not sure:
        return f"I am not sure I understood. Did you mean: {said}?"
    return f"You want me to {said}. Is that right?"
