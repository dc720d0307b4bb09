"""The plan compiler: a task list + the world model -> one nested SMACH plan machine.

The plan machine ``PLAN`` has one container per task, labelled by step and action_type
(``STEP_2_GET_OBJECT``), in task order. Each task container holds:

- ``CHECK_PRECONDITIONS``: the variant's preconditions (the robot holds what it is to hand
  over, a person was found, a hand is free for what it is to take: with an object in each of
  its two hands a third take is refused before it starts, unless an earlier task put one
  down; the robot has the skill the task needs: a task of a variant that requires a skill
  the robot lacks has no subtask states at all, and is always skipped, "I cannot count the
  drinks on the bookcase yet: I have no skill to count objects"; a task whose param is a
  marker word, ``room``, that the operator did not name when an earlier task asked: "I cannot
  guide Noah to the room because I do not know which room you mean"; ``holding`` of a
  category word is the object chosen for it); unmet, the task is skipped
  after ``ANNOUNCE_SKIP``. When the
  variant's goal already holds (``done_if``: the robot holds the object to fetch, is at the
  place to go to), the task ends ``succeeded`` at once, reason OK, with the record's message
  ("I already have the coke");
- the subtask states the task decomposes into (the ``decomposition`` of the action type's
  record in ``interpretation/actions/``, the variant chosen by the number and kind of
  params), chained on ``succeeded``; a skill call is an ``<LABEL>_ATTEMPTS`` container
  (`states.attempts.AttemptBudget`) whose children are the attempts and the recovery steps
  between them;
- ``ANNOUNCE_FAILURE``: any other outcome of a subtask ends there, the robot says what it
  could not do and why, and the task ends ``failed``; the plan goes on with the next task.

Plan data travels in userdata: the plan machine holds the plan-wide keys (`PlanKey`: the
person found, the words heard, the answer, the command position, what was chosen for a
category or a room, what the operator named for a marker), each task container its own
(``step``, ``search``); every container declares the keys its children use. Variants are
chosen by the params' kinds (`interpretation.actions.param_kinds`: ``category``, ``room``,
``marker`` beside ``object``, ``place``, ...).

Task outcomes: succeeded, failed, skipped, preempted. The plan ends ``succeeded`` when every
task succeeded, ``failed`` otherwise, ``preempted`` when cancelled. A task's record (outcome,
reason, message) is kept in the `PlanContext` by a termination callback of its container.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from typing import Any

import smach_compat as smach
from gpsr_smach import phrases
from gpsr_smach.behaviours import Behaviours
from gpsr_smach.decomposition import Decomposition, Subtask, Variant
from gpsr_smach.errors import CompileError
from gpsr_smach.explain import (
    arena_words,
    display,
    failure_phrase,
    failure_sentence,
    plan_sentence,
    subtask_phrase,
    task_verb,
)
from gpsr_smach.plan_context import (
    TASK_CANCELLED,
    TASK_FAILED,
    TASK_SKIPPED,
    TASK_SUCCEEDED,
    PlanContext,
    TaskRun,
)
from gpsr_smach.recovery import ObjectSearch
from gpsr_smach.subtasks import (
    ASK_WHICH,
    BuildEnv,
    PlanKey,
    already_there,
    build,
    canon,
    child_label,
    finish_transitions,
    initial_userdata,
    knows_where,
    label_of,
)
from gpsr_smach.unsaid import category_of, chosen_object, is_marker, told_name
from interpretation.actions import MEETING_ROLES, Catalogue, Role, param_kinds
from states.action_state import STEP_KEY
from states.attempts import AttemptBudget, expose_keys
from states.errors import UnknownSkillError
from states.navigate import NavTarget
from states.say import SayState
from states.skill_context import SkillContextProtocol as SkillContext  # any skill context compiles
from world_model.hands import Hand, hands_full
from world_model.reasons import Reason

TASK_OUTCOMES = ["succeeded", "failed", "skipped", "preempted"]
PLAN_OUTCOMES = ["succeeded", "failed", "preempted"]
PLAN_LABEL = "PLAN"


def task_label(task: Any) -> str:
    """``STEP_<n>_<ACTION_TYPE>``."""
    return f"STEP_{int(task.step)}_{str(task.action_type).upper()}"


@dataclass
class _Done:
    """Set by CHECK_PRECONDITIONS when the task's goal already held: the message to record."""

    message: str | None = None


