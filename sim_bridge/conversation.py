"""Speech in the scene: everything said and when, the replies due later, and the scripts by
which the operator and the people react to the robot.

Kept apart from the physics because it runs on sim time alone: the robot's words go out when
said, a listener's reply is queued for when the robot has finished plus the script's delay,
and the listen skill takes the next unheard utterance (through the speech fault, which may
garble or lose it).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass, field
from typing import Any

from sim_bridge.faults import Faults, garble
from sim_bridge.operator import OPERATOR, PERSON_HEARING_RANGE, Script, Utterance
from sim_bridge.scenario import parse_scripts
from sim_bridge.scene import PersonState
from world_model.arena import Question
from world_model.camera import HALF_FOV_H
from world_model.geometry import Point
from world_model.reasons import Reason

SPEECH_WORDS_PER_SECOND = 2.5
#: Sim seconds: what was said this long before listen starts is still heard; so is what was
#: said since the robot last finished speaking, up to `REPLY_MEMORY` back (its recogniser runs
#: on after it spoke, however long its say skill took to report back: under load that took
#: 10 s once, and the reply the operator gave meanwhile was lost).
LISTEN_MEMORY = 3.0
REPLY_MEMORY = 30.0
#: Whom the robot speaks to: a listener within this of where its head points (the camera's
#: horizontal half field of view) is faced, and answers before anyone it does not face.
ADDRESSED_HALF_ANGLE = HALF_FOV_H
#: How much a faced listener's distance counts beside how far they stand off that line.
ALONG_WEIGHT = 0.1


def _operator_only() -> dict[str, Script]:
    return {OPERATOR: Script(OPERATOR)}


@dataclass
class Conversation:
    """The speech log (`speech`), replies not yet said (`pending_speech`: time, speaker, text,
    in time order), each speaker's script, and who is told of every utterance (`on_speech`)."""

    scripts_raw: dict[str, Any] = field(default_factory=dict)
    scripts: dict[str, Script] = field(default_factory=_operator_only)
    speech: list[Utterance] = field(default_factory=list)
    pending_speech: list[tuple[float, str, str]] = field(default_factory=list)
    on_speech: list[Callable[[Utterance], None]] = field(default_factory=list)
    #: When the robot finished its last sentence (sim time).
    robot_done_at: float = 0.0

    def say_out(self, u: Utterance) -> None:
        self.speech.append(u)
        for cb in self.on_speech:
            cb(u)

    def queue(self, t: float, speaker: str, text: str) -> None:
        """`speaker` will say `text` at sim time `t`."""
        self.pending_speech.append((t, speaker, text))
        self.pending_speech.sort(key=lambda e: e[0])

    def say_due(self, now: float) -> None:
        """Say every queued reply whose time has come."""
        while self.pending_speech and self.pending_speech[0][0] <= now:
            t, speaker, text = self.pending_speech.pop(0)
            self.say_out(Utterance(t, speaker, text))

    def forget(self) -> None:
        """Nothing queued is said and nothing said before is heard (a staging reset)."""
        self.pending_speech.clear()
        for u in self.speech:
            u.heard = True

    def robot_says(self, text: str, now: float, end_time: float, robot_at: Point,
                   people: Mapping[str, PersonState], heading: float | None = None) -> None:
        """The robot said `text` (finishing at end_time): of the present listeners in hearing
        range whose script matches, the one the robot faces queues its reply: with its
        ``heading`` (where its head points) known, of those within the camera's field of view
        (`ADDRESSED_HALF_ANGLE`) the one nearest the line it looks along (off it sideways, plus
        `ALONG_WEIGHT` of the distance: of two on it, the nearer); the nearest of all when it
        faces none of them (or its heading is not known)."""
        self.say_out(Utterance(now, "robot", text, heard=True))
        self.robot_done_at = end_time
        rx, ry = robot_at
        best: tuple[tuple[int, float], str, str, float] | None = None
        for speaker, script in self.scripts.items():
            st = people.get(speaker)
            if st is None or not st.present(now):
                continue
            dx, dy = st.pose.x - rx, st.pose.y - ry
            d = math.hypot(dx, dy)
            if script.hearing_range is not None and d > script.hearing_range:
                continue
            matched, reply = script.react(text, d)
            if not matched or reply is None:
                continue
            rank = (1, d)  # not faced: by distance, after everyone faced
            if heading is not None and d > 1e-9:
                off = math.atan2(math.sin(math.atan2(dy, dx) - heading), math.cos(math.atan2(dy, dx) - heading))
                if abs(off) <= ADDRESSED_HALF_ANGLE:  # faced: nearest the line it looks along
                    rank = (0, d * abs(math.sin(off)) + ALONG_WEIGHT * d)
            if best is None or rank < best[0]:
                best = (rank, speaker, reply, script.reply_delay)
        if best is not None:
            _, speaker, reply, delay = best
            self.scripts[speaker].last_said = reply
            self.queue(end_time + delay, speaker, reply)

    def listen_since(self, now: float) -> float:
        """From when a listen that starts ``now`` hears what was said (see `LISTEN_MEMORY`)."""
        return min(now - LISTEN_MEMORY, max(self.robot_done_at, now - REPLY_MEMORY))

    def next_heard(self, since: float) -> Utterance | None:
        for u in self.speech:
            if not u.heard and u.speaker != "robot" and u.t >= since:
                return u
        return None

    def set_scripts(self, raw: dict[str, Any], people: Iterable[str], questions: tuple[Question, ...],
                    seed: int) -> None:
        """Operator and people scripts (a scenario's `operator:`/`people:` sections); dialogue
        state starts afresh. The arena's questions go to people (the operator too) without one,
        picked by seed."""
        self.scripts_raw = raw
        scripts = parse_scripts(raw)
        scripts.setdefault(OPERATOR, Script(OPERATOR))
        listeners = [(i, name) for i, name in enumerate(people) if name != OPERATOR]
        listeners.append((len(listeners) + 1, OPERATOR))  # picked last: the people keep their questions
        for i, name in listeners:
            script = scripts.setdefault(name, Script(name, hearing_range=PERSON_HEARING_RANGE))
            if script.question is None and questions:
                q = questions[(seed * 7 + i) % len(questions)]
                script.question = (q.text, q.answer)
        self.scripts = scripts


def hear(u: Utterance, faults: Faults) -> tuple[str, str]:
    """Mark an utterance heard; returns (text, reason): the speech fault may garble it or
    lose it (reason NO_SPEECH)."""
    u.heard = True
    if faults.attempt_fails("speech_recognition"):
        rng = faults.rng("speech_recognition")
        if rng.random() < 0.5:
            return "", Reason.NO_SPEECH
        return garble(u.text.lower(), rng), Reason.OK
    return u.text.lower(), Reason.OK
