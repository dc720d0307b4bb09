"""Fakes for the session tests: a robot whose operator is the simulator's scripted operator
(its rules, without ROS or physics) and a command runner that succeeds or fails by rule."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

import yaml

from gpsr_smach.dialogue.open_challenge import BeliefCheck, Sighting
from gpsr_smach.dialogue.session import Heard
from interpretation.results import InterpretationResult
from sim_bridge.operator import Script
from sim_bridge.scenario import parse_scripts


@dataclass
class FakeRobot:
    """Says and listens through a scripted operator; time advances 1 s per sentence."""

    operator: Script
    sightings: list[Sighting] | None = field(default_factory=list)
    said: list[str] = field(default_factory=list)
    heard: list[str] = field(default_factory=list)
    looked: list[BeliefCheck] = field(default_factory=list)
    door_opened: bool = True
    waiting: int = 0
    time: float = 0.0
    _reply: str | None = None

    @staticmethod
    def from_yaml(text: str, sightings: list[Sighting] | None = None) -> FakeRobot:
        scripts = parse_scripts(yaml.safe_load(text))
        return FakeRobot(scripts["operator"], [] if sightings is None else sightings)

    def say(self, text: str) -> None:
        self.time += 1.0
        self.said.append(text)
        _matched, reply = self.operator.react(text)
        if reply is not None:
            self.operator.last_said = reply
        self._reply = reply

    def listen(self, timeout: float, expected: Sequence[str]) -> Heard:
        self.time += 1.0
        reply, self._reply = self._reply, None
        if reply is None:
            self.time += timeout
            return Heard("", False, "NO_SPEECH")
        self.heard.append(reply)
        return Heard(reply, True)

    def wait_for_door(self) -> bool:
        return self.door_opened

    def go_to_waiting_pose(self) -> bool:
        self.waiting += 1
        return True

    def look_for(self, check: BeliefCheck) -> list[Sighting] | None:
        self.looked.append(check)
        return self.sightings

    def sim_time(self) -> float:
        return self.time


@dataclass
class FakeRunner:
    """Every task succeeds unless its action_type is in `fail`; records what it ran."""

    fail: set[str] = field(default_factory=set)
    ran: list[str] = field(default_factory=list)

    def run(self, text: str, result: InterpretationResult) -> dict[str, Any]:
        self.ran.append(text)
        outcomes = []
        for t in result.tasks:
            ok = t.action_type not in self.fail
            outcomes.append({"step": t.step, "action_type": t.action_type,
                             "outcome": "succeeded" if ok else "failed",
                             "reason": "OK" if ok else "NOT_FOUND", "message": "" if ok else "not there"})
        overall = "succeeded" if all(o["outcome"] == "succeeded" for o in outcomes) else "failed"
        return {"text": text, "tasks": result.tasks.to_list(), "outcomes": outcomes, "outcome": overall}
