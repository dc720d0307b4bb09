"""Subtask builders for what the robot learns by looking and asking: a person's description
to search by, counts of objects and people, the comparison of the objects on a placement, and
getting to know a person (their name asked, their face remembered).

A count or a comparison is told later (`say_answer`): the builder writes the sentence to the
plan's answer (`PlanKey.ANSWER`), from what the count skill saw, never a number or an object
the robot did not see. With the viewpoints on, a count also looks from other views of the
place (`gpsr_smach.recovery.counting`) and tells the world model's merged count: each thing
any view saw, once.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from typing import Any

import smach_compat as smach
from gpsr_smach import phrases, unsaid
from gpsr_smach.build_env import (
    SUB_OUTCOMES,
    BuildEnv,
    PlanKey,
    attempts,
    canon,
    child_label,
    finish_transitions,
)
from gpsr_smach.descriptions import description_of, people_words
from gpsr_smach.errors import CompileError
from gpsr_smach.plan_context import TaskRun
from gpsr_smach.recovery import AskAgain
from gpsr_smach.recovery.counting import (
    CHOOSE_VIEW,
    COUNT_AGAIN,
    DONE,
    GO,
    GO_TO_OTHER_VIEW,
    ChooseView,
    CountViews,
    ViewPlan,
    object_count_views,
    people_count_views,
)
from states.action_state import PREEMPTED, ActionRecord, from_key
from states.attempts import RecoveryStep, expose_keys
from states.count_objects import CountObjectsState
from states.count_people import CountPeopleState
from states.learn_person import LearnPersonState
from states.listen import ListenState
from states.navigate import NavigateState, NavTarget
from states.say import SayState
from world_model.arena import Arena, Pose2D
from world_model.attributes import Comparison, parse_value
from world_model.queries import extreme_at
from world_model.reasons import Reason

#: A count's leaf state.
Count = CountObjectsState | CountPeopleState


def _last_result(run: TaskRun, skill: str) -> Any:
    """The result of this task's last successful call of ``skill``, or None."""
    for record in reversed(run.records):
        if record.skill == skill and record.succeeded and record.result is not None:
            return record.result
    return None


def _answer_state(run: TaskRun, label: str, skill: str, sentence: Any,
                  number: Callable[[Any], int] | None = None) -> smach.State:
    """A state that writes ``sentence(n)`` to the answer, ``n`` being ``number(result)`` of
    the last successful call of ``skill`` (its ``count`` when no ``number`` is given); no such
    call: fail, nothing seen."""

    @smach.cb_interface(outcomes=["succeeded", "failed"], output_keys=[PlanKey.ANSWER])
    def answer(ud: Any) -> str:
        result = _last_result(run, skill)
        text = sentence((number or _result_count)(result)) if result is not None else None
        if text is None:
            run.fail(label, Reason.NOT_FOUND, "I did not see enough to tell you")
            return "failed"
        ud[PlanKey.ANSWER] = text
        return "succeeded"
    return smach.CBState(answer)


def _result_count(result: Any) -> int:
    return int(result.count)


def _merged(leaves: Sequence[Count]) -> Callable[[Any], int]:
    """The number a count tells: the things in the world model's count record that this
    count's looks saw (the record merges every look by position, each thing once; a thing
    only an earlier count saw there is not told), else the count skill's own number. The
    leaves are in the order they run."""
    def number(result: Any) -> int:
        looked = [leaf for leaf in leaves if leaf.looked_at is not None]
        if not looked:
            return _result_count(result)
        since = min(float(leaf.looked_at or 0.0) for leaf in looked)
        last = looked[-1]
        if last.merged is None:
            return int(last.count) if last.count is not None else _result_count(result)
        return sum(1 for m in last.merged.members if m.time is not None and m.time >= since)
    return number


def _then(call: smach.State, after_label: str, after: smach.State) -> smach.StateMachine:
    """A skill call, then a state of the builder's; any failure -> failed."""
    sm = smach.StateMachine(outcomes=SUB_OUTCOMES)
    with sm:
        smach.StateMachine.add(child_label(after_label, call), call,
                               transitions=finish_transitions(call, after_label, "failed"))
        smach.StateMachine.add(after_label, after, transitions=finish_transitions(after, "succeeded", "failed"))
    expose_keys(sm)
    return sm


