"""Say a task list back in plain English, so the operator can confirm it.

"You want me to get the coke from the kitchen table and hand it to anna in
the kitchen. Is that right?" The phrases follow the tasks, not the words the
operator used, so a wrong reading shows as a wrong paraphrase.
"""

from __future__ import annotations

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


def _is_person(vocab: Vocabulary | None, word: str) -> bool:
    return word in UNNAMED_PEOPLE or (vocab is not None and "person" in vocab.types_of(word))


def phrases(tasks: TaskList, vocab: Vocabulary | None = None) -> list[str]:
    """One phrase per task (or per pair of tasks that say one thing)."""
    out: list[str] = []
    items: list[Task] = list(tasks)
    last_object: str | None = None
    i = 0
    while i < len(items):
        t = items[i]
        nxt = items[i + 1] if i + 1 < len(items) else None
        a, p = t.action_type, t.params
        if (a == "update_object_location" and len(p) == 2 and nxt is not None
                and nxt.action_type == "get_object" and nxt.params[:1] == p[:1]):
            who, where = p
            if _is_person(vocab, who):
                text = f"find {_person(who)} {_place(vocab, where)} and follow {_pronoun(vocab, who)}"
                if len(nxt.params) > 1:
                    text += f" to the {display(nxt.params[1])}"
            elif _is_room(vocab, where):
                text = f"find the {display(who)} in the {display(where)}"
                last_object = who
            else:
                text = f"get the {display(who)} from the {display(where)}"
                last_object = who
            out.append(text)
            i += 2
            continue
        if (a == "find_person_in_room" and len(p) == 2 and nxt is not None
                and nxt.action_type == "handover_object"):
            obj = nxt.params[0] if nxt.params else "it"
            thing = "it" if obj == last_object else f"the {display(obj)}"
            out.append(f"hand {thing} to {_person(p[0])} {_place(vocab, p[1])}")
            i += 2
            continue
        if (a == "save_position" and nxt is not None and nxt.action_type == "deliver_in_position"):
            obj = nxt.params[0] if nxt.params else "it"
            thing = "it" if obj == last_object else f"the {display(obj)}"
            out.append(f"bring {thing} to you")
            i += 2
            continue
        out.append(_single(t, vocab, last_object))
        if a == "get_object" and p and not _is_person(vocab, p[0]):
            last_object = p[0]
        i += 1
    return out


def _single(t: Task, vocab: Vocabulary | None, last_object: str | None) -> str:
    a, p = t.action_type, t.params
    if a == "go_to_location" and p:
        return f"go to the {display(p[0])}"
    if a == "get_object" and p:
        if _is_person(vocab, p[0]):
            text = f"follow {_person(p[0])}"
            return text + (f" to the {display(p[1])}" if len(p) > 1 else "")
        if len(p) > 1:
            return f"get the {display(p[0])} {_place(vocab, p[1], 'in', 'from')}"
        return f"get the {display(p[0])}"
    if a == "update_object_location" and len(p) == 2:
        return f"go where the {display(p[0])} is, {_place(vocab, p[1])}"
    if a == "find_person_in_room":
        if len(p) == 1:
            return f"find a person {_place(vocab, p[0])}"
        if len(p) == 2:
            return f"find {_person(p[0])} {_place(vocab, p[1])}"
    if a == "wait_for_user_instruction":
        if not p:
            return "wait for an instruction"
        if p[0] == "a_question":
            return "answer a question"
        return f"tell {_as_robot(display(p[0]))}"
    if a == "put_object_in_location" and len(p) == 2:
        thing = "it" if p[1] == last_object else f"the {display(p[1])}"
        return f"put {thing} on the {display(p[0])}"
    if a == "handover_object" and p:
        return f"hand over the {display(p[0])}"
    if a == "deliver_in_position" and p:
        return f"bring the {display(p[0])} to you"
    if a == "save_position":
        return "remember where you are"
    return " ".join([display(a)] + [display(x) for x in p])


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


def paraphrase(tasks: TaskList, vocab: Vocabulary | None = None) -> str:
    """The confirmation question for a task list."""
    if not len(tasks):
        return "I have nothing to do. Is that right?"
    return f"You want me to {join(phrases(tasks, vocab))}. Is that right?"
