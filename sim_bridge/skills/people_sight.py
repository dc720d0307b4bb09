"""Seeing people: every person a frame shows judged from its pixels
(`sim_bridge.person_perception`), the frames of one call combined per person, and what is
reported of them (a Detection) and searched by (the goal's attribute filters).

Who a body is comes from the segmentation mask (as a tracker keeps people apart); what they
look like only from the pixels (`judge`, `combine`); their name only where the face shows
and the robot knows it (`Simulation.faces`). A view in which someone holds an arm up is
rendered once more a moment later, so that a waving hand is told from a raised one.
Attribute faults (`gesture_recognition`, `posture_recognition`, `clothes_recognition`) drop
that attribute for the attempt; a face-recognition fault names nobody.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field, replace
from enum import StrEnum
from typing import Any

from sim_bridge import perception
from sim_bridge.person_perception import PersonLooks, combine, judge
from sim_bridge.simulation import Simulation as Sim
from sim_bridge.simulation import SkillContext
from world_model.attributes import Colour, Garment, Gesture, Posture, parse_value

#: Sim seconds between the frames of a view in which someone holds an arm up or out, and how
#: many more frames it gets at most: together they span a whole wave (a waving forearm swings
#: out so far for half of it that a frame reads it as pointing). A view stops early once
#: each such person's arm read raised in two frames (waving or raising is then told).
WAVE_LOOK_S = 0.15
WAVE_LOOKS = 7
#: The attribute fault kinds, each dropping one part of what is reported of a person.
GESTURE_MISS, POSTURE_MISS, CLOTHES_MISS = "gesture_recognition", "posture_recognition", "clothes_recognition"


@dataclass
class Sighting:
    """One person over the frames of one call: what each frame judged, whether the face showed."""

    person: str
    looks: list[PersonLooks] = field(default_factory=list)
    face: bool = False
    share: float = 0.0

    def combined(self) -> PersonLooks:
        looks = combine(self.looks)
        assert looks is not None  # a sighting has at least one frame's looks
        return looks


@dataclass
class Misses:
    """What this attempt fails to recognise: faces, gestures, postures, clothes."""

    face: bool = False
    gesture: bool = False
    posture: bool = False
    clothes: bool = False

    @staticmethod
    def draw(sim: Sim, faces: bool = True) -> Misses:
        """One attempt of each attribute kind (and of face recognition when `faces`)."""
        with sim.lock:
            f = sim.faults
            return Misses(f.attempt_fails("face_recognition") if faces else False, f.attempt_fails(GESTURE_MISS),
                          f.attempt_fails(POSTURE_MISS), f.attempt_fails(CLOTHES_MISS))


def sight(sim: Sim, frame: perception.Frame, sightings: dict[str, Sighting]) -> list[str]:
    """Judge every person the frame shows, adding to `sightings`; the people judged."""
    judged = []
    with sim.lock:
        for s in perception.analyse(frame, sim.scene, sim.now):
            if s.kind not in ("person", "operator"):
                continue
            looks = judge(frame, sim.scene.people[s.name].body)
            if looks is None:
                continue
            sg = sightings.setdefault(s.name, Sighting(s.name))
            sg.looks.append(looks)
            sg.face = sg.face or s.face_visible
            sg.share = max(sg.share, s.share)
            judged.append(s.name)
    return judged


def look_once(sim: Sim, ctx: SkillContext, sightings: dict[str, Sighting], frames: list[int],
              always_twice: bool = False) -> str:
    """Render the view and judge the people in it; where someone holds an arm up or out,
    render it up to `WAVE_LOOKS` times more, `WAVE_LOOK_S` apart, until a raised arm showed
    twice (waving, raising or pointing); else, with `always_twice`, once more. Each person's
    looks of the view, combined, join their sighting as one (so views from elsewhere never
    pass for a moving hand). "ok", or why the wait ended ("cancelled", "wall_timeout").
    `frames[0]` counts the frames (feedback `frames_rendered`)."""
    view: dict[str, Sighting] = {}
    judged = sight(sim, _render(sim, ctx, frames), view)
    arms = [p for p in judged if _arm_out(view[p].looks[-1])]
    again = WAVE_LOOKS if arms else 1 if always_twice else 0
    for _ in range(again):
        status = sim.sleep(WAVE_LOOK_S, ctx)
        if status not in ("ok", "timeout"):
            return status
        sight(sim, _render(sim, ctx, frames), view)
        if arms and all(_settled(view[p].looks) for p in arms if p in view):
            break
    for person, sg in view.items():
        whole = sightings.setdefault(person, Sighting(person))
        whole.looks.append(replace(sg.combined(), raised_hands=(None, None)))
        whole.face = whole.face or sg.face
        whole.share = max(whole.share, sg.share)
    return "ok"


def _arm_out(looks: PersonLooks) -> bool:
    """Whether a frame shows an arm raised or pointing (it may be a waving one)."""
    return looks.raised_hands != (None, None) or looks.gesture in (Gesture.POINTING_LEFT, Gesture.POINTING_RIGHT)


def _settled(looks: list[PersonLooks]) -> bool:
    """Whether the frames tell waving from raising: a raised arm in two of them."""
    return sum(lk.raised_hands != (None, None) for lk in looks) >= 2


def _render(sim: Sim, ctx: SkillContext, frames: list[int]) -> perception.Frame:
    frame = sim.render()
    frames[0] += 1
    ctx.feedback({"frames_rendered": frames[0]})
    return frame


def in_belief_frame(sim: Sim, x: float, y: float) -> tuple[float, float]:
    """A point seen from the robot, where the robot's map puts it (shifted by localisation's
    error; goals sent back are read in that frame too)."""
    ox, oy = sim.belief_error()
    return x + ox, y + oy


def detection(sim: Sim, sg: Sighting, misses: Misses) -> dict[str, Any]:
    """A person's Detection fields: judged position (belief frame), room, looks, and the name
    where the face showed and the robot knows it."""
    lk = sg.combined()
    face = sg.face and not misses.face
    name = sim.faces.name_of(sg.person) if face else ""
    x, y, z = lk.position
    bx, by = in_belief_frame(sim, x, y)
    return dict(name=name, kind="person", category="", x=bx, y=by, z=z, location="", room=sim.room_at((x, y)),
                gesture=_said(None if misses.gesture else lk.gesture),
                posture=str(lk.posture or "") if not misses.posture else "",
                colour=str(lk.colour or "") if not misses.clothes else "",
                garment=str(lk.garment or "") if not misses.clothes else "",
                from_front=lk.from_front, face_visible=face, pixel_count=lk.pixels,
                confidence=round(0.5 + 0.5 * sg.share, 3) if name else 0.5)


def _said(gesture: Gesture | None) -> str:
    """A gesture as perception says it: its value with spaces ("raising right arm")."""
    return "" if gesture is None else str(gesture).replace("_", " ")


class BadAttribute(ValueError):
    """A goal's attribute filter that names no value of its kind."""


