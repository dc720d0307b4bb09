"""Head and perception skills: look, find objects, find people.

Finding renders the head camera (every frame goes to the `on_frame` listeners, so the node
publishes it) and decides from the segmentation mask; people are judged from their pixels
(`skills.people_sight`); perception faults drop what would have been recognised, per attempt.
"""

from __future__ import annotations

import math
from typing import Any

from sim_bridge import perception
from sim_bridge.robot import HEAD_PAN, HEAD_TILT, PAN_LIMITS, TILT_LIMITS, JointMotion
from sim_bridge.simulation import Simulation as Sim
from sim_bridge.simulation import SkillContext, SkillResult
from sim_bridge.skills import people_sight as sight
from sim_bridge.skills.navigation import _reason_of
from world_model.camera import PEOPLE_SCAN, PEOPLE_TILT
from world_model.reasons import Reason


def _point_head(sim: Sim, ctx: SkillContext, pan: float, tilt: float) -> str:
    pan = max(PAN_LIMITS[0], min(PAN_LIMITS[1], pan))
    tilt = max(TILT_LIMITS[0], min(TILT_LIMITS[1], tilt))
    return sim.run_motion(JointMotion(targets={HEAD_PAN: pan, HEAD_TILT: tilt}), 10.0, ctx, head=True)


def look(sim: Sim, ctx: SkillContext, pan: float = 0.0, tilt: float = 0.0, use_target: bool = False,
         target_x: float = 0.0, target_y: float = 0.0, target_z: float = 0.0) -> SkillResult:
    """Point the head at angles or at a map point."""
    if use_target:
        with sim.lock:
            pan, tilt = sim.robot.look_angles((target_x, target_y, target_z))
    if not all(math.isfinite(v) for v in (pan, tilt)):
        return SkillResult.fail(Reason.INVALID_GOAL, "pan and tilt must be numbers", pan=0.0, tilt=0.0)
    status = _point_head(sim, ctx, pan, tilt)
    with sim.lock:
        now_pan, now_tilt = sim.robot.joint(HEAD_PAN), sim.robot.joint(HEAD_TILT)
    if status != "done":
        reason, text = _reason_of(status)
        return SkillResult.fail(reason, f"head motion {text}", pan=now_pan, tilt=now_tilt)
    clipped = abs(now_pan - pan) > 1e-3 or abs(now_tilt - tilt) > 1e-3
    return SkillResult.ok("head at the limit of its range" if clipped else "looking", pan=now_pan, tilt=now_tilt)


def _object_detection(sim: Sim, seen: perception.Seen) -> dict[str, Any]:
    spec = sim.arena.objects[seen.name]
    x, y, z = seen.position
    bx, by = sight.in_belief_frame(sim, x, y)
    return dict(name=seen.name, kind="object", category=spec.category, x=bx, y=by, z=z,
                location=sim.scene.location_of(seen.name) or "", room=sim.room_at((x, y)), gesture="",
                posture="", colour="", garment="", from_front=False, face_visible=False, pixel_count=seen.pixels,
                confidence=round(seen.share * (0.9 if spec.kind == "known" else 0.7), 3))


def find_objects(sim: Sim, ctx: SkillContext, names: list[str] | None = None, category: str = "",
                 location: str = "", timeout: float = 0.0) -> SkillResult:
    """Render the head camera (pointed at the placement's top when one is named) and report
    what is seen; success when every named object (or one of the category, or anything) is."""
    wanted = []
    for n in names or []:
        canon = sim.arena.resolve(n)
        if canon is None or canon not in sim.arena.objects:
            return SkillResult.fail(Reason.NOT_FOUND, f"I do not know an object called {n!r}", detections=[])
        wanted.append(canon)
    cat = sim.arena.resolve(category) if category else ""
    if category and cat not in sim.arena.categories:
        return SkillResult.fail(Reason.NOT_FOUND, f"I do not know a category called {category!r}", detections=[])
    if location:
        loc = sim.arena.resolve(location)
        if loc is None or loc not in sim.arena.locations:
            return SkillResult.fail(Reason.NOT_FOUND, f"I know no placement called {location!r}", detections=[])
        spec = sim.arena.locations[loc]
        with sim.lock:
            pan, tilt = sim.robot.look_angles((spec.center[0], spec.center[1], spec.height))
        status = _point_head(sim, ctx, pan, tilt)
        if status != "done":
            reason, text = _reason_of(status)
            return SkillResult.fail(reason, f"pointing the head {text}", detections=[])
    frame = sim.render()
    ctx.feedback({"frames_rendered": 1})
    with sim.lock:
        seen = [s for s in perception.analyse(frame, sim.scene, sim.now) if s.kind == "object"]
        detections = [_object_detection(sim, s) for s in seen]
        missed = sim.faults.attempt_fails("object_recognition")

    def matches(d: dict[str, Any]) -> bool:
        if wanted:
            return d["name"] in wanted
        if cat:
            return d["category"] == cat
        return True

    if missed:
        detections = [d for d in detections if not matches(d)]
    found = [d for d in detections if matches(d)]
    what = ", ".join(sim.arena.display(w) for w in wanted) or (f"any {cat}" if cat else "any object")
    if wanted and all(any(d["name"] == w for d in found) for w in wanted) or (not wanted and found):
        return SkillResult.ok(f"I see {', '.join(sim.arena.display(d['name']) for d in found)}",
                              detections=detections)
    return SkillResult.fail(Reason.NOT_FOUND, f"I do not see {what}", detections=detections)