@dataclass
class CompiledPlan:
    """A compiled plan: its machine, context (records), tasks and explanation."""

    machine: smach.StateMachine
    context: PlanContext
    tasks: list[Any]
    labels: list[str]
    sentences: list[str]
    subtasks: dict[str, list[Subtask]]

    @property
    def explanation(self) -> str:
        """The robot's plan explanation, in plain sentences."""
        return plan_sentence(self.sentences)

    def to_text(self) -> str:
        from gpsr_smach.introspection import to_text
        return to_text(self.machine, PLAN_LABEL)

    def to_dot(self) -> str:
        from gpsr_smach.introspection import to_dot
        return to_dot(self.machine, PLAN_LABEL)

    def outcomes(self) -> list[dict[str, Any]]:
        return [self.context.runs[int(t.step)].to_dict() for t in self.tasks]

    def step_of(self, label: str) -> int:
        """The step of the task whose container is ``label`` (0 for none)."""
        for task, own in zip(self.tasks, self.labels, strict=True):
            if own == label:
                return int(task.step)
        return 0

    def execute(self, command_pose: Any = None) -> str:
        """Run the plan machine from where the command was given (a `Pose2D`, or None when
        the robot does not know: "come back" then fails NOT_FOUND)."""
        ud = smach.UserData()
        ud[PlanKey.COMMAND_POSE] = command_pose
        return str(self.machine.execute(ud))

    @property
    def userdata(self) -> Any:
        """The plan machine's userdata: the plan-wide keys (`PlanKey`), as the plan left them."""
        return self.machine.userdata