def _count_from_views(env: BuildEnv, label: str, leaf: Callable[[str], Count], plan: ViewPlan,
                      sentence: Callable[[int], str]) -> smach.StateMachine:
    """A count, then (viewpoints on, a budget of more than one attempt) the count again from
    up to budget - 1 other views of ``plan`` (`recovery.counting`), then COUNTED: the sentence
    of the merged count into the plan's answer. ``leaf(label)`` makes one count leaf."""
    first = leaf(label)
    slots = env.budget - 1 if env.behaviours.viewpoints else 0
    if slots <= 0:
        return _then(attempts(env, first), "COUNTED",
                     _answer_state(env.run, label, first.skill, sentence, _merged([first])))
    again = leaf(COUNT_AGAIN)
    views = CountViews(env.ctx, lambda robot: plan(robot, slots))
    counted = _answer_state(env.run, label, first.skill, sentence, _merged([first, again]))
    look = attempts(env, first)
    go = attempts(env, NavigateState(env.ctx, views.target, label=GO_TO_OTHER_VIEW))
    look_again = attempts(env, again)
    sm = smach.StateMachine(outcomes=SUB_OUTCOMES)
    with sm:
        smach.StateMachine.add(look.label, look, transitions=finish_transitions(look, CHOOSE_VIEW, "failed"))
        smach.StateMachine.add(CHOOSE_VIEW, ChooseView(views),
                               transitions={GO: go.label, DONE: "COUNTED", PREEMPTED: "preempted"})
        # a view it cannot reach, or a look there that fails, leaves the count as it was
        smach.StateMachine.add(go.label, go, transitions=finish_transitions(go, look_again.label, CHOOSE_VIEW))
        smach.StateMachine.add(look_again.label, look_again,
                               transitions=finish_transitions(look_again, CHOOSE_VIEW, CHOOSE_VIEW))
        smach.StateMachine.add("COUNTED", counted, transitions=finish_transitions(counted, "succeeded", "failed"))
    sm.register_start_cb(lambda *_: views.reset())
    expose_keys(sm)
    return sm


def _placement(arena: Arena, word: str | None) -> str:
    name = canon(arena, word)
    if name not in arena.locations:
        raise CompileError(f"I can only count what stands on a placement, not the {arena.display(name or '?')}")
    return name


def _category(arena: Arena, word: str | None) -> str:
    if not word:
        return ""
    name = unsaid.category_of(arena, word)
    if name is None:
        raise CompileError(f"I know no category called {word.replace('_', ' ')}")
    return name


def build_count_objects(env: BuildEnv, sub: Any, label: str) -> smach.State:
    """count-objects PLACEMENT CATEGORY?: count them (the skill looks along the top), with
    the viewpoints also from a lateral step and another side of the placement, and write
    the sentence that tells the merged number to the plan's answer."""
    arena = env.arena
    placement, category = _placement(arena, sub.arg(0)), _category(arena, sub.arg(1))
    where = f"on the {arena.display(placement)}"
    one, many = ((arena.display(arena.categories[category].singular), arena.display(arena.categories[category].plural))
                 if category else ("object", "objects"))

    def leaf(name: str) -> Count:
        return CountObjectsState(env.ctx, placement=placement, category=category, on_record=env.run.note, label=name)

    def sentence(n: int) -> str:
        return phrases.counted(n, one, many, where)
    return _count_from_views(env, label, leaf, lambda _robot, slots: object_count_views(arena, placement, slots),
                             sentence)


def build_count_people(env: BuildEnv, sub: Any, label: str) -> smach.State:
    """count-people ROOM DESCRIPTION...: count the people matching it as the head looks round,
    with the viewpoints also from the other views of the room that see whom the first look
    missed, and write the sentence that tells the merged number to the plan's answer."""
    arena = env.arena
    room = canon(arena, sub.arg(0))
    if room not in arena.rooms:
        raise CompileError(f"I can only count the people in a room, not at the {arena.display(room or '?')}")
    description = description_of(tuple(a for a in sub.args[1:] if a))
    one, many = people_words(description)
    where = f"in the {arena.display(room)}"

    def leaf(name: str) -> Count:
        return CountPeopleState(env.ctx, room=room, on_record=env.run.note, label=name, **description)

    def sentence(n: int) -> str:
        return phrases.counted(n, one, many, where)
    return _count_from_views(env, label, leaf, lambda robot, slots: people_count_views(arena, room, robot, slots),
                             sentence)


