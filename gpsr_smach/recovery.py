"""Perception retries from other viewpoints, and the search of a room for an object.

A retry hook (`states.action_state.RetryHook`) runs before attempt 2, 3, ... of a
perception skill and moves the robot's view: for an object on a piece of furniture, turn
the head, step sideways, go to the other side of the furniture; for a person in a room,
turn around, step sideways one way, then the other. When the object is only believed to be
in a room, the retries first visit the room's other placements. The viewpoint states run
inside the perception state (`ActionState.run_helper`), so a preempt reaches them.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field

from states.action_state import ActionRecord, ActionState
from states.look import LookState
from states.navigate import NavigateState, NavTarget
from states.say import SayState
from states.skill_context import SkillContextProtocol
from world_model import geometry
from world_model.arena import Arena, Location, Pose2D
from world_model.reasons import Reason

LATERAL_STEP = 0.4     # metres sideways, for objects
HEAD_TURN = 0.35       # radians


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
    first, then its category's usual place."""
    if not zone:
        return []
    if zone in arena.locations:
        return [zone]
    if zone not in arena.rooms:
        return []
    here = [name for name, loc in arena.locations.items() if loc.room == zone and loc.is_placement]
    spec = arena.objects.get(obj or "")
    usual = arena.categories[spec.category].default_location if spec and spec.category in arena.categories else None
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
    """Retry hook of an object search: next placement of the room first, then head turn,
    lateral step (to the side the map leaves free), another side of the furniture (a free one
    from the map, facing it), the other lateral step."""

    def __init__(self, ctx: SkillContextProtocol, search: ObjectSearch, use_viewpoints: bool,
                 attend: Callable[[str], ActionState] | None = None) -> None:
        self.ctx, self.search, self.use_viewpoints = ctx, search, use_viewpoints
        self.owner: ActionState | None = None
        self.attend = attend
        self._changes = 0

    def __call__(self, attempt: int, record: ActionRecord) -> bool:
        owner = self.owner
        if owner is None:
            return True
        nxt = self.search.advance()
        if nxt is not None:  # a room search: go to the next placement
            owner.run_helper(NavigateState(self.ctx, NavTarget(place=nxt), label="NEXT_PLACEMENT"))
            if self.attend is not None:
                owner.run_helper(self.attend(nxt))
            return True
        if not self.use_viewpoints:
            return True
        place = self.search.current
        arena = self.ctx.world.arena
        loc = arena.locations.get(place or "")
        change = self._changes % 4
        self._changes += 1
        if loc is None or change == 0:
            owner.run_helper(LookState(self.ctx, pan=HEAD_TURN if self._changes % 2 else -HEAD_TURN,
                                       tilt=0.5, label="TURN_HEAD"))
            return True
        steps = lateral_steps(arena, loc)
        if change == 1:
            target = steps[0]
        elif change == 2:
            sides = other_sides(arena, loc)
            target = sides[0] if sides else steps[1]
        else:
            target = steps[1]
        owner.run_helper(NavigateState(self.ctx, NavTarget(pose=target, use_yaw=True), label="CHANGE_VIEWPOINT"))
        return True


class PersonViewpoints:
    """Retry hook of a people search: turn the head to one side, to the other (one look scans
    three head pans around where the head points), then walk further into the room and look
    ahead again; then the same from there."""

    HEAD_SIDES = (1.6, -1.6)

    def __init__(self, ctx: SkillContextProtocol, use_viewpoints: bool) -> None:
        self.ctx, self.use_viewpoints = ctx, use_viewpoints
        self.owner: ActionState | None = None
        self._changes = 0

    def __call__(self, attempt: int, record: ActionRecord) -> bool:
        owner = self.owner
        if owner is None or not self.use_viewpoints:
            return True
        change = self._changes % 3
        self._changes += 1
        if change < 2:
            owner.run_helper(LookState(self.ctx, pan=self.HEAD_SIDES[change], tilt=0.15, label="TURN_HEAD"))
            return True
        world = self.ctx.world
        pose, room = world.robot.pose, world.robot.room
        arena = world.arena
        if pose is not None and room in arena.rooms:
            outline = arena.rooms[room].outline
            cx = sum(p[0] for p in outline) / len(outline)
            cy = sum(p[1] for p in outline) / len(outline)
            target = Pose2D((pose.x + cx) / 2, (pose.y + cy) / 2, math.atan2(cy - pose.y, cx - pose.x))
            owner.run_helper(NavigateState(self.ctx, NavTarget(pose=target, use_yaw=True), label="CHANGE_VIEWPOINT"))
        owner.run_helper(LookState(self.ctx, pan=0.0, tilt=0.15, label="TURN_HEAD"))
        return True


class AskAgain:
    """Retry hook of a listen whose answer was not heard or not understood: say so and ask
    again, so that the person answers anew (listening again in silence would hear nothing)."""

    def __init__(self, ctx: SkillContextProtocol, question: str) -> None:
        self.ctx, self.question = ctx, question
        self.owner: ActionState | None = None

    def __call__(self, attempt: int, record: ActionRecord) -> bool:
        owner = self.owner
        if owner is None:
            return True
        sorry = "Sorry, I did not understand." if record.reason == Reason.NOT_UNDERSTOOD else "Sorry, I did not hear you."
        said = owner.run_helper(SayState(self.ctx, f"{sorry} {self.question}", label="ASK_AGAIN"))
        return said == "succeeded"
