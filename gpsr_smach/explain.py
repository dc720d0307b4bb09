"""Plain sentences about a plan: what the robot will do, and why a task failed.

``plan_sentence`` joins the subtask phrases of every task into the robot's plan
explanation ("First I will go to the kitchen table, then look for the coke there, ...");
``failure_sentence`` words a failed task ("I could not find the soup in the office").
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

from gpsr_smach import phrases
from gpsr_smach.decomposition import COMMAND_POSITION, PERSON_WORDS, Subtask
from gpsr_smach.descriptions import description_of, people_words
from gpsr_smach.errors import CompileError
from interpretation.actions import (
    Catalogue,
    WordStyle,
    default_catalogue,
    first_phrase,
    is_marker,
    param_kinds,
)
from world_model.arena import Arena
from world_model.reasons import Reason

INSTRUCTIONS = {
    "a_question": "answer a question", "quiz": "answer a quiz question", "your_name": "tell my name", "the_name_of_your_team": "tell my team's name",
    "your_teams_name": "tell my team's name", "the_time": "tell the time", "what_time_is_it": "tell the time",
    "the_date": "tell the date", "what_day_is_today": "tell what day it is",
    "what_day_is_tomorrow": "tell what day tomorrow is", "the_day_of_the_month": "tell the day of the month",
    "the_day_of_the_week": "tell the day of the week", "something_about_yourself": "tell something about myself",
    "your_teams_country": "tell my team's country", "your_teams_affiliation": "tell my team's affiliation",
    "a_joke": "tell a joke",
}

BECAUSE: dict[str, str] = {
    Reason.BLOCKED: "because the way is blocked",
    Reason.UNREACHABLE: "because I found no way there",
    Reason.OUT_OF_REACH: "because it was out of my reach",
    Reason.SLIPPED: "because it slipped out of my gripper",
    Reason.NO_SPEECH: "because I heard nothing",
    Reason.NOT_UNDERSTOOD: "because I did not understand the answer",
    Reason.TIMEOUT: "because it took too long",
    Reason.NOT_HOLDING: "because I am not holding it",
    Reason.INTERNAL: "because one of my skills is not working",
    Reason.BUSY: "because one of my skills is busy",
    Reason.INVALID_GOAL: "because I did not know how",
    Reason.PERSON_STOPPED: "because the person stopped following me",
    Reason.PERSON_LAGGING: "because the person fell too far behind me",
}


def display(arena: Arena, word: str | None) -> str:
    if not word:
        return ""
    canon = arena.resolve(word) or word
    if arena.kind_of(canon) == "person":
        return arena.display(canon).title()
    return arena.display(canon)


def arena_words(arena: Arena) -> WordStyle:
    """How the executor words a param in a record's phrases (announcements, "I already ...")."""
    def word(w: str, style: str) -> str:
        canon = arena.resolve(w) or w
        if style == "place":
            return f"{'in' if canon in arena.rooms else 'at'} the {display(arena, w)}"
        if style == "from":
            return f"{'in' if canon in arena.rooms else 'from'} the {display(arena, w)}"
        if style in ("person", "thing"):
            return _the(arena, w)
        if style == "pronoun":
            spec = arena.people.get(canon)
            return {"female": "her", "male": "him"}.get(spec.gender if spec is not None else "", "them")
        if style == "title":
            return display(arena, w).title()
        return display(arena, w)
    return word


def _the(arena: Arena, word: str | None) -> str:
    """ "the kitchen table", "anna", "you" (the operator), "a person"."""
    if not word:
        return "it"
    if word in ("operator", "me"):
        return "you"
    if word in PERSON_WORDS:
        return "the person calling me" if word == "man_call" else "the person"
    if word == COMMAND_POSITION:
        return "where you gave me the command"
    if is_marker(arena, word):
        return f"the {display(arena, word)} you name"
    canon = arena.resolve(word)
    if canon is not None and arena.kind_of(canon) == "person":
        return arena.display(canon).title()
    return f"the {display(arena, word)}"