class PlanCompiler:
    """Compiles task lists on one skill context (its world model gives the beliefs)."""

    def __init__(self, ctx: SkillContext, behaviours: Behaviours | None = None,
                 decomposition: Decomposition | None = None, catalogue: Catalogue | None = None) -> None:
        self.ctx = ctx
        self.behaviours = behaviours or Behaviours()
        if decomposition is None:
            decomposition = Decomposition.from_catalogue(catalogue)
        self.decomposition = decomposition
        self.catalogue = catalogue or decomposition.catalogue
        self._tasks: list[Any] = []

    @property
    def arena(self) -> Any:
        return self.ctx.world.arena

    # ------------------------------------------------------------------ variants

    def variant(self, task: Any) -> Variant:
        """The decomposition variant of a task; `CompileError` when there is none."""
        params = [str(p) for p in task.params]
        if task.action_type not in self.decomposition.variants:
            raise CompileError(f"I do not know how to do '{task.action_type}'")
        found = self.decomposition.variant_for(task.action_type, params, param_kinds(self.arena))
        if found is None:
            raise CompileError(f"I do not know how to do '{task.action_type}' with {params or 'no params'}")
        return found

    def subtasks_of(self, task: Any, tasks: Sequence[Any]) -> tuple[list[Subtask], dict[str, Any]]:
        """The subtasks the task's state machine runs (none when it needs a skill the robot
        lacks: it is then skipped, announced) and its preconditions."""
        subtasks, requires = self.variant(task).bind([str(p) for p in task.params])
        if self.lacking_skill(requires):
            return [], requires
        meets = self._meets_later(task, tasks)
        kept = [s for s in subtasks if s.only_if is None or (s.only_if == "meets" and meets)]
        return kept, requires

    def lacking_skill(self, requires: dict[str, Any]) -> str | None:
        """The skill a variant requires (``requires: {skill: NAME}``) that the robot's skill
        context does not have, or None."""
        skill = requires.get("skill")
        if not skill:
            return None
        try:
            self.ctx.action_type(str(skill))
        except (UnknownSkillError, KeyError):
            return str(skill)
        return None

    def _meets_later(self, task: Any, tasks: Sequence[Any]) -> bool:
        """Whether a later task deals with the person this one finds in person (hands them
        something, talks with them): they must then be approached."""
        return any(int(t.step) > int(task.step) and self.catalogue.has_role(t.action_type, role)
                   for t in tasks for role in MEETING_ROLES)

    # ------------------------------------------------------------------ compile

    def compile(self, tasks: Iterable[Any]) -> CompiledPlan:
        """One plan machine for the task list (see the module docstring)."""
        task_list = list(tasks)
        if not task_list:
            raise CompileError("the task list is empty")
        plan = PlanContext(task_list)
        self._tasks = task_list
        decomposed = {task_label(t): self.subtasks_of(t, task_list) for t in task_list}
        labels = [task_label(t) for t in task_list]
        if len(set(labels)) != len(labels):
            raise CompileError("two tasks have the same step")
        machine = smach.StateMachine(outcomes=PLAN_OUTCOMES, input_keys=[PlanKey.COMMAND_POSE])
        for key, value in initial_userdata().items():  # upstream's update() takes UserData only
            machine.userdata[key] = value
        sentences: list[str] = []
        held_before = self._held_before(task_list)
        # Every task container is built before the plan machine is opened: a build error
        # inside ``with machine:`` would leave upstream smach's construction lock taken.
        containers = []
        for task, label in zip(task_list, labels, strict=True):
            subtasks, requires = decomposed[label]
            run = TaskRun(task, label)
            plan.runs[int(task.step)] = run
            containers.append(self._task_machine(task, subtasks, requires, plan, run, task_list,
                                                 holds_two=len(held_before[label]) >= len(Hand)))
            if self.lacking_skill(requires):
                sentences.append(phrases.will_say_cannot(task_verb(task, self.arena, self.catalogue)))
            else:
                sentences.extend(self._phrases(task, subtasks))
        with machine:
            for i, (label, container) in enumerate(zip(labels, containers, strict=True)):
                nxt = labels[i + 1] if i + 1 < len(labels) else "FINISH"
                smach.StateMachine.add(label, container, transitions={
                    "succeeded": nxt, "skipped": nxt,
                    "failed": nxt if self.behaviours.go_on else "failed",
                    "preempted": "preempted"})

            @smach.cb_interface(outcomes=["succeeded", "failed"])
            def finish(_ud: Any) -> str:
                done = all(r.outcome == TASK_SUCCEEDED for r in plan.runs.values())
                return "succeeded" if done else "failed"
            smach.StateMachine.add("FINISH", smach.CBState(finish),
                                   transitions={"succeeded": "succeeded", "failed": "failed"})
        return CompiledPlan(machine, plan, task_list, labels, sentences,
                            {k: v[0] for k, v in decomposed.items()})

    def _held_before(self, tasks: Sequence[Any]) -> dict[str, tuple[str, ...]]:
        """What the plan expects the robot to hold when each task starts (by task label), if
        every task before it succeeds: what it holds now, plus each object a task takes
        (``requires: free_hand``, while a hand is free), minus each object a task hands over or
        puts down (``requires: holding``)."""
        held = list(self.ctx.world.robot.holding)
        out: dict[str, tuple[str, ...]] = {}
        for task in tasks:
            out[task_label(task)] = tuple(held)
            _, requires = self.variant(task).bind([str(p) for p in task.params])
            if requires.get("free_hand"):
                obj = canon(self.arena, requires["free_hand"])
                if obj not in held and len(held) < len(Hand):
                    held.append(obj)
            if requires.get("holding"):
                gone = canon(self.arena, requires["holding"])
                held = [h for h in held if h != gone]
        return out

    def _task_machine(self, task: Any, subtasks: list[Subtask], requires: dict[str, Any],
                      plan: PlanContext, run: TaskRun, tasks: Sequence[Any],
                      holds_two: bool = False) -> smach.StateMachine:
        arena, world, behaviours = self.arena, self.ctx.world, self.behaviours
        env = BuildEnv(self.ctx, behaviours, plan, run, holds_two=holds_two, catalogue=self.catalogue)
        params = [str(p) for p in task.params]
        variant = self.variant(task)
        done_if, done = variant.bind_done(params), _Done()
        verb = task_verb(task, arena, self.catalogue)
        lacking = self.lacking_skill(requires)
        # the marker words (the room) the task needs the operator to have named before it
        # runs; the task that asks provides them
        asked = {s.arg(0) for s in subtasks if s.name == ASK_WHICH}
        needs = [p for p in dict.fromkeys(params) if is_marker(arena, p) and p not in asked]
        names = _unique([label_of(arena, s) for s in subtasks])
        built = [build(env, s, label) for s, label in zip(subtasks, names, strict=True)]
        labels = [child_label(label, state) for label, state in built]
        for (name, state), sub in zip(built, subtasks, strict=True):
            run.phrases[name] = failure_phrase(arena, sub, self._where(task, sub))
            if isinstance(state, smach.StateMachine) and not isinstance(state, AttemptBudget):
                for inner in _descendants(state):
                    run.aliases[inner] = name
        sm = smach.StateMachine(outcomes=TASK_OUTCOMES)
        sm.userdata[STEP_KEY] = int(task.step)
        announce = behaviours.announce_failures
        failed_to = "ANNOUNCE_FAILURE" if announce else "failed"

        def already_done() -> bool:
            """Whether the variant's goal holds already (then there is nothing to do)."""
            held = done_if.get("holding")
            if held and canon(arena, held) in world.robot.holding:
                return True
            place = done_if.get("at")
            there = already_there(env) if place else None
            return there is not None and there(NavTarget(place=canon(arena, place)))

        @smach.cb_interface(outcomes=["ok", "unmet", "done"] if done_if else ["ok", "unmet"],
                            input_keys=[PlanKey.PERSON_FOUND, PlanKey.CHOSEN, PlanKey.TOLD],
                            output_keys=[PlanKey.SEARCH])
        def check(ud: Any) -> str:
            run.reset()
            done.message = None
            ud[PlanKey.SEARCH] = ObjectSearch()  # where this task looks for its object: none yet
            if lacking:  # not a behaviour: without the skill there is nothing the task could do
                run.fail("CHECK_PRECONDITIONS", Reason.INVALID_GOAL, phrases.lacks_skill(verb, lacking))
                return "unmet"
            unknown = next((m for m in needs if told_name(ud[PlanKey.TOLD], m) is None), None) if needs else None
            if unknown is not None:  # nor is this: no place to go to
                run.fail("CHECK_PRECONDITIONS", Reason.NOT_FOUND,
                         f"I cannot {verb} because {phrases.unknown_marker(unknown)}")
                return "unmet"
            if not behaviours.preconditions:
                return "ok"
            if done_if and already_done():
                message = variant.done_message
                done.message = message.render(params, arena_words(arena)) if message is not None else "done"
                return "done"
            taking = canon(arena, requires.get("free_hand")) if requires.get("free_hand") else None
            if taking and taking not in world.robot.holding and world.robot.hands_full:
                full = hands_full([display(arena, obj) for obj in world.robot.holding])
                run.fail("CHECK_PRECONDITIONS", Reason.INVALID_GOAL, phrases.cannot_take(verb, full))
                return "unmet"
            # the object held: for a category word the one an earlier task chose (or one held)
            word = requires.get("holding")
            held = (chosen_object(world, ud[PlanKey.CHOSEN], word) if category_of(arena, word) else canon(arena, word)) \
                if word else None
            if word and (held is None or held not in world.robot.holding):
                held = held or canon(arena, word)
                run.fail("CHECK_PRECONDITIONS", Reason.NOT_HOLDING,
                         f"I cannot {verb} because I do not have the {display(arena, held)}")
                return "unmet"
            if requires.get("person_found") and not ud[PlanKey.PERSON_FOUND]:
                run.fail("CHECK_PRECONDITIONS", Reason.NOT_FOUND,
                         f"I cannot {verb} because I did not find the person")
                return "unmet"
            return "ok"

        def failure_text() -> str:
            failure = run.failure
            if failure is None:
                return phrases.COULD_NOT
            what = run.phrases.get(failure.label, "do it")
            return failure_sentence(what, failure.reason)

        def skip_text() -> str:
            failure = run.failure
            return phrases.skipped(failure.message if failure else "I cannot do this task")

        first = labels[0] if labels else "succeeded"
        with sm:
            checked = {"ok": first, "unmet": "ANNOUNCE_SKIP" if announce else "skipped"}
            if done_if:
                checked["done"] = "succeeded"
            smach.StateMachine.add("CHECK_PRECONDITIONS", smach.CBState(check), transitions=checked)
            for i, (label, (_, state)) in enumerate(zip(labels, built, strict=True)):
                nxt = labels[i + 1] if i + 1 < len(labels) else "succeeded"
                smach.StateMachine.add(label, state, transitions=finish_transitions(state, nxt, failed_to))
            if announce:
                fail_say = SayState(self.ctx, failure_text, label="ANNOUNCE_FAILURE")
                smach.StateMachine.add("ANNOUNCE_FAILURE", fail_say,
                                       transitions=finish_transitions(fail_say, "failed", "failed"))
                skip_say = SayState(self.ctx, skip_text, label="ANNOUNCE_SKIP")
                smach.StateMachine.add("ANNOUNCE_SKIP", skip_say,
                                       transitions=finish_transitions(skip_say, "skipped", "skipped"))
        sm.register_termination_cb(_record_outcome, [run, done])
        expose_keys(sm, own=(STEP_KEY, PlanKey.SEARCH))
        return sm

    def _where(self, task: Any, sub: Subtask) -> str | None:
        """The place a find is about, for "I could not find the soup in the office"."""
        if sub.name != "find-object":
            return None
        if sub.arg(1):
            return sub.arg(1)
        params = [str(p) for p in task.params]
        return params[1] if len(params) > 1 else None

    def _phrases(self, task: Any, subtasks: list[Subtask]) -> list[str]:
        out: list[str] = []
        params = [str(p) for p in task.params]
        for sub in subtasks:
            if sub.name == "ask_for" and knows_where(self.ctx.world, sub.arg(0), sub.arg(1)):
                continue
            if sub.name == "go_to" and len(params) > 1:
                continue  # the task before already went to the place the command named
            phrase = subtask_phrase(self.arena, sub)
            if sub.name == "drop manipulator" and sub.arg(1) == "person":
                named = self._person_named_before(task)
                if named:
                    phrase = f"hand it to {named}"
            if phrase and (not out or out[-1] != phrase):
                out.append(phrase)
        return out

    def _person_named_before(self, task: Any) -> str | None:
        named = None
        for other in self._tasks:
            if int(other.step) >= int(task.step):
                break
            params = [str(p) for p in other.params]
            if self.catalogue.has_role(other.action_type, Role.FIND_PERSON) and len(params) == 2:
                named = display(self.arena, params[0])
        return named


