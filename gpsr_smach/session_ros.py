"""The session's robot on ROS 2: say, listen, door, waiting pose and "go and look" as the leaf
states of `states/` (the same action clients the plans use), run one at a time.

Used by the executor node in session mode; the session machine itself (`gpsr_smach.session`)
knows nothing of ROS. Session events are published as JSON on `SESSION_TOPIC` so tools (the
demo) can show the dialogue, the plans and the outcomes.
"""

from __future__ import annotations

import json
from collections.abc import Sequence
from typing import Any

from gpsr_smach.open_challenge import BeliefCheck, Sighting
from gpsr_smach.session import Heard, SessionEvent
from states.find_objects import FindObjectsState
from states.find_people import FindPeopleState
from states.listen import ListenState
from states.navigate import NavigateState, NavTarget
from states.say import SayState
from states.skill_context import SkillContext
from states.wait_for_door import WaitForDoorState

#: Where the executor publishes session events (std_msgs/String, one JSON object each).
SESSION_TOPIC = "/gpsr/executor/session"


class RosSessionRobot:
    """`SessionRobot` over the skill action servers."""

    def __init__(self, ctx: SkillContext) -> None:
        self.ctx = ctx

    def say(self, text: str) -> None:
        SayState(ctx=self.ctx, text=text, label="SESSION_SAY").execute(None)

    def listen(self, timeout: float, expected: Sequence[str]) -> Heard:
        state = ListenState(self.ctx, timeout=timeout, expected=tuple(expected), attempts=1,
                            label="SESSION_LISTEN")
        outcome = state.execute(None)
        record = state.record
        if outcome != "succeeded" or not state.heard.strip():
            return Heard("", False, record.reason or "NO_SPEECH")
        speaker = str(getattr(record.result, "speaker", "") or "operator")
        return Heard(state.heard, True, "OK", speaker)

    def wait_for_door(self) -> bool:
        return WaitForDoorState(self.ctx, label="SESSION_WAIT_FOR_DOOR").execute(None) == "succeeded"

    def go_to_waiting_pose(self) -> bool:
        state = NavigateState(self.ctx, NavTarget(place="waiting_pose"), label="SESSION_GO_TO_WAITING_POSE")
        ok = state.execute(None) == "succeeded"
        if ok:
            try:
                self.ctx.world.remember_command_position(self.ctx.belief_time())
            except Exception:  # noqa: BLE001 - the belief is a convenience here
                pass
        return ok

    def look_for(self, check: BeliefCheck) -> list[Sighting] | None:
        target = NavTarget(place=check.place or "", pose=check.pose,
                           description=check.person or check.place or check.obj)
        if NavigateState(self.ctx, target, label="CHECK_NAVIGATE").execute(None) != "succeeded":
            return None
        seen: list[Sighting] = []
        if check.person:
            people = FindPeopleState(self.ctx, name=check.person, room=check.room or "", label="CHECK_FIND_PEOPLE")
            people.execute(None)
            seen += _sightings(people.record.result)
        objects = FindObjectsState(self.ctx, names=[], location=check.place or "", attempts=1,
                                   label="CHECK_FIND_OBJECTS")
        objects.execute(None)
        seen += _sightings(objects.record.result)
        return seen

    def sim_time(self) -> float:
        return self.ctx.sim_now()


def _sightings(result: Any) -> list[Sighting]:
    out = []
    for d in getattr(result, "detections", None) or []:
        out.append(Sighting(str(d.name), str(d.kind), float(d.x), float(d.y), str(d.location), str(d.room)))
    return out


def event_json(event: SessionEvent) -> str:
    """A session event as one JSON object (for `SESSION_TOPIC`)."""
    return json.dumps({"kind": event.kind, "sim_time": event.sim_time, "text": event.text,
                       "data": event.data}, default=str)