def find_people(sim: Sim, ctx: SkillContext, name: str = "", gesture: str = "", posture: str = "", colour: str = "",
                garment: str = "", room: str = "", timeout: float = 0.0) -> SkillResult:
    """Render up to three head pans and report the people seen, judged from the pixels
    (`skills.people_sight`); names only where faces show and are known. Each call is one look
    of the person_absent_until {looks: N} fault."""
    try:
        return _find_people(sim, ctx, name, gesture, posture, colour, garment, room)
    finally:
        sim.note_look()


def _find_people(sim: Sim, ctx: SkillContext, name: str, gesture: str, posture: str, colour: str, garment: str,
                 room: str) -> SkillResult:
    who = ""
    if name:
        who = sim.arena.resolve(name) or name
        if who not in sim.scene.people and who not in sim.faces.names.values():
            return SkillResult.fail(Reason.NOT_FOUND, f"I do not know a person called {name!r}", detections=[])
    try:
        wanted = sight.Wanted.parse(gesture, posture, colour, garment)
    except sight.BadAttribute as exc:
        return SkillResult.fail(Reason.INVALID_GOAL, str(exc), detections=[])
    # the room searched: people seen through a door in another room are reported, but they are
    # not who the search is for (and do not end the scan)
    in_room = sim.arena.resolve(room) if room else ""
    if in_room and in_room not in sim.arena.rooms:
        in_room = ""
    misses = sight.Misses.draw(sim)
    with sim.lock:
        base_pan = sim.robot.joint(HEAD_PAN)
    sightings: dict[str, sight.Sighting] = {}
    frames = [0]

    def detections() -> list[dict[str, Any]]:
        return [sight.detection(sim, sg, misses) for sg in sightings.values()]

    def matches(d: dict[str, Any]) -> bool:
        # a face-recognition fault misses every face this look: nobody is recognised, and a
        # search for "a person" finds none; a gesture, posture or clothes show without a face
        if misses.face and not wanted.any:
            return False
        return (not who or d["name"] == who) and wanted.matches(d) and (not in_room or d["room"] == in_room)

    status = sight.scan(sim, ctx, [(base_pan + offset, PEOPLE_TILT) for offset in PEOPLE_SCAN],
                        lambda pan, tilt: _point_head(sim, ctx, pan, tilt), sightings, frames,
                        done=lambda: any(matches(d) for d in detections()))
    seen = detections()
    ordered = sorted(seen, key=lambda d: d["pixel_count"], reverse=True)
    if status != "ok":
        reason, text = _reason_of(status)
        return SkillResult.fail(reason, f"looking around {text}", detections=ordered)
    found = [d for d in ordered if matches(d)]
    if found:
        names = ", ".join(sim.arena.display(d["name"]) if d["name"] else "someone" for d in found)
        return SkillResult.ok(f"I see {names}", detections=ordered)
    what = sim.arena.display(who) if who else "anybody"
    if wanted.any:
        what += f" {wanted.words()}"
    if in_room:
        what += f" in the {sim.arena.display(in_room)}"
    return SkillResult.fail(Reason.NOT_FOUND, f"I do not see {what}", detections=ordered)
