"""Skills about one person: describe them from what the camera sees, learn their face.

Both judge people from the pixels (`skills.people_sight`); the name comes from the robot's
face memory (`Simulation.faces`), which `learn_person` adds to.
"""

from __future__ import annotations

import math
from typing import Any

from sim_bridge.people_motion import Walker
from sim_bridge.simulation import Simulation as Sim
from sim_bridge.simulation import SkillContext, SkillResult
from sim_bridge.skills import people_sight as sight
from sim_bridge.skills.navigation import _reason_of
from sim_bridge.skills.sensing import _point_head
from world_model.attributes import GESTURE_PHRASES, Gesture, parse_value
from world_model.camera import PEOPLE_TILT
from world_model.queries import clothes_phrase
from world_model.reasons import Reason

#: How far (m) the person described may be from the point the goal names.
NEAR_POINT = 1.0
#: The height (m) the head looks at to see a person at a point: between a sitting and a
#: standing person's chest.
LOOK_HEIGHT = 1.0
#: Head tilt (radians, negative: up) at which a standing person's face shows from a close stand.
LOOK_UP_TILT = -0.35


def _empty() -> dict[str, Any]:
    return dict(name="", kind="person", category="", x=0.0, y=0.0, z=0.0, location="", room="", gesture="",
                posture="", colour="", garment="", from_front=False, face_visible=False, pixel_count=0,
                confidence=0.0)


def _nearest(sim: Sim, sightings: dict[str, sight.Sighting], point: tuple[float, float] | None,
             faces_only: bool = False) -> sight.Sighting | None:
    """The person judged nearest the point (within `NEAR_POINT`), else nearest the robot."""
    with sim.lock:
        here = sim.robot.base_pose()[:2]
    best: tuple[float, sight.Sighting] | None = None
    for sg in sightings.values():
        if faces_only and not sg.face:
            continue
        x, y, _ = sg.combined().position
        d = math.dist((x, y), point if point is not None else here)
        if point is not None and d > NEAR_POINT:
            continue
        if best is None or d < best[0]:
            best = (d, sg)
    return None if best is None else best[1]


def _look_at(sim: Sim, ctx: SkillContext, x: float, y: float, z: float) -> str:
    with sim.lock:
        pan, tilt = sim.robot.look_angles((x, y, z))
    return _point_head(sim, ctx, pan, tilt)


def describe_person(sim: Sim, ctx: SkillContext, use_point: bool = False, x: float = 0.0, y: float = 0.0,
                    timeout: float = 0.0) -> SkillResult:
    """Point the head at the person nearest (x, y) (belief frame), or at the nearest person in
    view, look at them for two frames a moment apart and say what they look like."""
    frames = [0]
    target: tuple[float, float] | None = None
    if use_point:
        if not (math.isfinite(x) and math.isfinite(y)):
            return SkillResult.fail(Reason.INVALID_GOAL, "the person's point is not a number", person=_empty())
        ox, oy = sim.belief_error()
        target = (x - ox, y - oy)
        status = _look_at(sim, ctx, target[0], target[1], LOOK_HEIGHT)
        if status != "done":
            reason, text = _reason_of(status)
            return SkillResult.fail(reason, f"pointing the head {text}", person=_empty())
    found: dict[str, sight.Sighting] = {}
    status = sight.look_once(sim, ctx, found, frames)
    if status != "ok":
        reason, text = _reason_of(status)
        return SkillResult.fail(reason, f"looking {text}", person=_empty())
    first = _nearest(sim, found, target)
    if first is None:
        where = "there" if use_point else "in view"
        return SkillResult.fail(Reason.NOT_FOUND, f"I see nobody {where}", person=_empty())
    # the person in the middle of the view, two frames a moment apart
    px, py, pz = first.combined().position
    status = _look_at(sim, ctx, px, py, pz)
    if status != "done":
        reason, text = _reason_of(status)
        return SkillResult.fail(reason, f"pointing the head {text}", person=_empty())
    status = sight.look_once(sim, ctx, found, frames, always_twice=True)
    if status != "ok":
        reason, text = _reason_of(status)
        return SkillResult.fail(reason, f"looking {text}", person=_empty())
    person = found[first.person]
    d = sight.detection(sim, person, sight.Misses.draw(sim))
    return SkillResult.ok(describe(sim, d), person=d)


def describe(sim: Sim, d: dict[str, Any]) -> str:
    """A person's Detection in words: "a person sitting, raising their left arm, wearing a red
    jacket" ("Anna, standing, ..." when the name is known)."""
    parts = [sim.arena.display(d["name"]) if d["name"] else "a person"]
    if d["posture"]:
        parts.append(d["posture"])
    gesture = parse_value(Gesture, d["gesture"])
    if gesture is not None:
        parts.append(GESTURE_PHRASES[gesture])
    wears = clothes_phrase(d)
    if wears:
        parts.append(f"wearing {wears}")
    return ", ".join(parts)


def _walk_off_once_met(sim: Sim, name: str) -> None:
    """A person staged to go elsewhere once met (``after_met``) starts walking there now."""
    place = sim.people_motion.after_met.pop(name, None)
    spot = sim.person_spot(name, place) if place is not None else None
    if spot is None:
        return
    path = sim.person_path(name, spot.point)
    if path:
        sim.walkers[name] = Walker(name, list(path), final_yaw=spot.yaw)
    else:
        sim.scene.pose_person(name, spot)
        sim.scene.update_people(sim.now)


def learn_person(sim: Sim, ctx: SkillContext, name: str = "", timeout: float = 0.0) -> SkillResult:
    """Remember the face of the nearest person whose face is in view under `name`: the robot
    recognises them by it from then on. The person is the one in front: the head looks
    straight ahead where it is, then (no face yet) level ahead, at the people tilt, and up (a
    person the robot stands close to has their face above a level view)."""
    canon = sim.arena.resolve(name) if name.strip() else None
    if not name.strip():
        return SkillResult.fail(Reason.INVALID_GOAL, "no name to remember the face by", person=_empty())
    told = canon or "_".join(name.strip().lower().split())
    frames = [0]
    found: dict[str, sight.Sighting] = {}
    with sim.lock:
        missed = sim.faults.attempt_fails("face_recognition")
    for tilt in (None, 0.0, PEOPLE_TILT, LOOK_UP_TILT):
        if tilt is not None:
            status = _point_head(sim, ctx, 0.0, tilt)
            if status != "done":
                reason, text = _reason_of(status)
                return SkillResult.fail(reason, f"pointing the head {text}", person=_empty())
        status = sight.look_once(sim, ctx, found, frames)
        if status != "ok":
            reason, text = _reason_of(status)
            return SkillResult.fail(reason, f"looking {text}", person=_empty())
        if any(sg.face for sg in found.values()):
            break
    person = _nearest(sim, found, None, faces_only=True)
    if person is None or missed:
        why = "I cannot make out a face" if person is not None else "I see no face"
        return SkillResult.fail(Reason.NOT_FOUND, why, person=_empty())
    with sim.lock:
        sim.faces.learn(person.person, told)
        _walk_off_once_met(sim, person.person)
    d = sight.detection(sim, person, sight.Misses.draw(sim, faces=False))
    return SkillResult.ok(f"nice to meet you, {sim.arena.display(told)}: I will know your face", person=d)
