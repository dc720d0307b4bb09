"""Counting skills: the objects on a placement, the people in view of where the robot stands.

Both look from several head directions and count what the views show once: an object or a
person seen in two views (the same position, within `OBJECT_MERGE` or `PERSON_MERGE`) is
one. A count of 0 is a success: the robot looked and saw none.
"""

from __future__ import annotations

import math
from dataclasses import replace
from typing import Any

from sim_bridge import perception
from sim_bridge.simulation import Simulation as Sim
from sim_bridge.simulation import SkillContext, SkillResult
from sim_bridge.skills import people_sight as sight
from sim_bridge.skills.navigation import _reason_of
from sim_bridge.skills.sensing import _object_detection, _point_head
from world_model.camera import HEAD_TURNS, PEOPLE_TILT, scan_pans
from world_model.reasons import Reason

#: Two objects seen closer than this (m, map frame) are one object seen twice.
OBJECT_MERGE = 0.05
#: Two people judged closer than this (m, on the floor) are one person seen twice.
PERSON_MERGE = 0.4
#: A placement's top longer than this (m) is looked at in several views along it, one per
#: this much of its length.
VIEW_SPAN = 0.8


def _top_points(sim: Sim, placement: str) -> list[tuple[float, float, float]]:
    """Points along the placement's top the head looks at: its centre, or points spread
    along its long side for a long top."""
    loc = sim.arena.locations[placement]
    sx, sy = loc.size
    length, along = (sx, loc.yaw) if sx >= sy else (sy, loc.yaw + math.pi / 2)
    n = max(1, math.ceil(length / VIEW_SPAN))
    cx, cy = loc.center
    out = []
    for i in range(n):
        t = (i + 0.5) / n - 0.5 if n > 1 else 0.0
        out.append((cx + t * length * math.cos(along), cy + t * length * math.sin(along), loc.height))
    return out


def count_objects(sim: Sim, ctx: SkillContext, placement: str = "", category: str = "",
                  timeout: float = 0.0) -> SkillResult:
    """Look along the placement's top and count the objects (of the category) on it."""
    if not placement.strip():
        return SkillResult.fail(Reason.INVALID_GOAL, "no placement to count on", count=0, detections=[])
    loc = sim.arena.resolve(placement)
    if loc is None or loc not in sim.arena.locations:
        return SkillResult.fail(Reason.NOT_FOUND, f"I know no placement called {placement!r}", count=0,
                                detections=[])
    cat = sim.arena.resolve(category) if category else ""
    if category and cat not in sim.arena.categories:
        return SkillResult.fail(Reason.NOT_FOUND, f"I do not know a category called {category!r}", count=0,
                                detections=[])
    with sim.lock:
        missed = sim.faults.attempt_fails("object_recognition")
    counted: list[dict[str, Any]] = []
    positions: list[tuple[float, float, float]] = []
    frames = 0
    for point in _top_points(sim, loc):
        with sim.lock:
            pan, tilt = sim.robot.look_angles(point)
        status = _point_head(sim, ctx, pan, tilt)
        if status != "done":
            reason, text = _reason_of(status)
            return SkillResult.fail(reason, f"pointing the head {text}", count=len(counted), detections=counted)
        frame = sim.render()
        frames += 1
        ctx.feedback({"frames_rendered": frames})
        with sim.lock:
            for seen in perception.analyse(frame, sim.scene, sim.now):
                if seen.kind != "object" or sim.scene.location_of(seen.name) != loc:
                    continue
                if cat and sim.arena.objects[seen.name].category != cat:
                    continue
                if missed or any(math.dist(seen.position, p) < OBJECT_MERGE for p in positions):
                    continue
                positions.append(seen.position)
                counted.append(_object_detection(sim, seen))
    what = f"{sim.arena.display(cat)}" if cat else "objects"
    on = sim.arena.display(loc)
    return SkillResult.ok(f"I count {len(counted)} {what} on the {on}", count=len(counted), detections=counted)


def count_people(sim: Sim, ctx: SkillContext, room: str = "", gesture: str = "", posture: str = "",
                 colour: str = "", garment: str = "", timeout: float = 0.0) -> SkillResult:
    """Look round from where the robot stands (the people scan ahead and after each head
    turn), judge each person and count those (in the room, as described) once each."""
    in_room = ""
    if room:
        in_room = sim.arena.resolve(room) or ""
        if in_room not in sim.arena.rooms:
            return SkillResult.fail(Reason.NOT_FOUND, f"I know no room called {room!r}", count=0, detections=[])
    try:
        wanted = sight.Wanted.parse(gesture, posture, colour, garment)
    except sight.BadAttribute as exc:
        return SkillResult.fail(Reason.INVALID_GOAL, str(exc), count=0, detections=[])
    misses = sight.Misses.draw(sim, faces=True)
    pans: list[float] = []   # from the base's heading, wherever the head points now
    for turn in (0.0, *HEAD_TURNS):
        pans += [p for p in scan_pans(turn) if all(abs(p - q) > 1e-3 for q in pans)]
    people: list[sight.Sighting] = []   # one per person, views merged by judged position
    frames = [0]
    for pan in pans:
        status = _point_head(sim, ctx, pan, PEOPLE_TILT)
        if status != "done":
            reason, text = _reason_of(status)
            return SkillResult.fail(reason, f"looking around {text}", count=0, detections=[])
        view: dict[str, sight.Sighting] = {}
        status = sight.look_once(sim, ctx, view, frames)
        if status != "ok":
            reason, text = _reason_of(status)
            return SkillResult.fail(reason, f"looking around {text}", count=0, detections=[])
        for sg in view.values():
            _merge(people, sg)
    seen = [sight.detection(sim, sg, misses) for sg in people]
    # the room of a person is where the judged position lies (x, y are in the belief frame;
    # the detection's room is read from the same judged point)
    counted = [d for d in seen if wanted.matches(d) and (not in_room or d["room"] == in_room)]
    what = ("person" if len(counted) == 1 else "people") + (f" {wanted.words()}" if wanted.any else "")
    where = f" in the {sim.arena.display(in_room)}" if in_room else ""
    return SkillResult.ok(f"I count {len(counted)} {what}{where}", count=len(counted), detections=counted)


def _merge(people: list[sight.Sighting], sg: sight.Sighting) -> None:
    """Add one view's sighting to the person judged at the same spot, or as a new person."""
    x, y, _ = sg.combined().position
    for other in people:
        ox, oy, _ = other.combined().position
        if math.hypot(x - ox, y - oy) < PERSON_MERGE:
            other.looks += [replace(lk, raised_hands=(None, None)) for lk in sg.looks]
            other.face = other.face or sg.face
            other.share = max(other.share, sg.share)
            return
    people.append(sg)
