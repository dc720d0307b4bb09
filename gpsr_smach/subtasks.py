"""Subtask builders: one thesis subtask (go_to_place, find-object, grab manipulator, ...) ->
one SMACH state: a skill call in its `AttemptBudget` (``<LABEL>_ATTEMPTS``, with the
recovery steps between attempts), or a small machine of them.

Everything the robot needs to know at run time is read when the state runs, never fixed at
compile time and never taken from the simulator: where an object is from the world model;
what the plan learnt (the person found, the words heard, the answer, the task's object
search, the command position, the object chosen for a category, the placement chosen in a
room, the room the operator named) from the plan's userdata, through declared keys
(`PlanKey`; the last three: `gpsr_smach.unsaid_subtasks`).
"""

from __future__ import annotations

import datetime as _dt
import logging
import math
import re
from collections.abc import Callable, Mapping
from typing import Any

import smach_compat as smach
from gpsr_smach import phrases, unsaid
from gpsr_smach.build_env import (
    SUB_OUTCOMES,
    BuildEnv,
    PlanKey,
    attempts,
    canon,
    chain,
    child_label,
    finish_transitions,
    initial_userdata,
    is_arena_person,
)
from gpsr_smach.decomposition import COMMAND_POSITION, PERSON_WORDS, Subtask
from gpsr_smach.errors import CompileError
from gpsr_smach.people_subtasks import (
    build_ask_name,
    build_compare_objects,
    build_count_objects,
    build_count_people,
    build_get_to_know,
    description_of,
)
from gpsr_smach.plan_context import TaskRun
from gpsr_smach.recovery import (
    SEARCH_KEY,
    AskAgain,
    ComeAlongAgain,
    ObjectSearch,
    ObjectViewpoints,
    PersonViewpoints,
    placements_to_search,
    search_budget,
    search_of,
)
from gpsr_smach.unsaid_subtasks import (
    ASK_WHICH,
    build_ask_which,
    build_choose_placement,
    build_say_found,
    build_say_placed,
    mapped,
    object_arg,
    place_arg,
    placement_arg,
)
from states.action_state import ATTEMPT_KEY, FAILURES, PREEMPTED, FromUserdata, from_key
from states.attempts import AttemptBudget, expose_keys
from states.attend import AttendState
from states.errors import GoalUnavailable
from states.find_objects import FindObjectsState
from states.find_people import FindPeopleState
from states.follow_person import FollowPersonState
from states.grasp import GraspState
from states.guide_person import GuidePersonState
from states.listen import ListenState
from states.move_arm import MoveArmState
from states.navigate import NavigateState, NavTarget
from states.release import ReleaseState
from states.say import SayState
from world_model.arena import Arena, Pose2D
from world_model.arena.model import POSTURES
from world_model.beliefs import OBJECT, STATUS_HELD
from world_model.geometry import angle_difference
from world_model.reasons import Reason
from world_model.world import WorldModel, WorldModelError

log = logging.getLogger(__name__)

ARRIVED = 0.35  # metres: the robot counts as already at a pose
#: ... and, for a pose with its heading (facing a person it goes to), turned this near it.
ARRIVED_TURN = math.radians(30.0)


#: The words a task says a person's posture with (a description: [man, place, posture]).
POSTURE_WORDS = frozenset(POSTURES)
#: The questions the robot listens to and answers (wait_for_user_instruction): a question, a quiz.
QUESTION_WORDS = frozenset({"a_question", "quiz"})


def kind_of(arena: Arena, word: str) -> str:
    """The kind of a param word: person, object, place, current_loc, posture or other."""
    if word == COMMAND_POSITION:
        return "current_loc"
    if word in PERSON_WORDS:
        return "person"
    if word in POSTURE_WORDS:
        return "posture"
    kind = arena.kind_of(word)
    if kind == "person":
        return "person"
    if kind in ("object", "category"):
        return "object"
    if kind in ("room", "placement", "beacon", "door"):
        return "place"
    return "other"


# ---------------------------------------------------------------------------- navigation


def already_there(env: BuildEnv) -> Callable[[NavTarget], bool] | None:
    if not env.behaviours.skip_navigation:
        return None
    world, arena = env.ctx.world, env.arena

    def check(target: NavTarget) -> bool:
        robot = world.robot
        if robot.pose is None:
            return False
        if target.place:
            place = canon(arena, target.place)
            if place in arena.rooms:
                return robot.room == place
            if place in arena.locations:
                return robot.pose.distance_to(arena.locations[place].stand_pose) < ARRIVED
            return False
        # a pose to face something (the person it goes to) is not reached facing elsewhere
        return target.pose is not None and robot.pose.distance_to(target.pose) < ARRIVED and \
            (not target.use_yaw or angle_difference(robot.pose.yaw, target.pose.yaw) < ARRIVED_TURN)
    return check


