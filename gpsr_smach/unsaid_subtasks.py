"""The subtasks of what a command left unsaid (RoboCup 2016 GPSR Category III), and how the
other builders read what was settled at run time.

- `object_arg`: the object a manipulation acts on; for a category word ("a snacks") the one
  the task's category search chose (`PlanKey.CHOSEN`, written by its FIND_OBJECT);
- `placement_arg`: the placement the arm works on; for a room ("put it in the kitchen") the
  one ``choose_placement`` chose in it (`PlanKey.CHOSEN` too);
- `place_arg`: a place to go, search or lead to; for a marker word ("the room") the one the
  operator named when ``ask_which`` asked (`PlanKey.TOLD`).

New subtasks: ``ask_which MARKER`` (ASK_WHICH: ask which room is meant, listen, understand a
room of the arena), ``choose_placement ROOM OBJECT`` (CHOOSE_PLACEMENT), ``say_found
CATEGORY`` (SAY_FOUND: "I found the pringles.") and ``say_placed OBJECT ROOM`` (SAY_PLACED:
"I put the coke on the bookcase."). The choices themselves are `gpsr_smach.unsaid`'s.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Any, TypeVar

import smach_compat as smach
from gpsr_smach import phrases, unsaid
from gpsr_smach.build_env import (
    SUB_OUTCOMES,
    BuildEnv,
    PlanKey,
    attempts,
    canon,
    finish_transitions,
)
from gpsr_smach.errors import CompileError
from gpsr_smach.explain import task_verb
from gpsr_smach.recovery import AskAgain
from interpretation.actions import EXIT
from states.action_state import FromUserdata, resolve
from states.attempts import expose_keys
from states.errors import GoalUnavailable
from states.listen import ListenState
from states.say import SayState
from world_model.reasons import Reason

T = TypeVar("T")
U = TypeVar("U")

#: The subtask that asks the operator for a marker word (the compiler skips a task needing
#: a marker no earlier task asked for, or whose answer did not come).
ASK_WHICH = "ask_which"


def mapped(value: T | FromUserdata[T], fn: Callable[[T], U]) -> U | FromUserdata[U]:
    """``fn`` of a value given now, or of one read from userdata when the state runs."""
    if isinstance(value, FromUserdata):
        read = value.read
        return FromUserdata(value.keys, lambda ud: fn(read(ud)))
    return fn(value)


def object_arg(env: BuildEnv, word: str | None) -> str | FromUserdata[str]:
    """The object a skill acts on: the one the task names; for a category word the one the
    plan chose for it (INVALID_GOAL when none was: no attempt can mend that)."""
    obj = canon(env.arena, word)
    if unsaid.category_of(env.arena, obj) is None:
        return obj
    world = env.ctx.world

    def read(ud: Any) -> str:
        picked = unsaid.chosen_object(world, ud[PlanKey.CHOSEN], obj)
        if picked is None:
            raise GoalUnavailable(Reason.INVALID_GOAL, f"I have not found any {env.arena.display(obj)}")
        return picked
    return FromUserdata((PlanKey.CHOSEN,), read)


def placement_arg(env: BuildEnv, word: str | None) -> str | FromUserdata[str]:
    """The placement the arm works on: the one the task names; for a room the placement
    ``choose_placement`` chose in it."""
    place = canon(env.arena, word)
    if place not in env.arena.rooms:
        return place

    def read(ud: Any) -> str:
        chosen = (ud[PlanKey.CHOSEN] or {}).get(place)
        if not chosen:
            raise GoalUnavailable(Reason.INVALID_GOAL,
                                  f"I have not chosen where to put it in the {env.arena.display(place)}")
        return str(chosen)
    return FromUserdata((PlanKey.CHOSEN,), read)


def place_arg(env: BuildEnv, word: str | None) -> str | FromUserdata[str]:
    """A place to go to, search or lead to: the one the task names (``exit``: the arena's
    entrance door); for a marker word the one the operator named (INVALID_GOAL when they did
    not: the task's precondition skips it first, see the compiler)."""
    if word == EXIT and env.arena.kind_of(word) is None:  # the way out: the entrance door
        return env.arena.entrance_door
    if not unsaid.is_marker(env.arena, word):
        return canon(env.arena, word)
    marker = str(word)

    def read(ud: Any) -> str:
        name = unsaid.told_name(ud[PlanKey.TOLD], marker)
        if name is None:
            raise GoalUnavailable(Reason.INVALID_GOAL, phrases.unknown_marker(marker))
        return name
    return FromUserdata((PlanKey.TOLD,), read)


def _purposes(env: BuildEnv, marker: str) -> list[str]:
    """What the later tasks of the plan that name ``marker`` will do ("guide Noah to the
    room"), for the question."""
    step = env.run.step
    return [task_verb(t, env.arena, env.records) for t in env.plan.tasks
            if int(t.step) > step and marker in [str(p) for p in t.params]]


def build_ask_which(env: BuildEnv, sub: Any, label: str) -> smach.State:
    """ask_which MARKER: ask the operator which one they mean ("You asked me to guide Noah to
    the room. Which room do you mean?"), listen (asking again when the answer names none),
    and write the name heard to `PlanKey.TOLD`; then say it back."""
    marker = sub.arg(0) or ""
    arena, run = env.arena, env.run
    if not unsaid.is_marker(arena, marker):
        raise CompileError(f"I cannot ask which {marker.replace('_', ' ')} you mean")
    kind = unsaid.Marker(marker).value  # the noun type of the names that answer it
    question = phrases.which_do_you_mean(marker, _purposes(env, marker))

    def heard(text: str) -> str | None:
        return unsaid.heard_name(arena, text, kind)

    @smach.cb_interface(outcomes=["succeeded", "failed"], input_keys=[PlanKey.HEARD, PlanKey.TOLD],
                        output_keys=[PlanKey.TOLD])
    def understand(ud: Any) -> str:
        name = heard(str(ud[PlanKey.HEARD]))
        if name is None:
            run.fail(label, Reason.NOT_UNDERSTOOD, f"I did not understand which {marker.replace('_', ' ')} you mean")
            return "failed"
        ud[PlanKey.TOLD] = {**dict(ud[PlanKey.TOLD] or {}), marker: name}
        return "succeeded"

    ask = SayState(env.ctx, question, on_record=run.note, label="ASK")
    listen = attempts(env, ListenState(env.ctx, on_record=run.note, label="LISTEN", output_keys=(PlanKey.HEARD,),
                                       understood=lambda text: heard(text) is not None),
                      AskAgain(env.ctx, question, phrases.sorry_phrase))
    said = FromUserdata((PlanKey.TOLD,), lambda ud: phrases.told(arena.display(str(ud[PlanKey.TOLD][marker]))))
    ack = SayState(env.ctx, said, on_record=run.note, label="SAY_TOLD")
    sm = smach.StateMachine(outcomes=SUB_OUTCOMES)
    with sm:
        smach.StateMachine.add("ASK", ask, transitions=finish_transitions(ask, listen.label, "failed"))
        smach.StateMachine.add(listen.label, listen, transitions=finish_transitions(listen, "UNDERSTAND", "failed"))
        smach.StateMachine.add("UNDERSTAND", smach.CBState(understand),
                               transitions={"succeeded": "SAY_TOLD", "failed": "failed"})
        # what was heard is known whether or not it could be said back
        smach.StateMachine.add("SAY_TOLD", ack, transitions={o: "preempted" if o == "preempted" else "succeeded"
                                                             for o in ack.get_registered_outcomes()})
    expose_keys(sm)
    return sm


def build_choose_placement(env: BuildEnv, sub: Any, label: str) -> smach.State:
    """choose_placement ROOM OBJECT: the placement of the room the object goes on
    (`unsaid.placement_for`: where its category usually is, else the room's first), into
    `PlanKey.CHOSEN` under the room's name for the states after it."""
    room, what = canon(env.arena, sub.arg(0)), sub.arg(1)
    world, run = env.ctx.world, env.run
    if room not in env.arena.rooms:
        raise CompileError(f"I can only choose a placement in a room, not at the {env.arena.display(room)}")

    @smach.cb_interface(outcomes=["succeeded", "failed"], input_keys=[PlanKey.CHOSEN], output_keys=[PlanKey.CHOSEN])
    def choose(ud: Any) -> str:
        chosen = dict(ud[PlanKey.CHOSEN] or {})
        obj = unsaid.chosen_object(world, chosen, what) or canon(env.arena, what)
        placement = unsaid.placement_for(env.arena, room, obj)
        if placement is None:
            run.fail(label, Reason.INVALID_GOAL,
                     f"there is nothing in the {env.arena.display(room)} I can put things on")
            return "failed"
        ud[PlanKey.CHOSEN] = {**chosen, room: placement}
        return "succeeded"
    return smach.CBState(choose)


def build_say_found(env: BuildEnv, sub: Any, label: str) -> smach.State:
    """say_found CATEGORY: say which object of the category the search chose."""
    what = object_arg(env, sub.arg(0))
    return SayState(env.ctx, mapped(what, lambda obj: phrases.found_one(env.arena.display(obj))),
                    on_record=env.run.note, label=label)


def build_say_placed(env: BuildEnv, sub: Any, label: str) -> smach.State:
    """say_placed OBJECT PLACE: say where the object was put (the placement chosen)."""
    obj, place = object_arg(env, sub.arg(0)), placement_arg(env, sub.arg(1))

    def sentence(ud: Any) -> str:
        return phrases.placed(env.arena.display(resolve(obj, ud)), env.arena.display(resolve(place, ud)))
    keys: Sequence[str] = tuple(dict.fromkeys([*getattr(obj, "keys", ()), *getattr(place, "keys", ())]))
    return SayState(env.ctx, FromUserdata(tuple(keys), sentence), on_record=env.run.note, label=label)


__all__ = ["ASK_WHICH", "build_ask_which", "build_choose_placement", "build_say_found", "build_say_placed",
           "mapped", "object_arg", "place_arg", "placement_arg"]