@dataclass(frozen=True)
class Wanted:
    """A goal's attribute filters, as Detection fields say them ("" for any)."""

    gesture: str = ""
    posture: str = ""
    colour: str = ""
    garment: str = ""

    @staticmethod
    def parse(gesture: str = "", posture: str = "", colour: str = "", garment: str = "") -> Wanted:
        """Filters written either way (`raising_left_arm`, `T-shirt`). A gesture that is no value
        is kept as written (it matches nobody, as before); another bad value raises `BadAttribute`."""
        g = parse_value(Gesture, gesture) if gesture.strip() else None
        return Wanted(_said(g) if g is not None else gesture.replace("_", " ").strip().lower(),
                      _canonical(Posture, posture, "posture"), _canonical(Colour, colour, "colour"),
                      _canonical(Garment, garment, "garment"))

    @property
    def any(self) -> bool:
        return bool(self.gesture or self.posture or self.colour or self.garment)

    def matches(self, d: dict[str, Any]) -> bool:
        return all(not want or d[key] == want for key, want in
                   (("gesture", self.gesture), ("posture", self.posture), ("colour", self.colour),
                    ("garment", self.garment)))

    def words(self) -> str:
        """The filters in words: "sitting raising left arm in a red jacket"."""
        clothes = " ".join(w for w in (self.colour, self.garment.replace("_", "-")) if w)
        return " ".join(w for w in (self.posture, self.gesture, f"in a {clothes}" if clothes else "") if w)


def _canonical(kind: type[StrEnum], written: str, what: str) -> str:
    if not written.strip():
        return ""
    value = parse_value(kind, written)
    if value is None:
        raise BadAttribute(f"{written!r} is no {what} I can tell ({', '.join(kind)})")
    return str(value)


def scan(sim: Sim, ctx: SkillContext, pans: list[tuple[float, float]], point: Callable[[float, float], str],
         sightings: dict[str, Sighting], frames: list[int], done: Callable[[], bool] = lambda: False) -> str:
    """Point the head at each (pan, tilt) in turn and look (`look_once`) until `done`; "ok",
    or the first head motion or wait status that is not."""
    for pan, tilt in pans:
        status = point(pan, tilt)
        if status != "done":
            return status
        status = look_once(sim, ctx, sightings, frames)
        if status != "ok":
            return status
        if done():
            break
    return "ok"