def _navigate(env: BuildEnv, label: str, target: Any, output_keys: tuple[str, ...] = ()) -> AttemptBudget:
    return attempts(env, NavigateState(env.ctx, target, already_there=already_there(env), on_record=env.run.note,
                                       label=label, output_keys=output_keys))


def build_go_to_place(env: BuildEnv, sub: Subtask, label: str) -> smach.State:
    """go_to_place / go_to_placement PLACE: drive there; ``current_loc`` is where the command
    was given, a marker word the place the operator named, and a room given to
    go_to_placement the placement chosen in it (the room itself when none was)."""
    place = sub.arg(0)
    if unsaid.is_marker(env.arena, place):
        return _navigate(env, label, mapped(place_arg(env, place), lambda name: NavTarget(place=name)))
    if sub.name == "go_to_placement" and canon(env.arena, place) in env.arena.rooms:
        room = canon(env.arena, place)

        def chosen(ud: Any) -> NavTarget:
            return NavTarget(place=str((ud[PlanKey.CHOSEN] or {}).get(room) or room))
        return _navigate(env, label, FromUserdata((PlanKey.CHOSEN,), chosen))
    if place == COMMAND_POSITION:
        def back(ud: Any) -> NavTarget:
            pose = ud[PlanKey.COMMAND_POSE]
            if pose is None:
                raise GoalUnavailable(Reason.NOT_FOUND, "I do not remember where the command was given")
            return NavTarget(pose=Pose2D(pose.x, pose.y, pose.yaw), use_yaw=True, description="the command position")
        return _navigate(env, label, FromUserdata((PlanKey.COMMAND_POSE,), back))

    def target() -> NavTarget:
        if not place:
            raise GoalUnavailable(Reason.INVALID_GOAL, "the task names no place")
        return NavTarget(place=canon(env.arena, place))
    return _navigate(env, label, target)


def _category_search(env: BuildEnv, category: str, place: str | None, search: ObjectSearch) -> str | None:
    """Where a search for any object of ``category`` looks now: the task's search, filled
    the first time with the placements of ``place`` (a room's each, the category's usual
    one first), else of where its objects usually are (`unsaid.category_zone`; what the
    operator said, when the robot had to ask, is already in the search)."""
    if not search.candidates:
        zone = canon(env.arena, place) if place else unsaid.category_zone(env.ctx.world, category)
        if zone:
            search.candidates, search.index = placements_to_search(env.arena, zone, category), 0
    return search.current


def build_go_to(env: BuildEnv, sub: Subtask, label: str) -> smach.State:
    """Go to where the object is believed to be (a placement; in a room: its likeliest one,
    the first of the task's object search); for a category, to the first placement its
    search will look at."""
    obj = canon(env.arena, sub.arg(0))
    world = env.ctx.world
    category = unsaid.category_of(env.arena, obj)
    if category is not None:
        def first(search: ObjectSearch) -> NavTarget:
            current = _category_search(env, category, sub.arg(1), search)
            if current is None:
                raise GoalUnavailable(Reason.NOT_FOUND, f"I do not know where to look for any {env.arena.display(obj)}")
            return NavTarget(place=current)
        return _navigate(env, label, search_of(first), output_keys=(SEARCH_KEY,))

    def target(search: ObjectSearch) -> NavTarget:
        zone = world.location_of(obj)
        if zone is None:
            item = world.item(obj)
            if item is not None and item.status == STATUS_HELD:
                raise GoalUnavailable(Reason.INVALID_GOAL, f"I already hold the {env.arena.display(obj)}")
            raise GoalUnavailable(Reason.NOT_FOUND, f"I do not know where the {env.arena.display(obj)} is")
        item = world.item(obj)
        hint = item.last_known.zone if item is not None and item.last_known is not None else None
        candidates = placements_to_search(env.arena, zone, obj, hint)
        if search.candidates != candidates:
            search.candidates, search.index = candidates, 0
        return NavTarget(place=search.current or zone)
    return _navigate(env, label, search_of(target), output_keys=(SEARCH_KEY,))