def build_compare_objects(env: BuildEnv, sub: Any, label: str) -> smach.State:
    """compare-objects COMPARISON PLACEMENT CATEGORY?: which of the objects the robot saw on
    the placement (its count just looked) wins the comparison, from the arena's sizes and
    masses (`queries.extreme_at`); into the plan's answer. None seen: the task fails."""
    arena, world = env.arena, env.ctx.world
    which = parse_value(Comparison, sub.arg(0) or "")
    if which is None:
        raise CompileError(f"I cannot compare objects by {(sub.arg(0) or '?').replace('_', ' ')}")
    placement, category = _placement(arena, sub.arg(1)), _category(arena, sub.arg(2))

    @smach.cb_interface(outcomes=["succeeded", "failed"], output_keys=[PlanKey.ANSWER])
    def compare(ud: Any) -> str:
        answer = extreme_at(world, which, placement, category)
        if answer.winner is None:
            env.run.fail(label, Reason.NOT_FOUND, answer.sentence.rstrip("."))
            return "failed"
        ud[PlanKey.ANSWER] = answer.sentence
        return "succeeded"
    return smach.CBState(compare)


Added = list[tuple[str, smach.State, dict[str, str]]]  # label, state, transitions

#: How far (m) from the person the robot stands to see the face it did not see (close up a
#: standing person's face is above the image).
FACE_VIEW_DISTANCE = 1.2
#: The turns (radians, about the person, from the side the robot first stood on) of the views
#: a learn that saw no face tries in turn: the far side (they had their back to the robot),
#: then each flank.
FACE_VIEW_TURNS = (math.pi, math.pi / 2, -math.pi / 2)
GO_TO_FACE = "GO_TO_FACE"


class FaceToFace:
    """Recovery of a learn_person that saw no face: the person the robot talks to (``person``:
    who it believes that is, read when the learn fails) has their face elsewhere; stand on
    another side of them (`FACE_VIEW_TURNS`), `FACE_VIEW_DISTANCE` away, facing them, and
    look again. The robot believes people face it (`states.people.standing_pose`); a face
    not in view says otherwise. Without a belief of where they are, it tries again from here."""

    keys: tuple[str, ...] = ()

    def __init__(self, ctx: Any, person: Callable[[], str]) -> None:
        self.ctx, self.person = ctx, person
        self._first_side: float | None = None
        self._pose: Pose2D | None = None

    def steps(self) -> list[RecoveryStep]:
        def go() -> NavTarget:
            assert self._pose is not None
            return NavTarget(pose=self._pose, use_yaw=True, description="the person's face")
        return [RecoveryStep(GO_TO_FACE, NavigateState(self.ctx, go, label=GO_TO_FACE))]

    def reset(self) -> None:
        self._first_side, self._pose = None, None

    def choose(self, attempt: int, record: ActionRecord, ud: Any) -> str | None:
        if record.reason != Reason.NOT_FOUND:
            return None
        world = self.ctx.world
        who = self.person()
        item = world.item(who) if who else None
        robot = world.robot.pose
        if item is None or item.pose is None or robot is None:
            return None
        p = item.pose
        if self._first_side is None:
            self._first_side = math.atan2(robot.y - p.y, robot.x - p.x)
        side = self._first_side + FACE_VIEW_TURNS[(attempt - 2) % len(FACE_VIEW_TURNS)]
        self._pose = Pose2D(p.x + FACE_VIEW_DISTANCE * math.cos(side), p.y + FACE_VIEW_DISTANCE * math.sin(side),
                            side + math.pi)
        return GO_TO_FACE


