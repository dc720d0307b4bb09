"""Open Challenge behaviours (thesis section 5.1.3): answer questions about the world and about
the robot, explain a plan before running it, and check a belief by going to look.

Everything here is plain Python over the world model: answers read the robot's beliefs
(`world_model.queries`), never the simulator's truth. The belief check is split so that the
dialogue machine can run it with the robot's skills: `plan_check` says where to go and what to
look for, `conclude_check` turns what perception reported into an updated belief and a sentence
("I gave the coke to Anna, but she does not have it now. I see it on the kitchen table.").
"""

from __future__ import annotations

import datetime as dt
import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

from gpsr_smach import phrases
from interpretation.actions import (
    Catalogue,
    WordStyle,
    default_catalogue,
    first_phrase,
    param_kinds,
)
from interpretation.requests import Request
from interpretation.tasks import Task, TaskList
from world_model import queries
from world_model.arena import Arena, Pose2D
from world_model.beliefs import HELD_BY_PERSON, STATUS_GIVEN
from world_model.world import WorldModel, WorldModelError

#: An object perceived within this distance (metres) of a person counts as being with them.
WITH_PERSON_RADIUS = 0.9

Clock = Callable[[], dt.datetime]


@dataclass(frozen=True)
class Answer:
    """What the robot says to a request, and the structured answer behind it (for traces)."""

    kind: str
    sentence: str
    data: object = None


# --------------------------------------------------------------------------- questions


def answer(model: WorldModel, request: Request, now: dt.datetime | None = None) -> Answer:
    """Answer a question (`Request.is_question`) from the robot's beliefs; never raises."""
    arena = model.arena
    kind, params = request.kind, request.params
    try:
        if kind == "where_is":
            a: object = queries.where_is(model, params[0])
        elif kind == "who_has":
            a = queries.who_has(model, params[0])
        elif kind == "what_is_at":
            a = queries.what_is_at(model, params[0])
        elif kind == "how_many_people":
            a = queries.how_many_people(model, params[0] if params else None)
        elif kind == "describe_what_you_see":
            a = queries.describe_what_you_see(model)
        elif kind == "about_person":
            a = queries.about_person(model, params[0])
        elif kind == "uncertain":
            a = queries.uncertain(model)
        elif kind == "robot_fact":
            return Answer(kind, phrases.robot_fact(arena.robot_facts, params[0], now or dt.datetime.now()))
        elif kind == "arena_question":
            q = arena.questions[int(params[0])]
            return Answer(kind, q.answer if q.answer.endswith(".") else q.answer + ".", q)
        else:
            return Answer(kind, phrases.CANNOT_ANSWER)
    except (IndexError, ValueError, WorldModelError) as exc:
        return Answer(kind, phrases.cannot_answer(exc))
    return Answer(kind, str(getattr(a, "sentence", "")), a)


# --------------------------------------------------------------------------- explaining a plan

def _d(word: str) -> str:
    return word.replace("_", " ")


def _plain(word: str, style: str) -> str:
    """A param in an explanation: the word as said, "Anna" for a title."""
    return _d(word).title() if style == "title" else _d(word)


def _placed(arena: Arena) -> WordStyle:
    """A param in an explanation when the arena is known: as `_plain`, and "in the kitchen" /
    "at the desk" for the ``place`` and ``from`` styles."""
    def word(w: str, style: str) -> str:
        if style in ("place", "from"):
            room = (arena.resolve(w) or w) in arena.rooms
            return f"{'in' if room else 'at' if style == 'place' else 'from'} the {_d(w)}"
        return _plain(w, style)
    return word


def explain_plan(tasks: TaskList | Sequence[Task], catalogue: Catalogue | None = None,
                 arena: Arena | None = None) -> str:
    """The plan in the robot's words, step by step: what each task will make it do (its
    record's ``explain`` phrase; the action type's words for one without). With the arena,
    phrases are chosen by the kinds of the params too (`interpretation.actions.param_kinds`:
    "look for a snacks in the kitchen and take the first I find" for a category, "ask you
    which room you mean before I start" for a marker); without it, by their count and words."""
    records = catalogue or default_catalogue()
    kinds = param_kinds(arena) if arena is not None else None
    words = _placed(arena) if arena is not None else _plain
    steps = []
    for t in tasks:
        record = records.get(t.action_type)
        params = list(t.params)
        say = first_phrase(record.explain, params, kinds) if record is not None else None
        phrase = say.render(params, words) if say is not None else \
            f"{_d(t.action_type)} {' '.join(map(_d, t.params))}"
        steps.append(f"step {t.step}, I will {phrase}")
    if not steps:
        return "I have no plan yet."
    return f"My plan has {len(steps)} step{'s' if len(steps) != 1 else ''}: " + "; ".join(steps) + "."


# --------------------------------------------------------------------------- checking a belief


@dataclass(frozen=True)
class BeliefCheck:
    """Where to go and what to look for to check one belief, and what the robot believed."""

    kind: str                    # "verify_holder" | "verify_location"
    obj: str
    person: str | None
    place: str | None            # a fixed place to navigate to (placement or room)
    pose: Pose2D | None          # or a pose (where the person is believed to be)
    room: str | None
    believed: str                # what the robot believed, as a sentence