def _person_arg(env: BuildEnv, word: str | None) -> str | FromUserdata[str]:
    """The person a skill deals with: a named arena person, else the one found last (by name
    when recognised, "" = whoever is in front when not)."""
    if is_arena_person(env.arena, word):
        return canon(env.arena, word)

    def found(ud: Any) -> str:
        person = ud[PlanKey.PERSON]
        return str(person) if person and is_arena_person(env.arena, person) else ""
    return FromUserdata((PlanKey.PERSON,), found)


def build_go_to_person(env: BuildEnv, sub: Subtask, label: str) -> smach.State:
    world = env.ctx.world
    named = canon(env.arena, sub.arg(0)) if is_arena_person(env.arena, sub.arg(0)) else ""

    def target(ud: Any) -> NavTarget:
        """The approach spot (`WorldModel.stand_pose_of`: free, reachable, nearer them than
        anyone else around); each attempt after a failed one the next of the person's
        approach spots, round them, so that one the robot could not reach is not tried again."""
        who = named or str(ud[PlanKey.PERSON] or "")
        pose = world.stand_pose_of(who) if who else None
        if pose is None:
            raise GoalUnavailable(Reason.NOT_FOUND, "I do not know where the person is")
        attempt = ud[ATTEMPT_KEY]
        if isinstance(attempt, int) and attempt > 1:
            spots = [pose] + [p for p in world.approach_poses_of(who) if p != pose]
            pose = spots[(attempt - 1) % len(spots)]
        return NavTarget(pose=pose, use_yaw=True, description=who or "the person")
    return _navigate(env, label, FromUserdata((PlanKey.PERSON, ATTEMPT_KEY), target))


# ---------------------------------------------------------------------------- perception


def _find_person(env: BuildEnv, who: str | None, place: str | None, label: str,
                 description: Mapping[str, str] | None = None, stranger_too: bool = False,
                 found_before: bool = False) -> AttemptBudget:
    """Find a person at ``place`` (a room, or a piece: searched in its room; None: the room
    the robot is in), of the ``description`` if given (gesture, posture, colour, garment:
    `people_subtasks.description_of`); the retries look from the views that cover that place.
    With ``found_before``, a ``who`` that names nobody ("man": them) is the person found
    before, by name when the robot recognised them (`_person_arg`), not whoever is in view."""
    world = env.ctx.world
    name: str | FromUserdata[str] = (_person_arg(env, who) if found_before
                                     else canon(env.arena, who) if is_arena_person(env.arena, who) else "")
    described = dict(description or {})
    if who == "man_call":
        described.setdefault("gesture", "waving")
    searched = place_arg(env, place)  # a marker: the place the operator named, read when it runs
    fixed = searched if isinstance(searched, str) else ""
    last = [fixed]  # the place of the last look, for the recovery's views

    def room_of(at: str) -> str:
        last[0] = at
        if at in env.arena.rooms:
            return at
        return str(world.robot.room or env.arena.room_of(at) or "")

    def room_here() -> str:
        return room_of(fixed)

    def views() -> str:
        return last[0]
    told = isinstance(searched, FromUserdata)
    state = FindPeopleState(env.ctx, name=name, **described, stranger_too=stranger_too, room=mapped(searched, room_of) if told else room_here,
                            on_record=env.run.note, label=label, output_keys=(PlanKey.PERSON, PlanKey.PERSON_FOUND))
    # a room's search also covers the spots at its beacons: one more attempt each
    budget = search_budget(env.arena, fixed, env.budget) if env.behaviours.viewpoints and fixed else env.budget
    return attempts(env, state, PersonViewpoints(env.ctx, env.behaviours.viewpoints, place=views if told else fixed,
                                                 budget=budget), budget=budget)


