"""Whether a command was solved, judged as a referee would: from the simulator's truth after
the command and what the robot said, against the ground-truth task list, never from the
executor's own outcome alone.

Each task's record names its check (``evaluation.judge``): the object is on the placement
asked (`object_placed`), in the operator's hands (`object_delivered`), in the hands of the
person found (`object_handed`); the person guided is in the room of the place asked
(`person_guided`); the robot said the true count, the true winner of a comparison, the true
name, pose or gesture of the person (`said_*`: the truth read before the command ran). A
task without a check is judged by its outcome. A command is solved when the executor
reports it succeeded and every check holds.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass, field
from typing import Any

from interpretation.actions import EXIT, Catalogue, default_catalogue
from world_model.attributes import GESTURE_PHRASES, Clothes, Gesture, comparison_key, parse_value

from .presumed import Presumed, looks_of

#: The robot stands this close to a person it followed when they stopped (metres).
FOLLOW_NEAR = 3.0
_NUMBER_WORDS = {w: n for n, w in enumerate(
    "zero one two three four five six seven eight nine ten eleven twelve".split())}
_WORD = re.compile(r"[a-z0-9']+")


@dataclass(frozen=True)
class Scene:
    """What the judge reads: the truth's entities by name (``x``, ``y``, ``room``,
    ``location``, ``held_by``, ``posture``, ``gesture``, ``clothes``; EntityState or alike)
    before and after the command, and the robot's words during it."""

    before: Mapping[str, Any]
    after: Mapping[str, Any]
    speech: tuple[str, ...] = ()


@dataclass(frozen=True)
class Verdict:
    """The judge's finding: solved or not, and what did not hold."""

    solved: bool
    problems: tuple[str, ...] = ()
    #: how many tasks had a check beyond their outcome
    checked: int = 0


@dataclass(frozen=True)
class _Case:
    arena: Any
    presumed: Presumed
    scene: Scene
    step: int
    last: bool

    @property
    def said(self) -> str:
        return " ".join(self.scene.speech).lower()

    def sentences_about(self, name: str) -> list[str]:
        """The robot's sentences that mention the place or thing (by its display name)."""
        words = self.arena.display(name).lower()
        return [s.lower() for s in self.scene.speech if words in s.lower()]


    def people_meant(self, person: str) -> set[str]:
        """Who would do for a task's person: a named person themself; for a stand-in of a
        described person ("the waving person in the kitchen") anyone who, before the command,
        was in that place's room and fitted the description."""
        if person not in self.presumed.described:
            return {person} if person else set()
        place, words = self.presumed.described[person]
        room = _room(self.arena, place)
        return {person} | {n for n, e in self.scene.before.items()
                           if getattr(e, "kind", "") == "person" and e.room == room and _looks_match(e, words)}


Check = Callable[[list[str], _Case], str | None]


#: A person or the robot taken to a door ("guide him to the exit") ends this close to it (m).
AT_DOOR = 2.5


def _room(arena: Any, place: str) -> str:
    return str(arena.room_of(place) or place)


def _at(arena: Any, place: str, thing: Any) -> bool:
    """Whether a truth entity is at a place: in its room, or for a door (which is in no
    room), within `AT_DOOR` of its middle."""
    # "the exit" is the entrance door when the arena names nothing so
    name = arena.entrance_door if place == EXIT and arena.kind_of(place) is None else arena.resolve(place) or place
    door = arena.doors.get(name)
    if door is not None:
        return bool(((thing.x - door.center[0]) ** 2 + (thing.y - door.center[1]) ** 2) ** 0.5 <= AT_DOOR)
    return bool(thing.room == _room(arena, place))


def _objects_meant(arena: Any, word: str, scene: Scene) -> list[str]:
    """The object a param names, or for a category every object of it in the truth."""
    if word in arena.objects:
        return [word]
    canon = arena.resolve(word) or word
    return sorted(n for n in scene.after if n in arena.objects and arena.objects[n].category == canon)


def _number_in(sentence: str) -> int | None:
    """The count a sentence tells: a digit or number word; "no"/"not ... any" is zero."""
    words = _WORD.findall(sentence)
    for word in words:
        if word.isdigit():
            return int(word)
        if word in _NUMBER_WORDS and word != "zero":
            return _NUMBER_WORDS[word]
    if "no" in words or ("not" in words and "any" in words) or "zero" in words:
        return 0
    return None


