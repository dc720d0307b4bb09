"""What the demo's operator says, and the world each sentence needs.

The session comes from a file per arena (`demo_session.yaml` for leipzig_2016, or
``--session FILE``); for any other arena it is made from that arena's own vocabulary
(`session_for_arena`), so an arena written anywhere works.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

DEMO_SESSION = Path(__file__).with_name("demo_session.yaml")
#: The session file of each arena that has one; other arenas get `session_for_arena`.
DEMO_SESSIONS = {"leipzig_2016": DEMO_SESSION}


@dataclass
class Step:
    """One thing the operator says, and the world it needs."""

    say: str
    title: str = ""
    objects: dict[str, str] = field(default_factory=dict)
    #: name -> a place, or a mapping with its looks ({at, posture, gesture, clothes, known, ...}:
    #: `sim_bridge.person_staging`)
    people: dict[str, Any] = field(default_factory=dict)
    rules: list[dict[str, Any]] = field(default_factory=list)
    #: After staging, the robot forgets what it learnt (the world was staged anew); False when
    #: the staging is the world changing behind its back for it to find out (a belief check).
    forget: bool = True

    @property
    def stages(self) -> bool:
        return bool(self.objects or self.people)

    def people_items(self) -> list[str]:
        """The Stage service's people strings (``name=place[;key=value...]``)."""
        from sim_bridge.person_staging import format_item, parse_person

        return [format_item(name, parse_person(value, f"people.{name}")) for name, value in self.people.items()]


def load_steps(path: Path = DEMO_SESSION) -> list[Step]:
    raw = yaml.safe_load(path.read_text(encoding="utf-8"))
    if not isinstance(raw, dict) or not isinstance(raw.get("steps"), list):
        raise ValueError(f"{path}: a demo session needs a list of steps")
    steps = []
    for s in raw["steps"]:
        staging = s.get("staging") or {}
        steps.append(Step(str(s["say"]), str(s.get("title", "")), dict(staging.get("objects") or {}),
                          dict(staging.get("people") or {}), list(s.get("rules") or []),
                          bool(s.get("forget", True))))
    return steps


def _words(name: str) -> str:
    return name.replace("_", " ")


def session_for_arena(arena: Any) -> list[Step]:
    """A demo session made from an arena's own vocabulary: a question to a person, a fetch and
    delivery with the plan explained, a question about the world, a belief check after the
    object was moved behind the robot's back, a "bring it to me", and the end. Only sentences
    the interpreters understand are kept."""
    from interpretation.interpreter import Interpreter
    from interpretation.requests import RequestInterpreter

    people = [p for p in arena.people.values() if p.present and p.arrives_at is None and not p.route]
    placed = [o for o in arena.objects.values() if o.start and o.start in arena.locations
              and arena.locations[o.start].manipulable]
    steps: list[Step] = []
    if people:
        person = people[0]
        room = person.room
        steps.append(Step(f"find a person in the {_words(room)} and say your name", "a question to a person",
                          people={person.name: room}))
    if people and placed:
        person, obj = people[0], placed[0]
        assert obj.start is not None
        place, room = obj.start, people[0].room
        steps += [
            Step(f"get the {_words(obj.name)} from the {_words(place)} and deliver it to {_words(person.name)} "
                 f"in the {_words(room)}", "fetch and deliver, with the plan explained first",
                 objects={obj.name: place}, people={person.name: room},
                 rules=[{"when_robot_says": "you want me to", "reply": "explain the plan", "times": 1}]),
            Step(f"where is the {_words(obj.name)}", "a question about the world"),
            Step(f"is the {_words(obj.name)} with {_words(person.name)}",
                 f"a belief check (the {_words(obj.name)} was taken from {_words(person.name)} "
                 "behind the robot's back)", objects={obj.name: place}, forget=False),
        ]
    others = [o for o in placed[1:] if o.start != placed[0].start] or placed[1:]
    if others:
        obj = others[0]
        assert obj.start is not None
        steps.append(Step(f"grasp the {_words(obj.name)} from the {_words(obj.start)} and take it to me",
                          "bring it to me", objects={obj.name: obj.start}))
    commands, requests = Interpreter(arena), RequestInterpreter(arena)
    kept = []
    for step in steps:
        request = requests.interpret(step.say)
        if (request is not None and request.ok) or commands.interpret(step.say).ok:
            kept.append(step)
    return kept + [Step("that is all", "the end")]


def steps_for(arena: Any, session: str | None = None, command: str | None = None,
              shipped: bool = True) -> list[Step]:
    """The demo's steps: one command, a session file, the session of a shipped arena, or one
    made from the arena (any other arena file, even one that keeps a shipped arena's name)."""
    if command:
        return [command_step(arena, command), Step("that is all")]
    if session:
        return load_steps(Path(session))
    path = DEMO_SESSIONS.get(arena.name) if shipped else None
    return load_steps(path) if path is not None else session_for_arena(arena)


def command_step(arena: Any, command: str) -> Step:
    """One command, with the world staged as it presumes (the object on the placement it
    names, the person in the room it names); unstaged when it is not understood."""
    from interpretation.generate.truth import staging_of
    from interpretation.interpreter import Interpreter
    from interpretation.results import InterpretationResult

    result = Interpreter(arena).interpret(command)
    if not isinstance(result, InterpretationResult):
        return Step(command, "your command")
    staging = staging_of(result.tasks, arena)
    people = {k: v for k, v in staging.people.items() if k in arena.people}
    return Step(command, "your command", dict(staging.objects), people)