def build_find_object(env: BuildEnv, sub: Subtask, label: str) -> smach.State:
    what, where = sub.arg(0), sub.arg(1)
    if what in PERSON_WORDS or is_arena_person(env.arena, what):
        return _find_person(env, what, where, label, description_of(tuple(a for a in sub.args[2:] if a)))
    obj = canon(env.arena, what)
    world = env.ctx.world
    category = unsaid.category_of(env.arena, obj)

    def location(search: ObjectSearch) -> str:
        if category is not None:  # any object of it, at the place said (each placement of a room)
            return _category_search(env, category, where, search) or ""
        if search.current:
            return search.current
        zone = world.location_of(obj)
        if zone:
            search.candidates, search.index = placements_to_search(env.arena, zone, obj), 0
        return search.current or zone or ""

    def budget(search: ObjectSearch) -> int:  # a room search visits every placement, then the viewpoints
        return env.budget + max(0, len(search.candidates) - 1)

    if category is not None:  # the first one seen is chosen: `PlanKey.CHOSEN`
        state = FindObjectsState(env.ctx, category=category, location=search_of(location), on_record=env.run.note,
                                 label=label, output_keys=(SEARCH_KEY, PlanKey.CHOSEN))
    else:
        state = FindObjectsState(env.ctx, names=[obj], location=search_of(location), on_record=env.run.note,
                                 label=label, output_keys=(SEARCH_KEY,))
    return attempts(env, state, ObjectViewpoints(env.ctx, env.behaviours.viewpoints), budget=search_of(budget))


def build_find_to_meet(env: BuildEnv, sub: Subtask, label: str) -> smach.State:
    """find-to-meet NAME PLACE: find the person the robot is to get to know: them by face, or
    anyone there whose face it does not recognise (the name is asked next: ``get_to_know``)."""
    return _find_person(env, sub.arg(0), sub.arg(1), label, stranger_too=True)


def build_attend(env: BuildEnv, sub: Subtask, label: str) -> smach.State:
    """Align with a placement: the one named; for a room, the one chosen in it; for an
    object, the placement of the task's search (else where it is believed)."""
    word = canon(env.arena, sub.arg(0))
    world = env.ctx.world
    if word in env.arena.rooms:
        return attempts(env, AttendState(env.ctx, placement_arg(env, word), on_record=env.run.note, label=label))

    def location(search: ObjectSearch) -> str:
        if word in env.arena.locations:
            return word
        if search.current in env.arena.locations:
            return search.current or ""
        zone = world.location_of(word)
        if zone in env.arena.locations:
            return zone or ""
        raise GoalUnavailable(Reason.NOT_FOUND, f"I do not know on which furniture the {env.arena.display(word)} is")
    return attempts(env, AttendState(env.ctx, search_of(location), on_record=env.run.note, label=label))


# ---------------------------------------------------------------------------- the arm


def build_move_manipulator(env: BuildEnv, sub: Subtask, label: str) -> smach.State:
    what, where = sub.arg(0), sub.arg(1)
    common: dict[str, Any] = {"on_record": env.run.note, "label": label}
    if what == "place":
        return attempts(env, MoveArmState(env.ctx, "place", location=placement_arg(env, where), **common))
    if what in ("operator", "me"):
        return attempts(env, MoveArmState(env.ctx, "handover", person="operator", **common))
    if what in PERSON_WORDS or is_arena_person(env.arena, what):
        return attempts(env, MoveArmState(env.ctx, "handover", person=_person_arg(env, what), **common))
    return attempts(env, MoveArmState(env.ctx, "reach", object_name=object_arg(env, what), **common))


def build_grab(env: BuildEnv, sub: Subtask, label: str) -> smach.State:
    return attempts(env, GraspState(env.ctx, object_arg(env, sub.arg(0)), on_record=env.run.note, label=label))


def build_drop(env: BuildEnv, sub: Subtask, label: str) -> smach.State:
    """Release the object (for a category word: the one chosen) to the operator, to a person,
    or on a placement (for a room: the one chosen in it)."""
    obj, to = object_arg(env, sub.arg(0)), sub.arg(1)
    common: dict[str, Any] = {"on_record": env.run.note, "label": label}
    receiver: str | None = None  # who gets it, as the robot says it (None: it is put down)
    if to in ("operator", "me"):
        leaf, receiver = ReleaseState(env.ctx, obj, person="operator", **common), "you"
    elif to in PERSON_WORDS or is_arena_person(env.arena, to):
        leaf = ReleaseState(env.ctx, obj, person=_person_arg(env, to), **common)
        receiver = env.arena.display(canon(env.arena, to)).title() if is_arena_person(env.arena, to) else ""
    else:
        leaf = ReleaseState(env.ctx, obj, location=placement_arg(env, to), **common)
    call = attempts(env, leaf)
    if not env.holds_two:
        return call
    return _release_naming_the_hand(env, call, leaf, receiver)