def task_verb(task: Any, arena: Arena, catalogue: Catalogue | None = None) -> str:
    """The task as the robot announces one it cannot do ("I cannot hand over the coke ..."),
    and names what a question is for: the record's ``announce`` phrase (chosen by the
    params' kinds), else "do this"."""
    record = (catalogue or default_catalogue()).get(str(task.action_type))
    params = [str(p) for p in task.params]
    phrase = first_phrase(record.announce, params, param_kinds(arena)) if record is not None else None
    return phrase.render(params, arena_words(arena)) if phrase is not None else "do this"


def _is_category(arena: Arena, word: str | None) -> bool:
    return bool(word) and arena.kind_of(word or "") == "category"


def _any(arena: Arena, word: str | None) -> str:
    """ "any snacks" for a category, "the coke" for an object."""
    return f"any {display(arena, word)}" if _is_category(arena, word) else _the(arena, word)


def subtask_phrase(arena: Arena, sub: Subtask, place_hint: str | None = None) -> str | None:
    """What the robot will do for one subtask, in the infinitive ("look for the coke there");
    None for steps not worth saying (aligning, moving the arm)."""
    name, a1, a2 = sub.name, sub.arg(0), sub.arg(1)
    if name in ("go_to_place", "go_to_placement"):
        if a1 == COMMAND_POSITION:
            return "go back to where you gave me the command"
        return f"go to {_the(arena, a1)}"
    if name == "go_to":
        if _is_category(arena, a1):
            return f"go to where {_the(arena, a1)} usually are"
        return f"go to where {_the(arena, a1)} is"
    if name == "ask_which":
        return f"ask you which {display(arena, a1)} you mean"
    if name == "choose_placement":
        return f"choose where in {_the(arena, a1)} to put it"
    if name == "say_found":
        return None
    if name == "say_placed":
        return "tell you where I put it"
    if name == "go_to_person":
        return "go to them" if a1 in PERSON_WORDS or not a1 else f"go to {_the(arena, a1)}"
    if name == "find-object":
        if a1 in PERSON_WORDS:
            where = f" in {_the(arena, a2)}" if a2 else ""
            if a1 == "man_call":
                return f"look for the person calling me{where}"
            return f"look for a {_described(sub.args[2:])}{where}"
        if a1 and arena.kind_of(a1) == "person":
            return f"look for {_the(arena, a1)}" + (f" in {_the(arena, a2)}" if a2 else "")
        return f"look for {_any(arena, a1)} there"
    if name == "find-object-man":
        who = "the person calling me" if a1 == "man_call" else (
            _the(arena, a1) if a1 not in PERSON_WORDS else "a person")
        to = f" to {_the(arena, a2)}" if a2 else ""
        return f"find {who} and follow them{to}"
    if name == "ask_for":
        if _is_category(arena, a1):
            return f"ask you where to find {_any(arena, a1)}"
        return f"ask you where {_the(arena, a1)} is"
    if name == "grab manipulator":
        return "pick up the first one I see" if _is_category(arena, a1) else f"pick up {_the(arena, a1)}"
    if name == "drop manipulator":
        if a2 in ("operator", "me"):
            return "give it to you"
        if a2 in PERSON_WORDS:
            return "hand it over"
        if a2 and arena.kind_of(a2) == "person":
            return f"hand it to {_the(arena, a2)}"
        if a2 and arena.kind_of(a2) == "room":
            return f"put it on a placement of {_the(arena, a2)}"
        return f"put it on {_the(arena, a2)}"
    if name == "user_instruction":
        return INSTRUCTIONS.get(a1 or "", f"say {display(arena, a1)}" if a1 else "say that I am ready")
    if name == "guide":
        who = "them" if a1 in PERSON_WORDS or not a1 else _the(arena, a1)
        return f"guide {who} to {_the(arena, a2)}"
    if name == "greet":
        return "greet them" if a1 in PERSON_WORDS or not a1 else f"greet {_the(arena, a1)}"
    if name == "find-to-meet":
        return f"look for {_the(arena, a1)}" + (f" in {_the(arena, a2)}" if a2 else "")
    if name == "get_to_know":
        return "ask their name and remember their face"
    if name == "ask_name":
        return "ask their name if I do not know their face"
    if name == "count-objects":
        what = display(arena, sub.arg(1)) if sub.arg(1) else "objects"
        return f"count the {what} on {_the(arena, a1)}"
    if name == "count-people":
        return f"count the {people_words(description_of(tuple(a for a in sub.args[1:] if a)))[1]} there"
    if name == "compare-objects":
        return f"find the {display(arena, a1)} of them"
    if name == "say_answer":
        return ANSWERS.get(a1 or "", f"tell their {display(arena, a1)}" if a1 else "tell what I learnt")
    return None