@dataclass(frozen=True)
class Sighting:
    """One thing perception reported while checking (a Detection, reduced)."""

    name: str
    kind: str                    # "object" | "person"
    x: float
    y: float
    location: str = ""
    room: str = ""


@dataclass(frozen=True)
class CheckOutcome:
    """What the check found: whether the belief held, and the sentence the robot says."""

    confirmed: bool
    sentence: str
    seen_at: str | None = None   # where the object was seen instead, if it was
    updates: tuple[str, ...] = field(default_factory=tuple)


def plan_check(model: WorldModel, request: Request) -> BeliefCheck:
    """How to check the belief a verify request names."""
    arena = model.arena
    obj = request.params[0]
    if request.kind == "verify_holder":
        person = request.params[1]
        holder = queries.who_has(model, obj)
        item = model.item(person)
        pose = model.stand_pose_of(person) or model.pose_of(person)
        room = item.room if item is not None and item.room else arena.room_of(person)
        place = None if pose is not None else room
        return BeliefCheck(request.kind, obj, person, place, pose, room, holder.sentence)
    place = request.params[1]
    return BeliefCheck(request.kind, obj, None, place, None, arena.room_of(place),
                       queries.where_is(model, obj).sentence)


def conclude_check(model: WorldModel, check: BeliefCheck, sightings: Sequence[Sighting],
                   time: float) -> CheckOutcome:
    """Compare what perception reported with the belief; update the belief; explain a contradiction."""
    arena = model.arena
    the_obj = f"the {arena.display(check.obj)}"
    objects = [s for s in sightings if s.kind == "object" and s.name == check.obj]
    updates: list[str] = []
    if check.kind == "verify_holder":
        assert check.person is not None
        person_name = arena.display(check.person).title()
        pronoun = _pronoun(arena, check.person)
        people = [s for s in sightings if s.kind == "person" and s.name == check.person]
        item = model.item(check.obj)
        gave = (item is not None and item.status == STATUS_GIVEN and item.possession is not None
                and item.possession.kind == HELD_BY_PERSON and item.possession.holder == check.person)
        if not people:
            return CheckOutcome(False, f"I went to look, but I could not find {person_name}, "
                                       f"so I cannot tell whether {pronoun} has {the_obj}.")
        who = people[0]
        with_her = [o for o in objects if math.hypot(o.x - who.x, o.y - who.y) <= WITH_PERSON_RADIUS]
        model.person_seen(check.person, Pose2D(who.x, who.y, 0.0), time, room=who.room or None)
        updates.append(f"person_seen {check.person}")
        if with_her:
            return CheckOutcome(True, f"Yes, {person_name} has {the_obj}; I just saw it with "
                                      f"{_object_pronoun(pronoun)}.", None, tuple(updates))
        before = (f"I gave {the_obj} to {person_name}" if gave else f"I believed {person_name} had {the_obj}")
        sentence = f"{before}, but {pronoun} does not have it now."
        elsewhere = next((o for o in objects if o.location), None)
        if elsewhere is not None:
            model.seen_at(check.obj, elsewhere.location, time, pose=Pose2D(elsewhere.x, elsewhere.y, 0.0))
            updates.append(f"seen_at {check.obj} {elsewhere.location}")
            sentence += f" I see it on the {arena.display(elsewhere.location)}."
            return CheckOutcome(False, sentence, elsewhere.location, tuple(updates))
        sentence += " I don't know where it is now."
        return CheckOutcome(False, sentence, None, tuple(updates))
    place = check.place or ""
    here = [o for o in objects if o.location == place or (not o.location and o.room == place)]
    if here:
        model.seen_at(check.obj, place, time, pose=Pose2D(here[0].x, here[0].y, 0.0))
        return CheckOutcome(True, f"Yes, {the_obj} is on the {arena.display(place)}; I just saw it there.",
                            place, (f"seen_at {check.obj} {place}",))
    item = model.item(check.obj)
    believed_there = item is not None and item.zone == place
    model.not_found_at(check.obj, place, time)
    updates.append(f"not_found_at {check.obj} {place}")
    sentence = (f"I believed {the_obj} was on the {arena.display(place)}, but it is not there now."
                if believed_there else f"No, {the_obj} is not on the {arena.display(place)}.")
    elsewhere = next((o for o in objects if o.location and o.location != place), None)
    if elsewhere is not None:
        model.seen_at(check.obj, elsewhere.location, time)
        updates.append(f"seen_at {check.obj} {elsewhere.location}")
        sentence += f" I see it on the {arena.display(elsewhere.location)}."
    return CheckOutcome(False, sentence, elsewhere.location if elsewhere else None, tuple(updates))


def _pronoun(arena: Arena, person: str) -> str:
    spec = arena.people.get(person)
    gender = spec.gender if spec is not None else None
    return {"female": "she", "male": "he"}.get(gender or "", "they")


def _object_pronoun(subject: str) -> str:
    return {"she": "her", "he": "him"}.get(subject, "them")