def _record_outcome(_ud: Any, _terminal: Any, outcome: Any, run: TaskRun, done: _Done) -> None:
    """Termination callback of a task container: keep its outcome, reason and message."""
    mapping = {"succeeded": TASK_SUCCEEDED, "failed": TASK_FAILED, "skipped": TASK_SKIPPED,
               "preempted": TASK_CANCELLED}
    run.outcome = mapping.get(str(outcome), TASK_FAILED)
    failure = run.failure
    if run.outcome == TASK_SUCCEEDED and done.message is not None:
        run.reason, run.message = Reason.OK, done.message  # its goal already held
    elif run.outcome == TASK_SUCCEEDED:
        run.reason, run.message = "", "done"
    elif run.outcome == TASK_CANCELLED:
        run.reason, run.message = Reason.CANCELLED, "the command was cancelled"
    elif failure is not None:
        run.reason = failure.reason
        what = run.phrases.get(failure.label)
        run.message = failure.message if run.outcome == TASK_SKIPPED or not what else \
            f"I could not {what}: {failure.message}" if failure.message else f"I could not {what}"
    else:
        run.reason, run.message = Reason.INTERNAL, "the task failed"


def _descendants(container: Any) -> list[str]:
    """The labels of every state inside ``container`` (the leaves of its budgets too)."""
    out: list[str] = []
    for label, child in container.get_children().items():
        out.append(str(label))
        if isinstance(child, smach.StateMachine):
            out += _descendants(child)
    return out


def _unique(labels: list[str]) -> list[str]:
    seen: dict[str, int] = {}
    out = []
    for label in labels:
        n = seen.get(label, 0) + 1
        seen[label] = n
        out.append(label if n == 1 else f"{label}_{n}")
    return out


if __name__ == "__main__":  # python -m gpsr_smach.compiler "COMMAND": see gpsr_smach.compiler_cli
    import sys

    from gpsr_smach.compiler_cli import main

    sys.exit(main())