def _release_naming_the_hand(env: BuildEnv, call: AttemptBudget, leaf: ReleaseState,
                              receiver: str | None) -> smach.State:
    """The release, then (when the robot held two objects as it let go of one) the sentence
    that says which hand it was: "I put the soap down with my left hand." Only plans that
    expect two objects in hand get this state, so a one-object plan keeps its shape."""
    def sentence() -> str:
        if leaf.hand is None or len(leaf.held_with) < 2:
            return ""
        return phrases.released_with(env.arena.display(leaf.released), leaf.hand, receiver)

    say = SayState(env.ctx, sentence, skip_empty=True, label="SAY_HAND")
    sm = smach.StateMachine(outcomes=SUB_OUTCOMES)
    with sm:
        smach.StateMachine.add(call.label, call, transitions=finish_transitions(call, "SAY_HAND", "failed"))
        # the object is down whether or not the sentence could be said
        smach.StateMachine.add("SAY_HAND", say, transitions={o: "preempted" if o == PREEMPTED else "succeeded"
                                                              for o in say.get_registered_outcomes()})
    expose_keys(sm)
    return sm


# ---------------------------------------------------------------------------- people


def build_find_and_follow(env: BuildEnv, sub: Subtask, label: str) -> smach.State:
    """find-object-man: find the person (anyone, a named one, or the one calling) in the room
    the robot is in, approach them (following starts close), then follow them (to the place,
    if given)."""
    who, to = sub.arg(0), sub.arg(1)
    sm = smach.StateMachine(outcomes=SUB_OUTCOMES)
    # "follow them": the person found before, not another one who is in the room too
    find = _find_person(env, who, None, "FIND_PERSON", found_before=True)

    def room_of(place: str) -> str:
        return place if place in env.arena.rooms else env.arena.room_of(place) or ""
    room = mapped(place_arg(env, to), room_of) if to else ""  # a marker: the room the operator named
    # following is one long call: a person lost is not found again by following again
    follow = FollowPersonState(env.ctx, person=from_key(PlanKey.PERSON), until_room=room,
                               on_record=env.run.note, label="FOLLOW_PERSON")
    approach = build_go_to_person(env, Subtask("go_to_person", (who,)), "GO_TO_PERSON")
    chain(sm, [(find.label, find), (child_label("GO_TO_PERSON", approach), approach), ("FOLLOW_PERSON", follow)])
    return sm


def build_guide(env: BuildEnv, sub: Subtask, label: str) -> smach.State:
    """guide: ask the person found before (or the one named) to follow, then lead them to the
    place (the guide_person skill checks that they keep up). With a budget of attempts, a
    person who stopped or fell behind is gone back to and asked to come along again
    (`recovery.ComeAlongAgain`), and guided on; without, the guide ends with that failure."""
    who, place = sub.arg(0), place_arg(env, sub.arg(1))  # a marker: the room the operator named
    if not place:
        raise CompileError("a guide needs the place to lead the person to")
    say = SayState(env.ctx, mapped(place, lambda name: phrases.follow_me(env.arena.display(name))),
                   on_record=env.run.note, label="SAY_FOLLOW_ME")
    guide = GuidePersonState(env.ctx, place, person=_person_arg(env, who), on_record=env.run.note,
                             label="GUIDE_PERSON")
    sm = smach.StateMachine(outcomes=SUB_OUTCOMES)
    if env.budget <= 1:
        chain(sm, [("SAY_FOLLOW_ME", say), ("GUIDE_PERSON", guide)])
        return sm
    again = ComeAlongAgain(env.ctx, guide, mapped(place, lambda name: phrases.come_along(env.arena.display(name))))
    call = attempts(env, guide, again, budget=again.budget(env.budget))
    chain(sm, [("SAY_FOLLOW_ME", say), (call.label, call)])
    return sm


def _title(arena: Arena, who: str) -> str:
    """A known person's name as said ("Anna"); "" for anyone else (a track id, nobody)."""
    return arena.display(canon(arena, who)).title() if is_arena_person(arena, who) else ""


def build_greet(env: BuildEnv, sub: Subtask, label: str) -> smach.State:
    """greet: say hello to the person found before (by name when the robot knows it) and
    introduce itself."""
    named = _title(env.arena, sub.arg(0) or "")

    def sentence(ud: Any) -> str:
        return phrases.greeting(named or _title(env.arena, str(ud[PlanKey.PERSON] or "")), env.arena.robot_facts)
    return SayState(env.ctx, FromUserdata((PlanKey.PERSON,), sentence), on_record=env.run.note, label=label)


#: What the robot can learn about a person from what its find saw (tell_person_info).
SEEN_INFO = frozenset({"name", "gesture", "pose"})


