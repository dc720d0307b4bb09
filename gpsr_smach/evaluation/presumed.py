"""The world a command's ground truth presumes, so that the command can succeed: who stands
where looking how, and which objects stand on which placement.

The generator's staging facts (`CommandJob.objects`, `.people`) name what the command names.
What it describes but does not name is settled here from the truth task list, the same on
every run of the command (choices by the command's index):

- a person described by gesture, posture or clothes (``find_person_in_room [man, kitchen,
  red, jacket]``) is played by an arena person the command does not name, given those looks
  (`Actor`); so is the person a ``tell_person_info`` asks about, and the one it tells;
- a person to meet (``meet_person``) is staged unknown to the robot: meeting is learning
  their face; one to be found elsewhere after (``meetNameAtLocThenFindInRm``) walks there
  once met (``after_met``);
- "a drink" (a category) is one object of the category put at the place;
- a count puts one to three of the things counted there (objects of the category on the
  placement; people with the looks in the room); a comparison two or three objects.

What the arena already has there stays: the judge counts from the simulator's truth.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable
from dataclasses import dataclass, field, replace
from typing import Any

from interpretation.actions import Catalogue, default_catalogue
from sim_bridge.person_staging import PersonStaging
from world_model.attributes import Clothes, Colour, Garment, Gesture, Posture, parse_value

from .jobs import CommandJob

#: The generator's placeholders for people it does not name.
UNNAMED_PERSON = "man"
CALLING_PERSON = "man_call"
UNNAMED = (UNNAMED_PERSON, CALLING_PERSON)
#: How many of a counted or compared thing a command's staging adds at most.
MOST_STAGED = 3


@dataclass(frozen=True)
class Looks:
    """What a described person looks like (None: anything)."""

    gesture: Gesture | None = None
    posture: Posture | None = None
    clothes: Clothes | None = None

    @property
    def described(self) -> bool:
        return any(v is not None for v in (self.gesture, self.posture, self.clothes))

    def staging(self, at: str) -> PersonStaging:
        return PersonStaging(at=at, posture=self.posture, gesture=self.gesture, clothes=self.clothes)


def looks_of(words: Iterable[str]) -> Looks:
    """The looks a task's description params say: a gesture, a posture, or a colour then a
    garment (``["red", "jacket"]``); other words are ignored."""
    gesture = posture = colour = garment = None
    for word in words:
        gesture = gesture or parse_value(Gesture, word)
        posture = posture or parse_value(Posture, word)
        colour = colour or parse_value(Colour, word)
        garment = garment or parse_value(Garment, word)
    clothes = Clothes(colour, garment) if colour is not None and garment is not None else None
    return Looks(gesture, posture, clothes)


@dataclass
class Presumed:
    """The staging of one command, and who plays whom (for the judge)."""

    #: object -> placement (or a room without placements: the floor)
    objects: dict[str, str] = field(default_factory=dict)
    #: arena person -> their staging
    people: dict[str, PersonStaging] = field(default_factory=dict)
    #: task step -> the arena person the task is about (the one found, asked about, counted
    #: first; a named person is themself)
    actors: dict[int, str] = field(default_factory=dict)
    #: task step -> the second person of a task (the one `tell_person_info` tells)
    told: dict[int, str] = field(default_factory=dict)
    #: a stand-in for an unnamed person -> the place and the description words the command
    #: gave (anyone else there who fits them would do as well: the judge accepts them too)
    described: dict[str, tuple[str, tuple[str, ...]]] = field(default_factory=dict)
    #: a word the command left unsaid -> what the operator answers for it (``room`` -> the
    #: room meant; the judge reads the task's param as that)
    answers: dict[str, str] = field(default_factory=dict)

    def person_at(self, name: str, staging: PersonStaging) -> None:
        old = self.people.get(name)
        self.people[name] = staging if old is None else _merge(old, staging)

    def standing_up(self, arena: Any) -> None:
        """A person who lies in the arena (in their bed) and is staged elsewhere without a
        posture said stands there: nobody lies on the floor by a cupboard to be met."""
        for name, staged in self.people.items():
            spec = arena.people.get(name)
            if staged.posture is None and getattr(spec, "posture", None) == Posture.LYING:
                self.people[name] = replace(staged, posture=Posture.STANDING)


def _merge(old: PersonStaging, new: PersonStaging) -> PersonStaging:
    """A person staged twice (found, then described again): the first place, every look."""
    return replace(old, posture=old.posture or new.posture, gesture=old.gesture or new.gesture,
                   clothes=old.clothes or new.clothes,
                   known=old.known if old.known is not None else new.known)


class _Casting:
    """Picks arena people and objects the command does not name, in a stable order."""

    def __init__(self, job: CommandJob, arena: Any, presumed: Presumed) -> None:
        self.arena, self.index, self.presumed = arena, job.index, presumed
        words = {str(p) for t in job.tasks for p in t.get("params", [])}
        self.named_people = {n for n in arena.people if n in words}
        self.named_objects = {n for n in arena.objects if n in words}

    def person(self, looks: Looks = Looks(), waving: bool = False) -> str | None:
        """An arena person not named and not cast yet; one who already looks the part first."""
        taken = self.named_people | set(self.presumed.people)
        pool = [n for n in sorted(self.arena.people) if n not in taken]
        if not pool:
            return None
        wanted = Gesture.WAVING if waving else looks.gesture
        fitting = [n for n in pool if wanted is not None and self.arena.people[n].gesture == wanted]
        pool = fitting or pool
        return pool[self.index % len(pool)]

    def objects_of(self, category: str | None, many: int) -> list[str]:
        """Up to ``many`` arena objects (of the category) not named and not placed yet."""
        taken = self.named_objects | set(self.presumed.objects)
        pool = [n for n in sorted(self.arena.objects) if n not in taken
                and (category is None or self.arena.objects[n].category == category)]
        start = self.index % len(pool) if pool else 0
        return (pool[start:] + pool[:start])[:many]

    def how_many(self, salt: int) -> int:
        return 1 + (self.index + salt) % MOST_STAGED


def _category(arena: Any, word: str) -> str | None:
    canon = arena.resolve(word) or word
    return canon if canon in arena.categories else None


#: A presumption: (task params, task step, casting, presumed so far, the person of the task
#: before) -> the arena person the task is about ("" for none).
Presumption = Callable[[list[str], int, "_Casting", Presumed, str], str]


def _person_found(params: list[str], step: int, cast: _Casting, presumed: Presumed, before: str) -> str:
    """[man|man_call, place, looks...]: a stand-in with the looks; [name, place]: them; [place]:
    anyone there."""
    arena = cast.arena
    if params and params[0] in UNNAMED:
        looks = looks_of(params[2:])
        actor = cast.person(looks, waving=params[0] == CALLING_PERSON)
        if actor is not None and len(params) > 1:
            presumed.person_at(actor, looks.staging(params[1]))
            words = tuple(params[2:]) or ((Gesture.WAVING.value,) if params[0] == CALLING_PERSON else ())
            presumed.described[actor] = (params[1], words)
        return actor or ""
    if params and params[0] in arena.people:
        met = presumed.people.get(params[0])
        if met is not None and met.known is False and len(params) > 1 and met.at != params[1]:
            # "meet Anna at the dining table then find her in the living room": she goes there
            presumed.people[params[0]] = replace(met, after_met=params[1])
        elif len(params) > 1:
            presumed.person_at(params[0], PersonStaging(at=params[1]))
        return params[0]
    actor = cast.person() if params else None
    if actor is not None:
        presumed.person_at(actor, PersonStaging(at=params[0]))
    return actor or ""


def _person_met(params: list[str], step: int, cast: _Casting, presumed: Presumed, before: str) -> str:
    """[name, place]: they are there, and the robot does not know their face yet."""
    if len(params) != 2 or params[0] not in cast.arena.people:
        return ""
    presumed.person_at(params[0], PersonStaging(at=params[1], known=False))
    return params[0]


def _person_asked_about(params: list[str], step: int, cast: _Casting, presumed: Presumed, before: str) -> str:
    """[info, place, place2?]: someone at the place (and someone else at place2, told)."""
    actor = cast.person() if len(params) >= 2 else None
    if actor is None:
        return ""
    presumed.person_at(actor, PersonStaging(at=params[1]))
    other = cast.person() if len(params) == 3 else None
    if other is not None:
        presumed.person_at(other, PersonStaging(at=params[2]))
        presumed.told[step] = other
    return actor


def _people_counted(params: list[str], step: int, cast: _Casting, presumed: Presumed, before: str) -> str:
    """[room, looks...]: one to three people with the looks in the room."""
    looks = looks_of(params[1:])
    for _ in range(cast.how_many(step) if params else 0):
        actor = cast.person(looks)
        if actor is None:
            break
        presumed.person_at(actor, looks.staging(params[0]))
    return ""


def _objects_counted(params: list[str], step: int, cast: _Casting, presumed: Presumed, before: str) -> str:
    """[category?, placement]: one to three objects (of the category) on the placement."""
    if params:
        category = _category(cast.arena, params[0]) if len(params) == 2 else None
        for obj in cast.objects_of(category, cast.how_many(step)):
            presumed.objects[obj] = params[-1]
    return ""


def _objects_compared(params: list[str], step: int, cast: _Casting, presumed: Presumed, before: str) -> str:
    """[comparison, placement, category?]: two or three objects (of the category) there."""
    if len(params) >= 2:
        category = _category(cast.arena, params[2]) if len(params) == 3 else None
        for obj in cast.objects_of(category, min(cast.how_many(step) + 1, MOST_STAGED)):
            presumed.objects[obj] = params[1]
    return ""


def _object_there(params: list[str], step: int, cast: _Casting, presumed: Presumed, before: str) -> str:
    """[category, place]: one object of the category there (a named object the generator
    staged already)."""
    arena = cast.arena
    category = _category(arena, params[0]) if len(params) == 2 else None
    if category is not None and not any(p == params[1] and arena.objects[o].category == category
                                        for o, p in presumed.objects.items() if o in arena.objects):
        for obj in cast.objects_of(category, 1):
            presumed.objects[obj] = params[1]
    return ""


def _person_before(params: list[str], step: int, cast: _Casting, presumed: Presumed, before: str) -> str:
    """[person, ...]: a named person, or ``man``: the one an earlier task was about."""
    return params[0] if params and params[0] in cast.arena.people else before


PRESUMES: dict[str, Presumption] = {
    "person_found": _person_found,
    "person_met": _person_met,
    "person_asked_about": _person_asked_about,
    "people_counted": _people_counted,
    "objects_counted": _objects_counted,
    "objects_compared": _objects_compared,
    "object_there": _object_there,
    "person_before": _person_before,
}


def presume(job: CommandJob, arena: Any, catalogue: Catalogue | None = None) -> Presumed:
    """The world the command's truth presumes (see the module's docstring): each task's record
    names its presumption (``evaluation.presumes``)."""
    records = catalogue or default_catalogue()
    presumed = Presumed(objects=dict(job.objects), answers=dict(job.answers))
    cast = _Casting(job, arena, presumed)
    for name, place in sorted(job.people.items()):
        if name not in UNNAMED and name in arena.people:
            presumed.person_at(name, PersonStaging(at=place))
    before = ""
    for task in job.tasks:
        step = int(task.get("step", 0))
        record = records.get(str(task.get("action_type", "")))
        presumption = PRESUMES.get(record.evaluation.presumes) if record is not None else None
        if presumption is None:
            continue
        who = presumption([str(p) for p in task.get("params", [])], step, cast, presumed, before)
        if who:
            presumed.actors[step] = who
            before = who
    # an unnamed person the generator placed whom no task cast (its record presumes nothing)
    for placeholder, place in sorted(job.people.items()):
        if placeholder in UNNAMED and not presumed.actors:
            actor = cast.person(waving=placeholder == CALLING_PERSON)
            if actor is not None:
                presumed.person_at(actor, PersonStaging(at=place))
    presumed.standing_up(arena)
    return presumed