def _ask_and_learn(env: BuildEnv, label: str, first: Added, last: Added) -> smach.StateMachine:
    """``first`` states (going on to "ASK_NAME"), then: ask the person in front their name,
    listen (asking again when no name is heard), write the name heard to `PlanKey.PERSON`,
    remember their face under it (learn_person), then the ``last`` states."""
    arena, run = env.arena, env.run
    question = phrases.ask_name(arena.robot_facts)
    talking_to = [""]  # whom the robot asked (the person found: a track id), before the name heard

    def heard(text: str) -> str | None:
        return unsaid.heard_name(arena, text, "person")

    @smach.cb_interface(outcomes=["succeeded", "failed"], input_keys=[PlanKey.HEARD, PlanKey.PERSON],
                        output_keys=[PlanKey.PERSON])
    def understand(ud: Any) -> str:
        talking_to[0] = str(ud[PlanKey.PERSON] or "")
        said = heard(str(ud[PlanKey.HEARD]))
        if said is None:
            run.fail(label, Reason.NOT_UNDERSTOOD, "I did not understand the person's name")
            return "failed"
        ud[PlanKey.PERSON] = said
        return "succeeded"

    ask = SayState(env.ctx, question, on_record=run.note, label="ASK_NAME")
    listen = attempts(env, ListenState(env.ctx, on_record=run.note, label="LISTEN", output_keys=(PlanKey.HEARD,),
                                       understood=lambda text: heard(text) is not None),
                      AskAgain(env.ctx, question, phrases.sorry_phrase))
    # no face in view: look from another side of them (with the viewpoints on)
    learn = attempts(env, LearnPersonState(env.ctx, name=from_key(PlanKey.PERSON), on_record=run.note,
                                           label="LEARN_PERSON"),
                     FaceToFace(env.ctx, lambda: talking_to[0]) if env.behaviours.viewpoints else None)
    sm = smach.StateMachine(outcomes=SUB_OUTCOMES)
    with sm:
        for name, state, transitions in first:
            smach.StateMachine.add(name, state, transitions=transitions)
        smach.StateMachine.add("ASK_NAME", ask, transitions=finish_transitions(ask, listen.label, "failed"))
        smach.StateMachine.add(listen.label, listen, transitions=finish_transitions(listen, "UNDERSTAND", "failed"))
        smach.StateMachine.add("UNDERSTAND", smach.CBState(understand),
                               transitions={"succeeded": learn.label, "failed": "failed"})
        smach.StateMachine.add(learn.label, learn, transitions=finish_transitions(learn, last[0][0], "failed"))
        for name, state, transitions in last:
            smach.StateMachine.add(name, state, transitions=transitions)
    expose_keys(sm)
    return sm


def build_get_to_know(env: BuildEnv, sub: Any, label: str) -> smach.State:
    """get_to_know NAME: ask the person in front their name, listen, remember their face
    under the name heard, and (when it is NAME) say so. A person who says another name is
    remembered as who they are, and the task fails: it was not NAME."""
    arena, run = env.arena, env.run
    name = canon(arena, sub.arg(0))
    if name not in arena.people:
        raise CompileError(f"I can only get to know a person I know the name of, not {sub.arg(0)!r}")

    @smach.cb_interface(outcomes=["succeeded", "failed"], input_keys=[PlanKey.PERSON])
    def is_the_one(ud: Any) -> str:
        if ud[PlanKey.PERSON] == name:
            return "succeeded"
        run.fail(label, Reason.NOT_FOUND, f"the person here is {arena.display(str(ud[PlanKey.PERSON])).title()}, "
                                          f"not {arena.display(name).title()}")
        return "failed"

    nice = SayState(env.ctx, phrases.nice_to_meet(arena.display(name).title()), on_record=run.note, label="SAY_MET")
    # met is met, whether or not it could be said
    said = {o: "preempted" if o == "preempted" else "succeeded" for o in nice.get_registered_outcomes()}
    return _ask_and_learn(env, label, [], [
        ("IS_THE_ONE", smach.CBState(is_the_one), {"succeeded": "SAY_MET", "failed": "failed"}),
        ("SAY_MET", nice, said)])


def build_ask_name(env: BuildEnv, sub: Any, label: str) -> smach.State:
    """ask_name PLACE: the name of the person found at the place, into the plan's answer ("The
    person at the desk is Anna."): the name the face told, else the one they say when asked
    (their face is remembered under it)."""
    arena = env.arena
    place = canon(arena, sub.arg(0))
    where = f"{'in' if place in arena.rooms else 'at'} the {arena.display(place)}" if place else "here"

    @smach.cb_interface(outcomes=["succeeded", "unknown"], input_keys=[PlanKey.PERSON], output_keys=[PlanKey.ANSWER])
    def known(ud: Any) -> str:
        who = str(ud[PlanKey.PERSON] or "")
        if who not in arena.people:
            return "unknown"
        ud[PlanKey.ANSWER] = phrases.person_is_called(where, arena.display(who).title())
        return "succeeded"

    @smach.cb_interface(outcomes=["succeeded", "failed"], input_keys=[PlanKey.PERSON], output_keys=[PlanKey.ANSWER])
    def told(ud: Any) -> str:
        ud[PlanKey.ANSWER] = phrases.person_is_called(where, arena.display(str(ud[PlanKey.PERSON])).title())
        return "succeeded"
    return _ask_and_learn(env, label, [("KNOWN", smach.CBState(known), {"succeeded": "succeeded", "unknown": "ASK_NAME"})],
                          [("TOLD", smach.CBState(told), {"succeeded": "succeeded", "failed": "failed"})])