#: What a ``say_answer`` tells, by its word (else "tell their name", "tell their pose").
ANSWERS = {"count": "tell you how many", "comparison": "tell you which one it is"}


def _described(words: Sequence[str | None]) -> str:
    """ "person", "person who is lying", "person wearing a red jacket" for a find's words."""
    try:
        return people_words(description_of(tuple(w for w in words if w)))[0]
    except CompileError:
        return "person"


def plan_sentence(phrases: Sequence[str]) -> str:
    """ "First I will A, then B, ... and finally Z." """
    said = [p for p in phrases if p]
    if not said:
        return "I have nothing to do."
    if len(said) == 1:
        return f"I will {said[0]}."
    if len(said) == 2:
        return f"First I will {said[0]}, and then {said[1]}."
    return f"First I will {said[0]}, then " + ", then ".join(said[1:-1]) + f", and finally {said[-1]}."


def failure_phrase(arena: Arena, sub: Subtask, where: str | None = None) -> str:
    """What the robot could not do, for "I could not ..." ("find the soup in the office")."""
    name, a1, a2 = sub.name, sub.arg(0), sub.arg(1)
    at = f" in {_the(arena, where)}" if where else ""
    if name in ("go_to_place", "go_to_placement", "go_to"):
        return f"get to {_the(arena, a1)}" if name != "go_to" else f"get to {_the(arena, a1)}"
    if name == "go_to_person":
        return "get to the person"
    if name == "find-object":
        return f"find {'anybody' if a1 in PERSON_WORDS else _any(arena, a1)}{at}"
    if name == "find-object-man":
        return "find the person to follow" if not a2 else f"follow the person to {_the(arena, a2)}"
    if name == "ask_for":
        return f"learn where to find {_any(arena, a1)}" if _is_category(arena, a1) else f"learn where {_the(arena, a1)} is"
    if name == "ask_which":
        return f"learn which {display(arena, a1)} you mean"
    if name == "choose_placement":
        return f"find a place in {_the(arena, a1)} to put it"
    if name in ("say_found", "say_placed"):
        return "tell you what I did"
    if name == "attend":
        return f"get close to {_the(arena, a1)}"
    if name in ("move manipulator", "grab manipulator"):
        return f"take {_the(arena, a1)}" if a1 not in ("person", "operator", "place") else "reach out my arm"
    if name == "drop manipulator":
        if a2 in PERSON_WORDS or (a2 and arena.kind_of(a2) == "person"):
            return f"hand over {_the(arena, a1)}"
        on = f"a placement of {_the(arena, a2)}" if a2 and arena.kind_of(a2) == "room" else _the(arena, a2)
        return f"put {_the(arena, a1)} on {on}"
    if name == "user_instruction":
        return INSTRUCTIONS.get(a1 or "", "do what you asked")
    if name == "guide":
        return f"guide the person to {_the(arena, a2)}"
    if name == "greet":
        return "greet the person"
    if name == "learn_person_info":
        return f"learn the person's {display(arena, a1)}"
    if name == "find-to-meet":
        return f"find {_the(arena, a1)}{at}"
    if name == "get_to_know":
        return f"get to know {_the(arena, a1)}"
    if name == "ask_name":
        return "learn the person's name"
    if name == "count-objects":
        return f"count the {display(arena, a2) if a2 else 'objects'} on {_the(arena, a1)}"
    if name == "count-people":
        return f"count the people{at}"
    if name == "compare-objects":
        return f"find the {display(arena, a1)} object on {_the(arena, a2)}"
    if name == "say_answer":
        return "tell what I learnt"
    return "do it"


def failure_sentence(what: str, reason: str) -> str:
    because = BECAUSE.get(reason, "")
    return f"I could not {what}{' ' + because if because else ''}. {phrases.GO_ON}"
