"""The entity paths and timelines of a GPSR trace, in one place.

The recorder writes only these paths, the reader and `scripts/replay --check`
accept only these, and `ENTITY_PATHS.md` documents exactly these (a test keeps
the two in step). A path segment written ``{skill}`` stands for one segment
naming a skill (``navigate``, ``grasp`` ...).
"""

from __future__ import annotations

import re
from collections.abc import Iterable
from dataclasses import dataclass

#: Timeline of simulated time (a duration, seconds since the simulation started).
SIM_TIME = "sim_time"
#: Timeline numbering every recorded event 1, 2, 3 ... in the order it was recorded.
STEP = "step"

#: The component carrying each event as one JSON object (see ENTITY_PATHS.md).
EVENT_COMPONENT = "event"

RUN = "run"
COMMAND = "executor/command"
INTERPRETATION = "executor/interpretation"
MACHINE = "executor/machine"
STATE = "executor/state"
ACTION = "actions/{skill}"
ACTION_DURATION = "actions/{skill}/duration"
SPEECH_ROBOT = "speech/robot"
SPEECH_OPERATOR = "speech/operator"
WORLD_CHANGES = "world/changes"
MAP_ROOMS = "map/arena/rooms"
MAP_FURNITURE = "map/arena/furniture"
MAP_DOORS = "map/arena/doors"
MAP_OBJECTS = "map/arena/objects"
MAP_PEOPLE = "map/arena/people"
MAP_BELIEVED_OBJECTS = "map/beliefs/objects"
MAP_BELIEVED_PEOPLE = "map/beliefs/people"
ROBOT = "map/robot"
ROBOT_PATH = "map/robot/path"
CAMERA = "camera/image"


@dataclass(frozen=True)
class EntityPath:
    """One documented path: its pattern, what is logged there, and which event kinds it carries."""

    pattern: str
    archetypes: str
    kinds: tuple[str, ...]
    static: bool = False


#: Every path a trace may contain, in the order ENTITY_PATHS.md lists them.
ENTITY_PATHS: tuple[EntityPath, ...] = (
    EntityPath(RUN, "TextDocument", ("run",), static=True),
    EntityPath(COMMAND, "TextLog", ("command", "command_result")),
    EntityPath(INTERPRETATION, "TextLog", ("interpretation",)),
    EntityPath(MACHINE, "GraphNodes, GraphEdges", ("machine",)),
    EntityPath(STATE, "TextLog", ("transition",)),
    EntityPath(ACTION, "TextLog", ("action_goal", "action_feedback", "action_result")),
    EntityPath(ACTION_DURATION, "Scalars", ()),
    EntityPath(SPEECH_ROBOT, "TextLog", ("speech",)),
    EntityPath(SPEECH_OPERATOR, "TextLog", ("speech",)),
    EntityPath(WORLD_CHANGES, "TextLog", ("world_change",)),
    EntityPath(MAP_ROOMS, "LineStrips3D", (), static=True),
    EntityPath(MAP_FURNITURE, "Boxes3D", (), static=True),
    EntityPath(MAP_DOORS, "Points3D", (), static=True),
    EntityPath(MAP_OBJECTS, "Points3D", (), static=True),
    EntityPath(MAP_PEOPLE, "Points3D", (), static=True),
    EntityPath(MAP_BELIEVED_OBJECTS, "Points3D", ()),
    EntityPath(MAP_BELIEVED_PEOPLE, "Points3D", ()),
    EntityPath(ROBOT, "Arrows3D", ("pose",)),
    EntityPath(ROBOT_PATH, "LineStrips3D", ()),
    EntityPath(CAMERA, "Image", ("camera_frame",)),
)

_SEGMENT = r"[A-Za-z0-9_\-]+"


def _regex(pattern: str) -> re.Pattern[str]:
    return re.compile("^" + re.escape(pattern).replace(re.escape("{skill}"), _SEGMENT) + "$")


_REGEXES = tuple((p, _regex(p.pattern)) for p in ENTITY_PATHS)


def skill_path(pattern: str, skill: str) -> str:
    """The concrete path of a ``{skill}`` pattern for one skill name."""
    return pattern.replace("{skill}", skill)


def normalize(path: str) -> str:
    """An entity path as the reader gives it (``/executor/state``) in the form used here."""
    return path.strip("/")


def is_rerun_internal(path: str) -> bool:
    """Paths rerun itself writes (recording properties): always allowed."""
    return normalize(path).startswith("__")


def documented(path: str) -> EntityPath | None:
    """The documented entry a concrete path matches, or None."""
    path = normalize(path)
    for entry, regex in _REGEXES:
        if regex.match(path):
            return entry
    return None


def undocumented(paths: Iterable[str]) -> list[str]:
    """The paths among `paths` that are neither documented nor rerun's own, sorted."""
    return sorted(p for p in (normalize(x) for x in paths)
                  if not is_rerun_internal(p) and documented(p) is None)