def _count_told(sentences: list[str], expected: int, what: str) -> str | None:
    told = [n for n in (_number_in(s) for s in sentences) if n is not None]
    if not told:
        return f"the robot never told how many {what}"
    if told[-1] != expected:
        return f"the robot said {told[-1]} {what}, the truth is {expected}"
    return None


# ------------------------------------------------------------------------- the checks
def robot_at(params: list[str], case: _Case) -> str | None:
    """[place], the command's last task: the robot is in the place's room."""
    if not case.last or not params:
        return None
    robot = case.scene.after.get("robot")
    if robot is None or _at(case.arena, params[0], robot):
        return None
    return f"the robot is in {robot.room or 'no room'!r}, not at the {case.arena.display(params[0])}"


def object_placed(params: list[str], case: _Case) -> str | None:
    """[placement|room, object|category]: the object stands there (on the placement; in the
    room, on a placement of it), not in the robot's hand."""
    if len(params) != 2:
        return None
    place, arena = params[0], case.arena
    named = params[1] in arena.objects
    for name in _objects_meant(arena, params[1], case.scene):
        now, was = case.scene.after[name], case.scene.before.get(name)
        # of a category, the one the robot moved (one standing there already does not count)
        moved = named or was is None or getattr(was, "location", "") != getattr(now, "location", "")
        there = (now.location == place if place in arena.locations
                 else now.room == _room(arena, place) and bool(now.location))
        if there and moved and not now.held_by:
            return None
    return f"no {arena.display(params[1])} was put on the {arena.display(place)}"


def object_delivered(params: list[str], case: _Case) -> str | None:
    """[object|category, current_loc]: the operator holds it."""
    names = _objects_meant(case.arena, params[0], case.scene) if params else []
    if any(case.scene.after[n].held_by == "operator" for n in names):
        return None
    return f"the operator does not hold the {case.arena.display(params[0]) if params else 'object'}"


def object_handed(params: list[str], case: _Case) -> str | None:
    """[object|category]: the person the task before found holds it."""
    person = case.presumed.actors.get(case.step, "")
    names = _objects_meant(case.arena, params[0], case.scene) if params else []
    if any(case.scene.after[n].held_by in case.people_meant(person) for n in names):
        return None
    holders = sorted({case.scene.after[n].held_by for n in names} - {""})
    return f"{person or 'the person'} does not hold it (held by: {', '.join(holders) or 'nobody'})"


def person_guided(params: list[str], case: _Case) -> str | None:
    """[person, place]: the person is in the place's room."""
    person = case.presumed.actors.get(case.step, "")
    if len(params) != 2 or not person:
        return None
    place = params[1]
    for name in sorted(case.people_meant(person)):
        was, now = case.scene.before.get(name), case.scene.after.get(name)
        if now is not None and _at(case.arena, place, now) and (name == person or not _at(case.arena, place, was)):
            return None
    got = getattr(case.scene.after.get(person), "room", "")
    return f"{person} is in {got or 'no room'!r}, not at the {case.arena.display(place)}"


def person_followed(params: list[str], case: _Case) -> str | None:
    """[person, place?]: the person at the place (and the robot too, when nothing comes after);
    without a place, the command's last task: the robot close to the person where they
    stopped."""
    person = case.presumed.actors.get(case.step, "")
    robot = case.scene.after.get("robot")
    followed = [case.scene.after[n] for n in sorted(case.people_meant(person)) if n in case.scene.after]
    if robot is None or not followed:
        return None
    if len(params) == 2:
        place = params[1]
        if (not case.last or _at(case.arena, place, robot)) and any(_at(case.arena, place, t) for t in followed):
            return None
        return (f"the robot is in {robot.room or 'no room'!r} and {person} in {followed[0].room!r}, "
                f"not at the {case.arena.display(place)}")
    if not case.last:
        return None
    gap = min(((robot.x - t.x) ** 2 + (robot.y - t.y) ** 2) ** 0.5 for t in followed)
    return None if gap <= FOLLOW_NEAR else f"the robot ended {gap:.1f} m from {person}"


def said_hello(params: list[str], case: _Case) -> str | None:
    """The robot greeted."""
    return None if re.search(r"\b(hello|hi)\b", case.said) else "the robot never said hello"


def said_objects_count(params: list[str], case: _Case) -> str | None:
    """[category?, placement]: the count told is the truth's (before the command)."""
    if not params:
        return None
    placement, arena = params[-1], case.arena
    category = (arena.resolve(params[0]) or params[0]) if len(params) == 2 else None
    expected = sum(1 for n, e in case.scene.before.items()
                   if n in arena.objects and getattr(e, "location", "") == placement
                   and not getattr(e, "held_by", "")
                   and (category is None or arena.objects[n].category == category))
    return _count_told(case.sentences_about(placement), expected, f"objects on the {placement}")


