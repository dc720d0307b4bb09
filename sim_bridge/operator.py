"""The scripted operator and people: they hear what the robot says and answer by rules.

A rule is data: `{when_robot_says: REGEX, reply: TEXT}` (or `silent: true`), optionally
`times: N` (used at most N times). Rules are tried in order, the script's own first, then the
defaults (unless `defaults: false`). A reply may use `{group}` of the regex's named groups,
`{next_command}` (the operator's next command), `{last}` (what the speaker said last),
`{question}` (the person's question) and `{name}`. A reply that needs `{next_command}` when no
command is left is silent. A person asked their name says it ("my name is anna"). A found person who asked a question checks the next thing the robot
says against the answer and says whether it was right.

Every listener within its hearing range tries its rules; of those with a match, the one the
robot faces speaks (of those within the camera's field of view, the one nearest the line its
head looks along; the nearest of all when it faces none of them), `reply_delay` sim seconds
after the robot finished speaking. The operator hears the robot anywhere (it gives commands from the waiting pose), but asks its question only as a person
does, from within a person's hearing range: a robot that did not come to it is not asked.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from typing import Any

# the operator's name, the same in the simulator and in the executor's beliefs
from world_model.world import OPERATOR as OPERATOR

#: Metres within which a person (not the operator) hears the robot, unless their script says.
PERSON_HEARING_RANGE = 2.5


class ScriptError(ValueError):
    """A malformed operator or person script; the message names the entry."""


@dataclass
class Rule:
    pattern: re.Pattern[str]
    reply: str | None  # None: stay silent
    times: int | None = None
    within: float | None = None  # metres: the rule applies only this near the robot

    @staticmethod
    def parse(raw: Any, where: str) -> Rule:
        if not isinstance(raw, dict) or "when_robot_says" not in raw:
            raise ScriptError(f"{where}: a rule needs when_robot_says (a regex) and reply or silent: true")
        unknown = set(raw) - {"when_robot_says", "reply", "silent", "times"}
        if unknown:
            raise ScriptError(f"{where}: unknown key(s) {sorted(unknown)}")
        try:
            pattern = re.compile(str(raw["when_robot_says"]), re.IGNORECASE)
        except re.error as exc:
            raise ScriptError(f"{where}.when_robot_says: bad regex ({exc})") from None
        silent = bool(raw.get("silent", False))
        if not silent and "reply" not in raw:
            raise ScriptError(f"{where}: give reply or silent: true")
        times = raw.get("times")
        return Rule(pattern, None if silent else str(raw["reply"]), None if times is None else int(times))


CONFIRM = r"(did you say|did you mean|do you want me to|you want me to|should i|is (that|this) (right|correct)|robot yes or robot no|say robot yes)"
# "I am ready for your question" is not a call for a command
READY = (r"((i am|i'm) ready(?! for (a|your|the) question)|ready for (a|your|the next) command|"
         r"what can i do for you|how can i help|"
         r"give me (a|your|the next) command|tell me (a|your|the next) command|waiting for (a|your) command)")
REPEAT = r"(please repeat|could you repeat|say (it|that) again|i did not understand|i didn't understand)"
#: Asked their name, a person says it (the operator is never asked: the robot knows them).
NAME = r"(what is your name|what's your name|who are you|may i (know|have) your name|tell me your name)"
ASK = r"(your question|ask me|what (do you|would you) (want|like) to (ask|know)|do you have a question)"

DEFAULT_OPERATOR_RULES = [
    Rule(re.compile(READY, re.IGNORECASE), "{next_command}"),
    Rule(re.compile(REPEAT, re.IGNORECASE), "{last}"),
    Rule(re.compile(CONFIRM, re.IGNORECASE), "robot yes"),
    Rule(re.compile(ASK, re.IGNORECASE), "{question}", within=PERSON_HEARING_RANGE),
]
DEFAULT_PERSON_RULES = [
    Rule(re.compile(NAME, re.IGNORECASE), "my name is {name}"),
    Rule(re.compile(ASK, re.IGNORECASE), "{question}"),
    Rule(re.compile(REPEAT, re.IGNORECASE), "{last}"),
]


@dataclass
class Script:
    """How one speaker reacts: rules, hearing range (None: hears the robot anywhere), the reply
    delay, the operator's commands, a person's question."""

    speaker: str
    rules: list[Rule] = field(default_factory=list)
    use_defaults: bool = True
    hearing_range: float | None = None
    reply_delay: float = 1.0
    commands: list[str] = field(default_factory=list)
    question: tuple[str, str] | None = None  # (text, answer)
    # dialogue state
    used: dict[int, int] = field(default_factory=dict)
    last_said: str = ""
    awaiting_answer: bool = False
    next_command: int = 0
    answers: list[tuple[str, bool]] = field(default_factory=list)

    @staticmethod
    def parse(speaker: str, raw: Any, where: str) -> Script:
        if raw is None:
            raw = {}
        if not isinstance(raw, dict):
            raise ScriptError(f"{where}: expected a mapping")
        unknown = set(raw) - {"rules", "defaults", "hearing_range", "reply_delay", "commands", "question", "answer"}
        if unknown:
            raise ScriptError(f"{where}: unknown key(s) {sorted(unknown)}")
        rules_raw = raw.get("rules", []) or []
        if not isinstance(rules_raw, list):
            raise ScriptError(f"{where}.rules: expected a list")
        rules = [Rule.parse(r, f"{where}.rules[{i}]") for i, r in enumerate(rules_raw)]
        commands = raw.get("commands", []) or []
        if not isinstance(commands, list):
            raise ScriptError(f"{where}.commands: expected a list of sentences")
        hearing = raw.get("hearing_range", None if speaker == OPERATOR else PERSON_HEARING_RANGE)
        question = None
        if "question" in raw:
            question = (str(raw["question"]), str(raw.get("answer", "")))
        return Script(speaker, rules, bool(raw.get("defaults", True)),
                      None if hearing is None else float(hearing), float(raw.get("reply_delay", 1.0)),
                      [str(c) for c in commands], question)

    def all_rules(self) -> list[Rule]:
        defaults = DEFAULT_OPERATOR_RULES if self.speaker == OPERATOR else DEFAULT_PERSON_RULES
        return self.rules + (defaults if self.use_defaults else [])

    def react(self, robot_says: str, distance: float = 0.0) -> tuple[bool, str | None]:
        """(matched, reply) for what the robot said `distance` metres away; reply None means silent."""
        if self.awaiting_answer and self.question is not None:
            self.awaiting_answer = False
            right = answer_matches(robot_says, self.question[1])
            self.answers.append((robot_says, right))
            return True, "that is right, thank you" if right else "that is not the right answer"
        for i, rule in enumerate(self.all_rules()):
            m = rule.pattern.search(robot_says)
            if not m:
                continue
            if rule.times is not None and self.used.get(i, 0) >= rule.times:
                continue
            if rule.within is not None and distance > rule.within:
                continue
            self.used[i] = self.used.get(i, 0) + 1
            if rule.reply is None:
                return True, None
            values = {k: v for k, v in m.groupdict().items() if v is not None}
            if "{next_command}" in rule.reply:
                if self.next_command >= len(self.commands):
                    return True, None
                values["next_command"] = self.commands[self.next_command]
                self.next_command += 1
            if "{question}" in rule.reply:
                if self.question is None:
                    return True, None
                values["question"] = self.question[0]
                self.awaiting_answer = True
            values.setdefault("last", self.last_said)
            values.setdefault("name", self.speaker.replace("_", " "))
            try:
                text = rule.reply.format(**values)
            except (KeyError, IndexError):
                text = rule.reply
            if not text.strip():
                return True, None
            return True, text
        return False, None


def answer_matches(said: str, answer: str) -> bool:
    """Whether the robot's sentence gives the answer: most of the answer's words are in it."""
    words = [w for w in re.findall(r"[a-z0-9\-]+", answer.lower()) if len(w) > 2] or \
        re.findall(r"[a-z0-9\-]+", answer.lower())
    if not words:
        return True
    said_words = set(re.findall(r"[a-z0-9\-]+", said.lower()))
    hits = sum(1 for w in words if w in said_words)
    return hits >= max(1, (len(words) + 1) // 2)


@dataclass
class Utterance:
    """Something said in the scene, at a sim time."""

    t: float
    speaker: str
    text: str
    heard: bool = False
