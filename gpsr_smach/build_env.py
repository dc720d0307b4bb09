"""What every subtask builder shares: the plan's userdata keys (`PlanKey`), the build
environment (`BuildEnv`), and the small helpers that wrap a skill call in its attempts and
chain states on ``succeeded``.

A module of its own so that the builders can live in more than one module
(`gpsr_smach.subtasks`, `gpsr_smach.unsaid_subtasks`) without importing each other in a
circle; `gpsr_smach.subtasks` hands every name here out again.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import smach_compat as smach
from gpsr_smach.behaviours import Behaviours
from gpsr_smach.plan_context import PlanContext, TaskRun
from gpsr_smach.recovery import SEARCH_KEY
from interpretation.actions import Catalogue, default_catalogue
from states.action_state import PREEMPTED, SUCCEEDED, ActionState
from states.attempts import AttemptBudget, Recovery, expose_keys
from states.find_objects import CHOSEN_KEY
from states.find_people import PERSON_FOUND_KEY, PERSON_KEY
from states.listen import HEARD_KEY
from states.skill_context import SkillContextProtocol
from world_model.arena import Arena

#: Outcomes of the composite subtasks (small machines and checks).
SUB_OUTCOMES = ["succeeded", "failed", "preempted"]


class PlanKey:
    """The userdata keys of a plan: what one task hands the next. The plan machine holds
    them (`initial_userdata`); each task's own keys (its step, its object search) live in
    its container."""

    PERSON = PERSON_KEY              # the person found last (a name or a track id)
    PERSON_FOUND = PERSON_FOUND_KEY  # whether a person search of the plan succeeded
    HEARD = HEARD_KEY                # the words heard last
    ANSWER = "answer"                # what to tell: the answer to the question heard, what was learnt
    COMMAND_POSE = "command_pose"    # where the command was given (Pose2D or None)
    SEARCH = SEARCH_KEY              # the task's object search (`ObjectSearch`)
    #: What the robot chose for a word the command left open (a dict): the object it found
    #: for a category word (snacks -> pringles), the placement it puts things on in a room
    #: (kitchen -> bookcase).
    CHOSEN = CHOSEN_KEY
    #: What the operator named, asked before the plan started, for a marker word (a dict:
    #: room -> bedroom; `interpretation.actions.Marker`).
    TOLD = "told"


def initial_userdata() -> dict[str, Any]:
    """The plan-wide keys with their values before the first task."""
    return {PlanKey.PERSON: "", PlanKey.PERSON_FOUND: False, PlanKey.HEARD: "", PlanKey.ANSWER: "",
            PlanKey.COMMAND_POSE: None, PlanKey.CHOSEN: {}, PlanKey.TOLD: {}}


@dataclass
class BuildEnv:
    """What a builder needs: the skills, the beliefs, the switches and the task's records."""

    ctx: SkillContextProtocol
    behaviours: Behaviours
    plan: PlanContext
    run: TaskRun
    #: The plan expects the robot to hold two objects (one in each hand) when this task
    #: starts: its release then says which hand let go.
    holds_two: bool = False
    #: The action catalogue the plan was compiled with (None: the shipped one).
    catalogue: Catalogue | None = None

    @property
    def arena(self) -> Arena:
        return self.ctx.world.arena

    @property
    def budget(self) -> int:
        return self.behaviours.budget

    @property
    def records(self) -> Catalogue:
        return self.catalogue or default_catalogue()


def canon(arena: Arena, word: str | None) -> str:
    """The canonical arena name of a word ("" for none; the word itself when unknown)."""
    if not word:
        return ""
    return arena.resolve(word) or word


def is_arena_person(arena: Arena, word: str | None) -> bool:
    return bool(word) and arena.kind_of(word or "") == "person"


def attempts(env: BuildEnv, leaf: ActionState, recovery: Recovery | None = None,
             budget: Any = None) -> AttemptBudget:
    """A skill call of the plan: ``leaf`` in its budget of attempts (the behaviours')."""
    return AttemptBudget(leaf, env.budget if budget is None else budget, recovery)


def child_label(label: str, state: smach.State) -> str:
    """The label a subtask's state is added under: ``<LABEL>_ATTEMPTS`` for a skill call."""
    return state.label if isinstance(state, AttemptBudget) else label


def finish_transitions(state: smach.State, next_label: str, failed: str) -> dict[str, str]:
    """succeeded -> next, preempted -> preempted, every other outcome -> ``failed``."""
    out: dict[str, str] = {}
    for outcome in state.get_registered_outcomes():
        if outcome == SUCCEEDED:
            out[outcome] = next_label
        elif outcome == PREEMPTED:
            out[outcome] = PREEMPTED
        else:
            out[outcome] = failed
    return out


def chain(sm: smach.StateMachine, states: list[tuple[str, smach.State]]) -> None:
    """Add ``states`` to ``sm`` one after the other (on succeeded), any failure -> failed;
    ``sm`` declares the keys they use."""
    with sm:
        for i, (label, state) in enumerate(states):
            nxt = states[i + 1][0] if i + 1 < len(states) else "succeeded"
            smach.StateMachine.add(label, state, transitions=finish_transitions(state, nxt, "failed"))
    expose_keys(sm)
