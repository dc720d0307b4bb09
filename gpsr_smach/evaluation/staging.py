"""The simulator's Stage request for a command, from the command's ground truth.

Before every command the world goes back to the arena's start and the objects
and people the command names are put where the command says they are (the
generator's staging facts), so a failure is the robot's, not a missing coke's.

What the generator's facts leave open (who plays an unnamed or described person, with which
looks; which object stands for "a drink"; what a count finds) is settled by
`presumed.presume`, from the truth task list. Two more things are settled here:

- an object whose placement is full at the start gets room: the other objects
  standing there (and not named by the command) are taken out of the scene
  (``clear``), which the worker asks for only after a "no room" answer;
- what the command left unsaid and the robot asks about (Category III "guide him to
  the room": which room) the operator answers as the referee would, with the room
  meant (an operator rule of the command's ``answers``).
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass
from typing import Any

import yaml

from sim_bridge.person_staging import format_item

from .jobs import CommandJob
from .presumed import Presumed, presume

ROBOT_PLACE = "waiting_pose"


@dataclass(frozen=True)
class StagingRequest:
    """The fields of ``gpsr_interfaces/srv/Stage`` the evaluation sets."""

    reset: bool
    objects: tuple[str, ...]
    people: tuple[str, ...]
    #: Where the robot takes the command: the arena's "robot waiting pose", where the operator
    #: stands (the reset start is outside the closed entrance door).
    robot_place: str = ROBOT_PLACE
    #: What could not be staged before asking the simulator (e.g. an object "in" a room
    #: without any placement).
    problems: tuple[str, ...] = ()
    #: The operator's script for this command (scenario ``scripts:`` YAML), "" to keep.
    scripts_yaml: str = ""


def placement_in(obj: str, place: str, arena: Any) -> str | None:
    """Where an object said to be at ``place`` stands: the placement itself, or, for a room,
    the object's category placement if it is in that room, else the room's first manipulable
    placement by name; None for a room without placements."""
    rooms = getattr(arena, "rooms", {}) or {}
    if place not in rooms:
        return place
    locations = getattr(arena, "locations", {}) or {}
    in_room = sorted(n for n, loc in locations.items()
                     if loc.room == place and getattr(loc, "manipulable", True))
    spec = (getattr(arena, "objects", {}) or {}).get(obj)
    category = getattr(spec, "category", None)
    for name in in_room:
        if category is not None and getattr(locations[name], "category", None) == category:
            return name
    return in_room[0] if in_room else None


def staging_for(job: CommandJob, arena: Any = None, clear: Iterable[str] = (),
                presumed: Presumed | None = None) -> StagingRequest:
    """Reset, ``object=absent`` for ``clear``, ``object=placement`` and
    ``name=place[;key=value...]`` entries (`presumed`: the world the truth presumes, worked
    out from ``job`` and ``arena`` when not given).

    Without an arena, the people are passed on as the generator wrote them.
    """
    if arena is None:
        people = tuple(f"{name}={place}" for name, place in sorted(job.people.items()))
        wanted = dict(job.objects)
    else:
        presumed = presumed or presume(job, arena)
        people = tuple(format_item(name, staged) for name, staged in sorted(presumed.people.items()))
        wanted = presumed.objects
    cleared = tuple(f"{obj}=absent" for obj in sorted(set(clear)) if obj not in wanted)
    objects: list[str] = []
    problems: list[str] = []
    for obj, place in sorted(wanted.items()):
        where = placement_in(obj, place, arena) if arena is not None else place
        if where is None:
            problems.append(f"objects.{obj}: no placement in room {place!r}, left where it was")
            continue
        objects.append(f"{obj}={where}")
    return StagingRequest(
        reset=True,
        objects=cleared + tuple(objects),
        people=people,
        problems=tuple(problems),
        scripts_yaml=answer_script(job.answers, arena),
    )


def answer_script(answers: dict[str, str], arena: Any = None) -> str:
    """The operator's rules that answer "which room do you mean?" with the room meant (one
    rule per word left unsaid), as scenario ``scripts:`` YAML; "" when there is nothing to
    answer. The arena's defaults stay after these rules."""
    if not answers:
        return ""
    display = getattr(arena, "display", None)
    rules = [{"when_robot_says": f"which {word}", "reply": f"the {display(meant) if display else meant}"}
             for word, meant in sorted(answers.items())]
    return yaml.safe_dump({"operator": {"rules": rules}}, sort_keys=False)


def crowding_objects(job: CommandJob, entities: Iterable[Any], arena: Any = None,
                     presumed: Presumed | None = None) -> list[str]:
    """Objects (from ground-truth entities) standing on a placement the command stages onto
    (`presumed`'s objects when given, else the generator's)."""
    wanted = presumed.objects if presumed is not None else job.objects
    targets = {placement_in(obj, place, arena) if arena is not None else place
               for obj, place in wanted.items()}
    return sorted(e.name for e in entities
                  if getattr(e, "kind", "") == "object" and getattr(e, "location", "") in targets
                  and e.name not in wanted)