def _seen_person(run: TaskRun, arena: Arena, who: str, room: str) -> Any:
    """The detection of the person ``who`` (a name, or a track id for someone not recognised)
    in the last successful person search of this task, or None."""
    for record in reversed(run.records):
        if record.skill != "find_people" or not record.succeeded or record.result is None:
            continue
        people = [d for d in getattr(record.result, "detections", []) or [] if not d.kind or d.kind == "person"]
        if is_arena_person(arena, who):
            return next((d for d in people if d.name == who), None)
        # someone not recognised: the first one seen without a name in the room searched
        return next((d for d in people if not d.name
                     and (not room or not d.room or d.room == room)), None)
    return None


def build_learn_person_info(env: BuildEnv, sub: Subtask, label: str) -> smach.State:
    """learn_person_info INFO PLACE: what this task's find saw of the person it found: their
    name (recognised by face), their pose (posture) or their gesture, into the plan's answer for a later
    ``say_answer``. What it did not see it does not make up: the subtask fails, saying so."""
    info, place = sub.arg(0) or "", canon(env.arena, sub.arg(1))
    arena, run = env.arena, env.run
    where = f"{'in' if place in arena.rooms else 'at'} the {arena.display(place)}" if place else "here"

    def room() -> str:  # the room the find searched (see `_find_person`)
        if place in arena.rooms:
            return place
        return str(env.ctx.world.robot.room or (arena.room_of(place) if place else "") or "")

    @smach.cb_interface(outcomes=["succeeded", "failed"], input_keys=[PlanKey.PERSON], output_keys=[PlanKey.ANSWER])
    def learn(ud: Any) -> str:
        who = str(ud[PlanKey.PERSON] or "")
        if info not in SEEN_INFO:
            run.fail(label, Reason.INVALID_GOAL, f"I cannot perceive a person's {info.replace('_', ' ')}")
            return "failed"
        if info == "name":
            name = _title(arena, who)
            if not name:
                run.fail(label, Reason.NOT_FOUND, "I did not recognise the person, so I do not know their name")
                return "failed"
            ud[PlanKey.ANSWER] = phrases.person_is_called(where, name)
            return "succeeded"
        seen = _seen_person(run, arena, who, room())
        if seen is None:
            run.fail(label, Reason.NOT_FOUND, "I did not see the person well enough")
            return "failed"
        if info == "pose":
            ud[PlanKey.ANSWER] = phrases.person_posture(where, str(getattr(seen, "posture", "") or ""))
        else:
            ud[PlanKey.ANSWER] = phrases.person_gesture(where, str(getattr(seen, "gesture", "") or ""))
        return "succeeded"
    return smach.CBState(learn)


def build_say_answer(env: BuildEnv, sub: Subtask, label: str) -> smach.State:
    """say_answer: say what an earlier subtask of the task learnt (the plan's answer)."""
    return SayState(env.ctx, from_key(PlanKey.ANSWER), on_record=env.run.note, label=label)


def _heard_place(arena: Arena, text: str) -> str | None:
    """The place named in an answer ("it is on the desk" -> desk), placements first."""
    found = [(kind == "room", at, name) for name, kind, at in unsaid.names_said(arena, text)
             if kind in ("placement", "beacon", "room")]
    return min(found)[2] if found else None


def knows_where(world: WorldModel, word: str | None, place: str | None = None) -> bool:
    """Whether the robot knows where to look for ``word`` without asking: the beliefs place
    the object (or it holds it); for a category, the task names the place or its objects
    usually are somewhere (`unsaid.category_zone`)."""
    obj = canon(world.arena, word)
    category = unsaid.category_of(world.arena, obj)
    if category is not None:
        return bool(place) or unsaid.category_zone(world, category) is not None
    if world.location_of(obj) is not None:
        return True
    item = world.item(obj)
    return item is not None and item.status == STATUS_HELD


