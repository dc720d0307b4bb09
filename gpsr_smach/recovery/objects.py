"""Recovery of an object search, as states: turn the head, step sideways, go to the other
side of the furniture, step the other way; when the object is only believed to be in a
room, the retries first visit the room's other placements (and align with each).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

from states.action_state import ActionRecord, FromUserdata
from states.attempts import RecoveryStep
from states.attend import AttendState
from states.look import LookState
from states.navigate import NavigateState, NavTarget
from states.skill_context import SkillContextProtocol
from world_model import geometry
from world_model.arena import Arena, Location, Pose2D

LATERAL_STEP = 0.4     # metres sideways, for objects
HEAD_TURN = 0.35       # radians, for objects on furniture
OBJECT_TILT = 0.5      # radians down, at a furniture top
#: The userdata key of a task's object search (`ObjectSearch`).
SEARCH_KEY = "search"


@dataclass
class ObjectSearch:
    """Where an object is searched: the placements to try, in order, and the one now."""

    candidates: list[str] = field(default_factory=list)
    index: int = 0

    @property
    def current(self) -> str | None:
        return self.candidates[self.index] if self.index < len(self.candidates) else None

    def advance(self) -> str | None:
        if self.index + 1 < len(self.candidates):
            self.index += 1
            return self.current
        return None


def placements_to_search(arena: Arena, zone: str | None, obj: str | None, hint: str | None = None) -> list[str]:
    """The placements where an object believed at ``zone`` may be: the zone itself when it
    is a placement; a room's placements, the ``hint`` (where the robot believed it before)
    first, then its category's usual place. ``obj`` may be a category (any object of it is
    searched for): its usual place comes first."""
    if not zone:
        return []
    if zone in arena.locations:
        return [zone]
    if zone not in arena.rooms:
        return []
    here = [name for name, loc in arena.locations.items() if loc.room == zone and loc.is_placement]
    spec = arena.objects.get(obj or "")
    category = spec.category if spec is not None else obj
    usual = arena.categories[category].default_location if category in arena.categories else None
    for first in (usual, hint):
        if first in here:
            here.remove(first)
            here.insert(0, first)
    return here or [zone]


def _offset(pose: Pose2D, sideways: float) -> Pose2D:
    side = pose.yaw + math.pi / 2
    return Pose2D(pose.x + sideways * math.cos(side), pose.y + sideways * math.sin(side), pose.yaw)


def is_free_spot(arena: Arena, point: tuple[float, float], room: str | None = None,
                 clearance: float | None = None) -> bool:
    """Whether the map says the robot can stand at ``point``: inside a room (``room`` when
    given) away from its walls, and away from every piece of furniture."""
    clear = arena.robot_radius + 0.05 if clearance is None else clearance
    rooms = [arena.rooms[room]] if room in arena.rooms else list(arena.rooms.values())
    if not any(r.contains(point) and geometry.distance_to_outline(r.outline, point) >= clear for r in rooms):
        return False
    return all(geometry.distance_to_polygon(loc.footprint, point) >= clear for loc in arena.locations.values())


def lateral_steps(arena: Arena, loc: Location, step: float = LATERAL_STEP) -> list[Pose2D]:
    """The stand pose of ``loc`` moved sideways by ``step``, to the free side(s) first."""
    stand = loc.stand_pose
    both = [_offset(stand, step), _offset(stand, -step)]
    return sorted(both, key=lambda p: not is_free_spot(arena, p.point, loc.room))


def other_sides(arena: Arena, loc: Location) -> list[Pose2D]:
    """Free poses around the furniture facing its centre, as far from its edge as the stand
    pose is: the opposite side first, then its ends, then the corners. Empty when the map
    leaves no room around it."""
    stand = loc.stand_pose
    cx, cy = loc.center
    standoff = max(0.3, geometry.distance_to_polygon(loc.footprint, stand.point))
    hw, hd = loc.size[0] / 2, loc.size[1] / 2
    towards_stand = math.atan2(stand.y - cy, stand.x - cx)
    out = []
    for turn in (math.pi, math.pi / 2, -math.pi / 2, 3 * math.pi / 4, -3 * math.pi / 4, math.pi / 4, -math.pi / 4):
        a = towards_stand + turn
        local = a - loc.yaw  # the ray in the furniture's own frame
        c, s = abs(math.cos(local)), abs(math.sin(local))
        edge = min(hw / c if c > 1e-9 else math.inf, hd / s if s > 1e-9 else math.inf)
        r = edge + standoff
        point = (cx + r * math.cos(a), cy + r * math.sin(a))
        if is_free_spot(arena, point, loc.room):
            out.append(Pose2D(point[0], point[1], math.atan2(cy - point[1], cx - point[0])))
    return out


class ObjectViewpoints:
    """Recovery of an object search: the room's next placement first (then align with it),
    else head turn, lateral step (to the side the map leaves free), another side of the
    furniture (a free one from the map, facing it), the other lateral step."""

    keys = (SEARCH_KEY,)

    def __init__(self, ctx: SkillContextProtocol, use_viewpoints: bool) -> None:
        self.ctx, self.use_viewpoints = ctx, use_viewpoints
        self._changes = 0
        self._pan = HEAD_TURN
        self._target: Pose2D | None = None
        self._place = ""

    def steps(self) -> list[RecoveryStep]:
        ctx = self.ctx
        def go() -> NavTarget:
            assert self._target is not None
            return NavTarget(pose=self._target, use_yaw=True)
        return [
            RecoveryStep("NEXT_PLACEMENT", NavigateState(ctx, lambda: NavTarget(place=self._place),
                                                         label="NEXT_PLACEMENT"), then="ATTEND_NEXT"),
            RecoveryStep("ATTEND_NEXT", AttendState(ctx, lambda: self._place, label="ATTEND_NEXT")),
            RecoveryStep("TURN_HEAD", LookState(ctx, pan=lambda: self._pan, tilt=OBJECT_TILT, label="TURN_HEAD")),
            RecoveryStep("STEP_ASIDE", NavigateState(ctx, go, label="STEP_ASIDE")),
            RecoveryStep("OTHER_SIDE", NavigateState(ctx, go, label="OTHER_SIDE")),
            RecoveryStep("STEP_OTHER_WAY", NavigateState(ctx, go, label="STEP_OTHER_WAY")),
        ]

    def reset(self) -> None:
        self._changes = 0

    def choose(self, attempt: int, record: ActionRecord, ud: Any) -> str | None:
        search: ObjectSearch = ud[SEARCH_KEY]
        nxt = search.advance()
        if nxt is not None:  # a room search: go to the next placement
            self._place = nxt
            return "NEXT_PLACEMENT"
        if not self.use_viewpoints:
            return None
        arena = self.ctx.world.arena
        loc = arena.locations.get(search.current or "")
        change = self._changes % 4
        self._changes += 1
        if loc is None or change == 0:
            self._pan = HEAD_TURN if self._changes % 2 else -HEAD_TURN
            return "TURN_HEAD"
        steps = lateral_steps(arena, loc)
        if change == 1:
            self._target = steps[0]
            return "STEP_ASIDE"
        if change == 2:
            sides = other_sides(arena, loc)
            self._target = sides[0] if sides else steps[1]
            return "OTHER_SIDE"
        self._target = steps[1]
        return "STEP_OTHER_WAY"


def search_of(read: Any) -> FromUserdata[Any]:
    """A goal field computed from the task's `ObjectSearch`: ``read(search)``."""
    return FromUserdata((SEARCH_KEY,), lambda ud: read(ud[SEARCH_KEY]))