def _looks_match(entity: Any, words: Iterable[str]) -> bool:
    looks = looks_of(words)
    if looks.posture is not None and entity.posture != looks.posture:
        return False
    if looks.gesture is not None and parse_value(Gesture, entity.gesture or "") != looks.gesture:
        return False
    if looks.clothes is not None:
        colour, _, garment = (entity.clothes or "").partition(" ")
        worn = looks_of([colour, garment]).clothes
        return worn == Clothes(looks.clothes.colour, looks.clothes.garment)
    return True


def said_people_count(params: list[str], case: _Case) -> str | None:
    """[room, looks...]: the count told is the truth's people in the room with the looks."""
    if not params:
        return None
    room = params[0]
    expected = sum(1 for e in case.scene.before.values()
                   if getattr(e, "kind", "") == "person" and e.room == room and _looks_match(e, params[1:]))
    return _count_told(case.sentences_about(room), expected, f"people in the {room}")


def said_extreme(params: list[str], case: _Case) -> str | None:
    """[comparison, placement, category?]: the robot named the truth's winner among the objects
    on the placement (of the category)."""
    if len(params) < 2:
        return None
    arena, placement = case.arena, params[1]
    category = (arena.resolve(params[2]) or params[2]) if len(params) == 3 else None
    there = [arena.objects[n] for n, e in case.scene.before.items()
             if n in arena.objects and getattr(e, "location", "") == placement
             and (category is None or arena.objects[n].category == category)]
    if not there:
        return None  # nothing to compare: the robot must say so, the outcome tells
    best = max(comparison_key(params[0], o) for o in there)
    winners = [o.name for o in there if comparison_key(params[0], o) == best]
    if any(arena.display(w).lower() in case.said for w in winners):
        return None
    return f"the robot did not name the {params[0]} one, {arena.display(winners[0])}"


def said_person_info(params: list[str], case: _Case) -> str | None:
    """[name|pose|gesture, place, place2?]: the robot said the person's true name, posture or
    gesture."""
    person = case.presumed.actors.get(case.step, "")
    entity = case.scene.before.get(person)
    if len(params) < 2 or entity is None:
        return None
    info = params[0]
    if info == "name":
        want = case.arena.display(person).lower()
    elif info == "pose":
        want = str(entity.posture)
    else:
        gesture = parse_value(Gesture, entity.gesture or "")
        want = GESTURE_PHRASES[gesture] if gesture is not None else "not"
    return None if want in case.said else f"the robot did not tell the {info} of {person} ({want!r})"


CHECKS: dict[str, Check] = {
    "robot_at": robot_at,
    "object_placed": object_placed,
    "object_delivered": object_delivered,
    "object_handed": object_handed,
    "person_guided": person_guided,
    "person_followed": person_followed,
    "said_hello": said_hello,
    "said_objects_count": said_objects_count,
    "said_people_count": said_people_count,
    "said_extreme": said_extreme,
    "said_person_info": said_person_info,
}


def judge(tasks: list[dict[str, Any]], outcome_succeeded: bool, arena: Any, presumed: Presumed,
          scene: Scene, catalogue: Catalogue | None = None) -> Verdict:
    """The verdict on one command: every truth task's check (its record's
    ``evaluation.judge``) against the scene, and the executor's outcome."""
    records = catalogue or default_catalogue()
    problems: list[str] = [] if outcome_succeeded else ["the executor did not report success"]
    checked = 0
    for i, task in enumerate(tasks):
        record = records.get(str(task.get("action_type", "")))
        check = CHECKS.get(record.evaluation.judge) if record is not None else None
        if check is None:
            continue
        case = _Case(arena, presumed, scene, int(task.get("step", i + 1)), last=i == len(tasks) - 1)
        # a word the command left unsaid reads as what the operator answered ("the room")
        params = [presumed.answers.get(str(p), str(p)) for p in task.get("params", [])]
        problem = check(params, case)
        checked += 1
        if problem:
            problems.append(f"task {case.step}: {problem}")
    return Verdict(solved=not problems, problems=tuple(problems), checked=checked)


@dataclass
class SpeechLog:
    """The robot's words as heard on its speech topic; `since(mark)` the ones after a mark."""

    lines: list[str] = field(default_factory=list)

    def mark(self) -> int:
        return len(self.lines)

    def since(self, mark: int) -> tuple[str, ...]:
        return tuple(self.lines[mark:])