def build_ask_for(env: BuildEnv, sub: Subtask, label: str) -> smach.State:
    """ask_for: when the beliefs do not say where the object is, ask (say), listen, and
    record the answer as told by the operator. For a category (``ask_for CATEGORY PLACE?``)
    nothing is believed of it: the place heard goes into the task's search."""
    obj = canon(env.arena, sub.arg(0))
    name = env.arena.display(obj)
    world, run = env.ctx.world, env.run
    category = unsaid.category_of(env.arena, obj)

    @smach.cb_interface(outcomes=["known", "unknown", "failed"])
    def check(_ud: Any) -> str:
        if knows_where(world, obj, sub.arg(1)):
            return "known"
        if not env.behaviours.ask_for:
            run.fail(label, Reason.NOT_FOUND, f"I do not know where the {name} is")
            return "failed"
        return "unknown"

    @smach.cb_interface(outcomes=["succeeded", "failed"], input_keys=[PlanKey.HEARD, SEARCH_KEY],
                        output_keys=[SEARCH_KEY])
    def understand(ud: Any) -> str:
        place = _heard_place(env.arena, str(ud[PlanKey.HEARD]))
        if place is None:
            run.fail(label, Reason.NOT_FOUND, f"I did not understand where the {name} is")
            return "failed"
        if category is not None:
            ud[SEARCH_KEY] = ObjectSearch(placements_to_search(env.arena, place, category))
            return "succeeded"
        try:
            world.told_by_operator(obj, place, env.ctx.belief_time())
        except WorldModelError as exc:
            run.fail(label, Reason.NOT_FOUND, str(exc))
            return "failed"
        return "succeeded"

    sm = smach.StateMachine(outcomes=SUB_OUTCOMES)
    question = f"Where can I find the {name}?" if category is not None else f"Where is the {name}?"
    ask = SayState(env.ctx, question, on_record=run.note, label="ASK")
    listen = attempts(env, ListenState(env.ctx, on_record=run.note, label="LISTEN", output_keys=(PlanKey.HEARD,),
                                       understood=lambda text: _heard_place(env.arena, text) is not None),
                      AskAgain(env.ctx, question, phrases.sorry_phrase))
    with sm:
        smach.StateMachine.add("CHECK_KNOWN", smach.CBState(check),
                               transitions={"known": "succeeded", "unknown": "ASK", "failed": "failed"})
        smach.StateMachine.add("ASK", ask, transitions=finish_transitions(ask, listen.label, "failed"))
        smach.StateMachine.add(listen.label, listen, transitions=finish_transitions(listen, "UNDERSTAND", "failed"))
        smach.StateMachine.add("UNDERSTAND", smach.CBState(understand),
                               transitions={"succeeded": "succeeded", "failed": "failed"})
    expose_keys(sm)
    return sm


def instruction_reply(arena: Arena, instruction: str, now: _dt.datetime | None = None) -> str:
    """What the robot says for a wait_for_user_instruction that is not a question."""
    if not instruction:
        return phrases.INSTRUCTION_READY
    return phrases.robot_fact(arena.robot_facts, instruction, now or _dt.datetime.now())


def answer_question(arena: Arena, text: str) -> str | None:
    """The arena's answer to the question most like ``text`` (word overlap), or None."""
    words = set(re.findall(r"[a-z0-9]+", text.lower()))
    best: tuple[float, str] | None = None
    for q in arena.questions:
        qwords = set(re.findall(r"[a-z0-9]+", q.text.lower()))
        if not qwords:
            continue
        score = len(words & qwords) / len(qwords)
        if best is None or score > best[0]:
            best = (score, str(q.answer))
    return best[1] if best is not None and best[0] >= 0.5 else None


def build_user_instruction(env: BuildEnv, sub: Subtask, label: str) -> smach.State:
    instruction = sub.arg(0) or ""
    run = env.run
    if instruction not in QUESTION_WORDS:  # a quiz is answered as a question is
        return SayState(env.ctx, lambda: instruction_reply(env.arena, instruction), on_record=run.note,
                        label=label)

    @smach.cb_interface(outcomes=["succeeded", "failed"], input_keys=[PlanKey.HEARD], output_keys=[PlanKey.ANSWER])
    def think(ud: Any) -> str:
        ud[PlanKey.ANSWER] = answer_question(env.arena, str(ud[PlanKey.HEARD])) or phrases.NO_ANSWER
        return "succeeded"

    sm = smach.StateMachine(outcomes=SUB_OUTCOMES)
    ready = SayState(env.ctx, phrases.QUESTION_READY, on_record=run.note, label="SAY_READY")
    # like the thesis's grammar-bound recogniser, the robot takes a question it knows: other
    # words were misheard, and it asks again
    again = AskAgain(env.ctx, phrases.QUESTION_AGAIN, phrases.sorry_phrase)
    listen = attempts(env, ListenState(env.ctx, on_record=run.note, label="LISTEN", output_keys=(PlanKey.HEARD,),
                                       understood=lambda text: answer_question(env.arena, text) is not None),
                      again)
    reply = SayState(env.ctx, from_key(PlanKey.ANSWER), on_record=run.note, label="ANSWER")
    chain(sm, [("SAY_READY", ready), (listen.label, listen), ("THINK", smach.CBState(think)),
                ("ANSWER", reply)])
    return sm


