"""Recovery of a people search, as states: the views chosen from the searched place's
geometry so that every spot where a person plausibly stands there (`world_model.standing`)
is seen, face visible (`world_model.camera`), within the call's budget of attempts.

The first attempt looks from where the robot stands (the place's stand pose, head ahead);
the recovery views come after it in this order: head turns there (`TURN_HEAD_LEFT`,
`TURN_HEAD_RIGHT`), then other free poses around the piece or in the room (`GO_TO_VIEW`,
then `LOOK_AT_VIEW` points the head). Which of them, and which poses, is a greedy cover of
the spots: the plan that sees the most spots, with the fewest drives, head turns first;
attempts the cover does not need look again from the views that see the most spots.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from itertools import islice
from typing import Any

from gpsr_smach.recovery.objects import is_free_spot
from states.action_state import ActionRecord
from states.attempts import RecoveryStep
from states.look import LookState
from states.navigate import NavigateState, NavTarget
from states.skill_context import SkillContextProtocol
from world_model import camera, standing
from world_model.arena import Arena, Pose2D
from world_model.memo import per_arena
from world_model.skills import DEFAULT_ATTEMPTS

#: Head pans of the head turns (radians, left then right).
PERSON_HEAD_SIDES = camera.HEAD_TURNS
PERSON_TILT = camera.PEOPLE_TILT
TURN_HEAD_LEFT, TURN_HEAD_RIGHT = "TURN_HEAD_LEFT", "TURN_HEAD_RIGHT"
GO_TO_VIEW, LOOK_AT_VIEW, LOOK_AHEAD = "GO_TO_VIEW", "LOOK_AT_VIEW", "LOOK_AHEAD"
#: Where the robot may look from: a few poses in front of each spot, facing it; at a piece,
#: rings this far (m) from its edge, poses about `VIEW_STEP` apart, facing the piece; in a
#: room, a grid of `ROOM_VIEW_STEP` over its floor, each pose facing `ROOM_VIEW_HEADINGS` ways.
WATCH_POSES_PER_SPOT = 3
VIEW_RINGS = (0.8, 1.4, 2.1, 2.8)
VIEW_STEP = 0.6
ROOM_VIEW_STEP = 0.8
ROOM_VIEW_HEADINGS = 8
#: The robot counts as at the searched place within this of its stand pose.
AT_PLACE = 0.5


@dataclass(frozen=True)
class Watched:
    """A spot a person plausibly stands at (heading: where they face), and their face height."""

    pose: Pose2D
    face_height: float = camera.FACE_HEIGHT["standing"]


@dataclass(frozen=True)
class ViewStep:
    """One recovery view before an attempt: the step that gets there (a head turn, or a drive
    and a look) and the view the next look has."""

    label: str
    view: camera.View


def watched_spots(arena: Arena, place: str) -> tuple[Watched, ...]:
    """The spots a search at ``place`` must see: where a person plausibly stands there (at a
    piece with none, anywhere in its room); in a room also the arena's people's own spots
    there (a person named in their own room is staged there) and the spots at its beacons
    (where people are met: "find Mason in the corridor" when he is at the cabinet)."""
    name = arena.resolve(place) or place
    spots = standing.spots_at(arena, name)
    room = name if name in arena.rooms else arena.locations[name].room if name in arena.locations else ""
    if not spots and room:
        spots = standing.spots_at(arena, room)
    out = [Watched(p) for p in spots]
    if name in arena.rooms:
        out += [Watched(p.pose, camera.FACE_HEIGHT.get(p.posture, camera.FACE_HEIGHT["standing"]))
                for p in arena.people.values() if p.room == name]
        out += [Watched(p) for beacon in room_beacons(arena, name) for p in standing.spots_at(arena, beacon)]
    return tuple(out)


def room_beacons(arena: Arena, room: str) -> list[str]:
    """The beacons of a room, by name."""
    return sorted(n for n, loc in arena.beacons.items() if loc.room == room)


def search_budget(arena: Arena, place: str, budget: int = DEFAULT_ATTEMPTS) -> int:
    """The attempts of a people search at ``place``: ``budget``, and in a room one more per
    beacon of the room (its spots are searched too, as a room's object search visits each
    placement)."""
    name = arena.resolve(place) or place
    return budget + (len(room_beacons(arena, name)) if name in arena.rooms else 0)


def _covers(arena: Arena, view: camera.View, spots: tuple[Watched, ...]) -> int:
    """The spots (a bit each) a people search from ``view`` sees the face of."""
    mask = 0
    for i, spot in enumerate(spots):
        if camera.scan_sees_face(arena, view, spot.pose, spot.face_height):
            mask |= 1 << i
    return mask


def _view_poses(arena: Arena, name: str, spots: tuple[Watched, ...]) -> list[Pose2D]:
    """Free poses the robot can drive to and look from: a few in front of each spot, facing
    it (`standing.watch_poses`); round a piece facing it, or over a room's floor facing every
    way."""
    room_name = arena.locations[name].room if name in arena.locations else name
    room = arena.rooms[room_name]
    poses = [p for spot in spots for p in islice(standing.watch_poses(arena, room_name, spot.pose, spot.face_height),
                                                 WATCH_POSES_PER_SPOT)]
    if name in arena.locations:
        loc = arena.locations[name]
        points = [p for d in VIEW_RINGS for p, _ in standing.around(loc, d, VIEW_STEP)]
        poses += [Pose2D(x, y, math.atan2(loc.center[1] - y, loc.center[0] - x)) for x, y in points]
    else:
        xs, ys = [p[0] for p in room.outline], [p[1] for p in room.outline]
        nx, ny = int((max(xs) - min(xs)) / ROOM_VIEW_STEP), int((max(ys) - min(ys)) / ROOM_VIEW_STEP)
        points = [(min(xs) + (i + 0.5) * ROOM_VIEW_STEP, min(ys) + (j + 0.5) * ROOM_VIEW_STEP)
                  for i in range(nx) for j in range(ny)]
        poses += [Pose2D(x, y, 2 * math.pi * k / ROOM_VIEW_HEADINGS - math.pi)
                  for x, y in points for k in range(ROOM_VIEW_HEADINGS)]
    poses.append(room.stand_pose)
    return [p for p in poses if is_free_spot(arena, p.point, room_name) and standing.robot_can_reach(arena, p.point)]


@dataclass(frozen=True)
class _Views:
    """The spots of a place and every pose to look from with the spots it sees."""

    spots: tuple[Watched, ...]
    walks: tuple[tuple[camera.View, int], ...]


def _views(arena: Arena, name: str) -> _Views:
    def build() -> _Views:
        spots = watched_spots(arena, name)
        walks = [(camera.View(p), _covers(arena, camera.View(p), spots)) for p in _view_poses(arena, name, spots)]
        return _Views(spots, tuple((v, m) for v, m in walks if m))
    return per_arena(arena, ("people.views", name), build)


def search_start(arena: Arena, place: str, robot: Pose2D | None) -> Pose2D | None:
    """Where the first look of a search at ``place`` is from: where the robot is when it is
    at the place (in the room, or at the piece's stand pose), else the place's stand pose."""
    name = arena.resolve(place) or place
    if name in arena.locations:
        stand = arena.locations[name].stand_pose
        return robot if robot is not None and robot.distance_to(stand) <= AT_PLACE else stand
    if name in arena.rooms:
        room = arena.rooms[name]
        return robot if robot is not None and room.contains(robot.point) else room.stand_pose
    return robot


def plan_views(arena: Arena, place: str, start: Pose2D, budget: int = DEFAULT_ATTEMPTS) -> list[ViewStep]:
    """The views of the attempts after the first (``budget - 1`` of them) of a search at
    ``place`` whose first look is from ``start`` (head ahead): every plausible spot seen if
    the budget allows, the fewest drives, head turns first, nearer poses first; attempts
    left over look again from the views that see the most spots."""
    slots = max(0, budget - 1)
    name = arena.resolve(place) or place
    if slots == 0 or (name not in arena.locations and name not in arena.rooms):
        return []
    views = _views(arena, name)
    everyone = (1 << len(views.spots)) - 1
    first = _covers(arena, camera.View(start), views.spots)
    heads = [ViewStep(label, camera.View(start, pan))
             for label, pan in zip((TURN_HEAD_LEFT, TURN_HEAD_RIGHT), PERSON_HEAD_SIDES, strict=True)]
    head_cover = {h.label: _covers(arena, h.view, views.spots) for h in heads}
    best: tuple[tuple[int, int, int], list[ViewStep]] | None = None
    for head_turns in ([], [heads[0]], [heads[1]], heads):
        if len(head_turns) > slots:
            continue
        missing = everyone & ~first
        for h in head_turns:
            missing &= ~head_cover[h.label]
        drives = _cover_walks(views.walks, missing, start, slots - len(head_turns))
        for w in drives:
            missing &= ~_mask_of(views.walks, w.view)
        score = (-bin(missing).count("1"), -len(drives), -len(head_turns))
        if best is None or score > best[0]:
            best = (score, [*head_turns, *drives])
    assert best is not None
    chosen = best[1]
    # attempts the cover leaves over: the head turns not taken yet (before any drive), then
    # again from the poses that see the most spots
    spare = slots - len(chosen)
    extra_turns = [h for h in heads if h not in chosen][:spare]
    turns = [h for h in heads if h in chosen or h in extra_turns]
    walks = [s for s in chosen if s.label == GO_TO_VIEW]
    taken = {w.view for w in walks}
    ranked = sorted((v for v in views.walks if v[0] not in taken),
                    key=lambda v: (-bin(v[1]).count("1"), v[0].pose.distance_to(start)))
    more = [ViewStep(GO_TO_VIEW, v) for v, _ in ranked[:slots - len(turns) - len(walks)]]
    return turns + walks + more


def _mask_of(walks: tuple[tuple[camera.View, int], ...], view: camera.View) -> int:
    return next(m for v, m in walks if v == view)


#: Steps the exact cover may take before the greedy cover is used instead (each step looks
#: at every view once).
COVER_SEARCH_STEPS = 400


def _cover_walks(walks: tuple[tuple[camera.View, int], ...], missing: int, start: Pose2D,
                 slots: int) -> list[ViewStep]:
    """Up to ``slots`` drives that see as many of the ``missing`` spots as can be: the fewest
    drives that see them all (`_exact_cover`), driven nearest first; when no such drives fit
    in the budget, the greedy cover."""
    budget = [COVER_SEARCH_STEPS]
    for k in range(1, slots + 1):
        found = _exact_cover(walks, missing, k, budget)
        if found is not None:
            out: list[ViewStep] = []
            todo, here = list(found), start
            while todo:
                nxt = min(todo, key=lambda i: (walks[i][0].pose.distance_to(here), i))
                todo.remove(nxt)
                out.append(ViewStep(GO_TO_VIEW, walks[nxt][0]))
                here = walks[nxt][0].pose
            return out
    return _greedy_walks(walks, missing, start, slots)


def _exact_cover(walks: tuple[tuple[camera.View, int], ...], missing: int, slots: int,
                 budget: list[int]) -> list[int] | None:
    """Indexes of at most ``slots`` views that together see every ``missing`` spot, or None
    (also when the search used up its ``budget`` of steps). Branches on the spot the fewest
    views see (every cover holds one of those), so the search stays small."""
    if not missing:
        return []
    if slots == 0 or budget[0] <= 0:
        return None
    budget[0] -= 1
    rarest: list[int] | None = None
    rest = missing
    while rest:
        low = rest & -rest
        rest ^= low
        seeing = [i for i, (_view, mask) in enumerate(walks) if mask & low]
        if not seeing:
            return None  # nobody sees that spot from anywhere
        if rarest is None or len(seeing) < len(rarest):
            rarest = seeing
    assert rarest is not None
    for i in sorted(rarest, key=lambda i: -bin(walks[i][1] & missing).count("1")):
        more = _exact_cover(walks, missing & ~walks[i][1], slots - 1, budget)
        if more is not None:
            return [i, *more]
    return None


def _greedy_walks(walks: tuple[tuple[camera.View, int], ...], missing: int, start: Pose2D,
                  slots: int) -> list[ViewStep]:
    """Up to ``slots`` drives, each to the pose that sees the most spots still missing
    (the nearest to the robot's last pose among equals), while one sees any."""
    out: list[ViewStep] = []
    here = start
    for _ in range(slots):
        best: tuple[int, float, int] | None = None
        for i, (view, mask) in enumerate(walks):
            gain = bin(mask & missing).count("1")
            if gain == 0:
                continue
            key = (-gain, view.pose.distance_to(here), i)
            if best is None or key < best:
                best = key
        if best is None:
            break
        view, mask = walks[best[2]]
        out.append(ViewStep(GO_TO_VIEW, view))
        missing &= ~mask
        here = view.pose
    return out


def look_round_drives(arena: Arena, place: str, start: Pose2D, slots: int) -> list[ViewStep]:
    """Up to ``slots`` drives (`GO_TO_VIEW` steps) after a look round from ``start`` (ahead and
    after each head turn, as a count looks): the fewest that see the spots of ``place`` the
    look round missed; when it missed none, the one other pose that sees the most spots, so
    a second view can still show someone another person stood in front of."""
    name = arena.resolve(place) or place
    if slots <= 0 or (name not in arena.locations and name not in arena.rooms):
        return []
    views = _views(arena, name)
    seen = 0
    for pan in (0.0, *PERSON_HEAD_SIDES):
        seen |= _covers(arena, camera.View(start, pan), views.spots)
    missing = ((1 << len(views.spots)) - 1) & ~seen
    drives = _cover_walks(views.walks, missing, start, slots) if missing else []
    if drives:
        return drives
    away = [(v, m) for v, m in views.walks if v.pose.distance_to(start) > 2 * AT_PLACE]
    best = min(away, key=lambda w: (-bin(w[1]).count("1"), w[0].pose.distance_to(start)), default=None)
    return [ViewStep(GO_TO_VIEW, best[0])] if best is not None else []


def search_looks(arena: Arena, place: str, start: Pose2D, budget: int = DEFAULT_ATTEMPTS) -> list[camera.View]:
    """Every look of a search at ``place``: the first from ``start`` (head ahead), then one
    from each view of `plan_views`."""
    return [camera.View(start)] + [step.view for step in plan_views(arena, place, start, budget)]


def unseen_spots(arena: Arena, place: str, start: Pose2D, budget: int = DEFAULT_ATTEMPTS) -> list[Watched]:
    """The spots of ``place`` (`watched_spots`) whose face none of the search's looks shows:
    what the views could not cover within the budget."""
    name = arena.resolve(place) or place
    if name not in arena.locations and name not in arena.rooms:
        return []
    spots = _views(arena, name).spots
    seen = 0
    for view in search_looks(arena, name, start, budget):
        seen |= _covers(arena, view, spots)
    return [s for i, s in enumerate(spots) if not seen >> i & 1]


class PersonViewpoints:
    """Recovery of a people search at a place: the views of `plan_views`, one before each
    retry; without a known robot pose, a look ahead. ``place`` is the room or piece searched
    ("" or a callable: the robot's room when the search runs)."""

    keys: tuple[str, ...] = ()

    def __init__(self, ctx: SkillContextProtocol, use_viewpoints: bool, place: str | Callable[[], str] = "",
                 budget: int = DEFAULT_ATTEMPTS) -> None:
        self.ctx, self.use_viewpoints = ctx, use_viewpoints
        self.place, self.budget = place, budget
        self._plan: list[ViewStep] | None = None
        self._changes = 0
        self._view: camera.View | None = None

    def steps(self) -> list[RecoveryStep]:
        ctx = self.ctx

        def go() -> NavTarget:
            assert self._view is not None
            return NavTarget(pose=self._view.pose, use_yaw=True, description="a viewpoint")

        def pan() -> float:
            return self._view.pan if self._view is not None else 0.0
        left, right = PERSON_HEAD_SIDES
        return [
            RecoveryStep(TURN_HEAD_LEFT, LookState(ctx, pan=left, tilt=PERSON_TILT, label=TURN_HEAD_LEFT)),
            RecoveryStep(TURN_HEAD_RIGHT, LookState(ctx, pan=right, tilt=PERSON_TILT, label=TURN_HEAD_RIGHT)),
            RecoveryStep(GO_TO_VIEW, NavigateState(ctx, go, label=GO_TO_VIEW), then=LOOK_AT_VIEW),
            RecoveryStep(LOOK_AT_VIEW, LookState(ctx, pan=pan, tilt=PERSON_TILT, label=LOOK_AT_VIEW)),
            RecoveryStep(LOOK_AHEAD, LookState(ctx, pan=0.0, tilt=PERSON_TILT, label=LOOK_AHEAD)),
        ]

    def reset(self) -> None:
        self._plan, self._changes = None, 0

    def _searched(self) -> str:
        place = self.place() if callable(self.place) else self.place
        arena = self.ctx.world.arena
        name = arena.resolve(place) if place else None
        if name in arena.rooms or name in arena.locations:
            return str(name)
        return str(self.ctx.world.robot.room or "")

    def choose(self, attempt: int, record: ActionRecord, ud: Any) -> str | None:
        if not self.use_viewpoints:
            return None
        world = self.ctx.world
        arena = world.arena
        if self._plan is None:
            place = self._searched()
            start = search_start(arena, place, world.robot.pose) if place else None
            self._plan = plan_views(arena, place, start, self.budget) if start is not None else []
        if not self._plan:
            return LOOK_AHEAD
        step = self._plan[self._changes % len(self._plan)]
        self._changes += 1
        self._view = step.view
        return step.label