def build_update_belief(env: BuildEnv, sub: Subtask, label: str) -> smach.State:
    """The command said where the object is: the robot believes it (told, not seen)."""
    obj, place = canon(env.arena, sub.arg(0)), canon(env.arena, sub.arg(1))
    world = env.ctx.world

    @smach.cb_interface(outcomes=["succeeded", "failed"])
    def update(_ud: Any) -> str:
        item = world.item(obj)
        if item is None or item.type != OBJECT or item.status == STATUS_HELD:
            return "succeeded"
        if world.location_of(obj) == place:
            return "succeeded"
        try:
            world.told_by_operator(obj, place, env.ctx.belief_time(), by="command")
        except WorldModelError as exc:
            log.warning("belief update told_by_operator(%s, %s) refused: %s", obj, place, exc)
        return "succeeded"
    return smach.CBState(update)


#: Thesis subtask name -> (state label, builder).
Builder = Callable[[BuildEnv, Subtask, str], smach.State]
BUILDERS: dict[str, tuple[str, Builder]] = {
    "go_to_place": ("GO_TO_PLACE", build_go_to_place),
    "go_to_placement": ("GO_TO_PLACEMENT", build_go_to_place),
    "go_to": ("GO_TO", build_go_to),
    "go_to_person": ("GO_TO_PERSON", build_go_to_person),
    "find-object": ("FIND_OBJECT", build_find_object),
    "find-object-man": ("FIND_AND_FOLLOW", build_find_and_follow),
    "find-to-meet": ("FIND_PERSON", build_find_to_meet),
    "get_to_know": ("GET_TO_KNOW", build_get_to_know),
    "ask_name": ("ASK_NAME", build_ask_name),
    "count-objects": ("COUNT_OBJECTS", build_count_objects),
    "count-people": ("COUNT_PEOPLE", build_count_people),
    "compare-objects": ("COMPARE_OBJECTS", build_compare_objects),
    "attend": ("ATTEND", build_attend),
    "ask_for": ("ASK_FOR", build_ask_for),
    "move manipulator": ("MOVE_ARM", build_move_manipulator),
    "grab manipulator": ("GRASP", build_grab),
    "drop manipulator": ("RELEASE", build_drop),
    "user_instruction": ("USER_INSTRUCTION", build_user_instruction),
    "update_belief": ("UPDATE_BELIEF", build_update_belief),
    "guide": ("GUIDE", build_guide),
    "greet": ("GREET", build_greet),
    "learn_person_info": ("LEARN_PERSON_INFO", build_learn_person_info),
    "say_answer": ("SAY_ANSWER", build_say_answer),
    # what the command left unsaid (`gpsr_smach.unsaid_subtasks`)
    ASK_WHICH: ("ASK_WHICH", build_ask_which),
    "choose_placement": ("CHOOSE_PLACEMENT", build_choose_placement),
    "say_found": ("SAY_FOUND", build_say_found),
    "say_placed": ("SAY_PLACED", build_say_placed),
}


def label_of(arena: Arena, sub: Subtask) -> str:
    """The label of a subtask's state (before the compiler numbers repeated ones)."""
    found = BUILDERS.get(sub.name)
    if found is None:
        raise CompileError(f"no state is known for the subtask '{sub.name}'")
    if sub.name == "find-object" and (sub.arg(0) in PERSON_WORDS or is_arena_person(arena, sub.arg(0))):
        return "FIND_PERSON"
    return found[0]


def build(env: BuildEnv, sub: Subtask, label: str | None = None) -> tuple[str, smach.State]:
    """The label and state of one subtask (``label``: the one the compiler gives it)."""
    label = label or label_of(env.arena, sub)
    return label, BUILDERS[sub.name][1](env, sub, label)


__all__ = ["ASK_WHICH", "BUILDERS", "BuildEnv", "PlanKey", "POSTURE_WORDS", "QUESTION_WORDS", "build", "canon", "chain",
           "child_label", "initial_userdata", "is_arena_person", "kind_of", "knows_where", "label_of",
           "finish_transitions", "FAILURES", "SUB_OUTCOMES"]
