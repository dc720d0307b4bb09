"""What the robot believes: items in the thesis's template, with provenance for every fact.

The thesis (section 3.2.1) keeps the world as CLIPS facts of the template
`(item (type) (name) (status) (attributes) (pose) (grasp) (zone) (possession) (num))`.
`Item` is that template as a frozen dataclass, plus the evidence behind it
(`Provenance`: seen by which skill, when and from where; told by the operator;
prior from the arena file; the robot's own action) and what was last known
when a belief is lost. These are the robot's beliefs, never the simulator's
truth. Every change the `WorldModel` makes is a `BeliefEvent` carrying the
item before and after, so tracing and the journal can follow it.

The module also carries the plain-dict codec the journal stores items with.
"""

from __future__ import annotations

import enum
from collections.abc import Mapping
from dataclasses import dataclass, field, replace
from types import MappingProxyType
from typing import Any

from world_model.arena import Pose2D
from world_model.hands import Hand

# Item types (the thesis's `type` slot).
OBJECT = "object"
PERSON = "person"
LOCATION = "location"
ROOM = "room"
ROBOT = "robot"
#: A count record: what the robot counted at one place (`WorldModel.counted`).
COUNT = "count"



class BeliefSource(enum.StrEnum):
    """Where a fact came from (`Provenance.source`)."""

    PRIOR = "prior"          # the arena file (start placement, a person's usual room)
    SEEN = "seen"            # a perception skill saw it
    NOT_FOUND = "not_found"  # a perception skill looked and did not see it
    TOLD = "told"            # the operator (or another person) said so
    ACTED = "acted"          # the robot's own action (took, placed, handed over)
    LOST = "lost"            # a person being followed or tracked was lost
    RESTORED = "restored"    # read back from a journal
    FORGOTTEN = "forgotten"  # dropped on purpose: back to the arena's priors


# The sources by their short names.
PRIOR = BeliefSource.PRIOR
SEEN = BeliefSource.SEEN
NOT_FOUND = BeliefSource.NOT_FOUND
TOLD = BeliefSource.TOLD
ACTED = BeliefSource.ACTED
LOST = BeliefSource.LOST
RESTORED = BeliefSource.RESTORED
FORGOTTEN = BeliefSource.FORGOTTEN

# Possession.kind values.
HELD_BY_ROBOT = "robot"
HELD_BY_PERSON = "person"
ON_PLACEMENT = "placement"



class BeliefStatus(enum.StrEnum):
    """What the robot believes about where an item is (`Item.status`)."""

    UNKNOWN = "unknown"      # no idea where it is
    EXPECTED = "expected"    # a prior or a report: not yet confirmed by the robot
    SEEN = "seen"            # confirmed by the robot (perception or its own action)
    HELD = "held"            # in the robot's gripper
    GIVEN = "given"          # handed to a person
    MISSING = "missing"      # looked for where believed, not there
    LOST = "lost"            # a person the robot lost sight of


# The statuses by their older names.
STATUS_UNKNOWN = BeliefStatus.UNKNOWN
STATUS_EXPECTED = BeliefStatus.EXPECTED
STATUS_SEEN = BeliefStatus.SEEN
STATUS_HELD = BeliefStatus.HELD
STATUS_GIVEN = BeliefStatus.GIVEN
STATUS_MISSING = BeliefStatus.MISSING
STATUS_LOST = BeliefStatus.LOST


@dataclass(frozen=True)
class Provenance:
    """The evidence for a belief: its source, the simulated time, who produced it (a skill
    name, "operator", the arena file) and the robot's pose at that moment."""

    source: BeliefSource
    time: float | None = None
    by: str | None = None
    robot_pose: Pose2D | None = None
    note: str = ""


@dataclass(frozen=True)
class Possession:
    """Who or what an object is with: the robot's gripper, a person, or a placement."""

    kind: str  # HELD_BY_ROBOT | HELD_BY_PERSON | ON_PLACEMENT
    holder: str


@dataclass(frozen=True)
class LastKnown:
    """Where an item was believed to be before that belief was given up, and why it was held."""

    zone: str | None
    room: str | None
    pose: Pose2D | None
    provenance: Provenance


def _frozen(mapping: Mapping[str, str] | None = None) -> Mapping[str, str]:
    return MappingProxyType(dict(mapping or {}))


@dataclass(frozen=True)
class AttributeEvidence:
    """The evidence for one attribute of an item (a person's posture, gesture, colour,
    garment, learnt name): where it came from, and for a judgement from an image whether the
    person faced the camera (`from_front`; None when no image judged it). From behind, the
    colour and garment of the top may be misjudged (a jacket's open front does not show)."""

    provenance: Provenance
    from_front: bool | None = None


def _frozen_evidence(mapping: Mapping[str, AttributeEvidence] | None = None) -> Mapping[str, AttributeEvidence]:
    return MappingProxyType(dict(mapping or {}))


@dataclass(frozen=True)
class Counted:
    """One thing a count record counted: its name ("" when not recognised), where it was
    (map frame, metres) and when it was last seen there."""

    name: str
    x: float
    y: float
    time: float | None = None


@dataclass(frozen=True)
class Item:
    """One thing the robot believes in, in the thesis's template.

    - type: object, person, location, room (or robot)
    - name: canonical arena name (or a track id for an unidentified person)
    - status: unknown, expected, seen, held, given, missing, lost
    - attributes: category, kind, gender, posture, gesture, colour, garment, name ... (text;
      a person's posture, gesture and clothes only once seen, never from the arena's scene
      defaults; a count record's kind of thing counted and its filters)
    - pose: believed pose in the arena frame, if known
    - grasp: how it is held when the robot holds it: the hand ("left", "right"), or
      "gripper" when the grasp named no hand; else None
    - zone: the placement or room it is believed at (the thesis's `zone`)
    - room: the room of that zone
    - possession: the robot, a person or a placement it is with
    - num: how many (1 for a named item)
    - provenance: the evidence for the current belief
    - last_known: the belief given up most recently (after "not found" or "lost")
    - doubt: why the belief is contradicted, if it is
    - evidence: the evidence per attribute, where it differs from the item's (a person's
      posture, gesture and clothes each judged at some look, from the front or behind; the
      name learnt)
    - members: what a count record counted, one each (`num` is how many)
    """

    type: str
    name: str
    status: BeliefStatus = BeliefStatus.UNKNOWN
    attributes: Mapping[str, str] = field(default_factory=_frozen)
    pose: Pose2D | None = None
    grasp: str | None = None
    zone: str | None = None
    room: str | None = None
    possession: Possession | None = None
    num: int = 1
    provenance: Provenance = Provenance(PRIOR)
    last_known: LastKnown | None = None
    doubt: str | None = None
    evidence: Mapping[str, AttributeEvidence] = field(default_factory=_frozen_evidence)
    members: tuple[Counted, ...] = ()

    def __post_init__(self) -> None:
        if not isinstance(self.attributes, MappingProxyType):
            object.__setattr__(self, "attributes", _frozen(self.attributes))
        if not isinstance(self.evidence, MappingProxyType):
            object.__setattr__(self, "evidence", _frozen_evidence(self.evidence))
        if not isinstance(self.members, tuple):
            object.__setattr__(self, "members", tuple(self.members))

    @property
    def known(self) -> bool:
        """Whether the robot has any belief about where the item is."""
        return self.status not in (STATUS_UNKNOWN, STATUS_MISSING, STATUS_LOST)

    def evolve(self, **changes: Any) -> Item:
        """A copy with some slots changed (items are immutable snapshots)."""
        return replace(self, **changes)


def _hands(mapping: Mapping[Hand, str] | None = None) -> Mapping[Hand, str]:
    return MappingProxyType({Hand(h): obj for h, obj in (mapping or {}).items()})


@dataclass(frozen=True)
class RobotState:
    """The robot's belief about itself: pose and room, what it holds, and where the current
    command was given (the thesis's `current_loc`, for "bring it to me").

    `holding` is every object it holds, in the order it took them (either hand); `hands`
    says which hand holds which of them, for those whose hand a grasp reported (an object
    taken by a skill that names no hand is in `holding` only)."""

    pose: Pose2D | None = None
    room: str | None = None
    holding: tuple[str, ...] = ()
    command_pose: Pose2D | None = None
    command_room: str | None = None
    time: float | None = None
    hands: Mapping[Hand, str] = field(default_factory=_hands)

    def __post_init__(self) -> None:
        if not isinstance(self.hands, MappingProxyType):
            object.__setattr__(self, "hands", _hands(self.hands))

    def hand_of(self, obj: str) -> Hand | None:
        """The hand believed to hold `obj` (None: not held, or its hand is not known)."""
        return next((hand for hand, held in self.hands.items() if held == obj), None)

    @property
    def hands_full(self) -> bool:
        """Whether every hand holds something (a take needs a free hand)."""
        return len(self.holding) >= len(Hand)


#: What a count record counted (its ``counted`` attribute).
COUNTED_OBJECTS = "objects"
COUNTED_PEOPLE = "people"
#: The attributes a person is described by (and a people count filtered by), in the order
#: they are said.
PERSON_ATTRIBUTES = ("posture", "gesture", "colour", "garment")
#: The attributes that describe a person's clothes: from behind they may be misjudged.
CLOTHES_ATTRIBUTES = ("colour", "garment")


@dataclass(frozen=True)
class Counting:
    """What a count was of: objects (of ``category``, "" for any) on a placement, or people
    (in ``posture``, making ``gesture``, wearing ``colour`` ``garment``; each "" for any) in a
    room. Values are canonical (`world_model.attributes`); ``key`` names the count record."""

    kind: str  # COUNTED_OBJECTS | COUNTED_PEOPLE
    category: str = ""
    posture: str = ""
    gesture: str = ""
    colour: str = ""
    garment: str = ""

    @classmethod
    def objects(cls, category: str = "") -> Counting:
        return cls(COUNTED_OBJECTS, category=category)

    @classmethod
    def people(cls, posture: str = "", gesture: str = "", colour: str = "", garment: str = "") -> Counting:
        return cls(COUNTED_PEOPLE, posture=posture, gesture=gesture, colour=colour, garment=garment)

    @property
    def filters(self) -> dict[str, str]:
        """The person attributes a people count asked for (none for objects)."""
        if self.kind != COUNTED_PEOPLE:
            return {}
        return {key: getattr(self, key) for key in PERSON_ATTRIBUTES if getattr(self, key)}

    @property
    def key(self) -> str:
        """"drinks", "objects", "people", "people/posture=sitting/colour=red"."""
        if self.kind == COUNTED_OBJECTS:
            return self.category or COUNTED_OBJECTS
        return "/".join([COUNTED_PEOPLE, *(f"{k}={v}" for k, v in self.filters.items())])

    def to_attributes(self) -> dict[str, str]:
        """The count record's attributes that say what it counted."""
        out = {"counted": self.kind}
        if self.kind == COUNTED_OBJECTS and self.category:
            out["category"] = self.category
        out.update(self.filters)
        return out

    @classmethod
    def from_attributes(cls, attributes: Mapping[str, str]) -> Counting:
        """The inverse of `to_attributes`."""
        if attributes.get("counted") == COUNTED_PEOPLE:
            return cls.people(**{k: attributes.get(k, "") for k in PERSON_ATTRIBUTES})
        return cls.objects(attributes.get("category", ""))


def count_name(place: str, what: Counting) -> str:
    """The name of the count record of ``what`` at ``place``: "count:bookcase:drinks"."""
    return f"{COUNT}:{place}:{what.key}"


@dataclass(frozen=True)
class Perception:
    """One look by a perception skill: what it reported seeing (and not seeing) at a place."""

    time: float
    by: str
    robot_pose: Pose2D | None
    place: str | None
    objects: tuple[str, ...] = ()
    people: tuple[str, ...] = ()
    missing: tuple[str, ...] = ()


@dataclass(frozen=True)
class BeliefEvent:
    """One change of belief: its kind (the update that made it), the item's name, the item (or
    robot state) before and after, and the simulated time. `seq` orders events in one model."""

    kind: str
    item: str
    before: Item | RobotState | None
    after: Item | RobotState | None
    time: float | None
    seq: int = 0


# --------------------------------------------------------------------------- codec


def pose_to_dict(pose: Pose2D | None) -> dict[str, float] | None:
    return None if pose is None else {"x": pose.x, "y": pose.y, "yaw": pose.yaw}


def pose_from_dict(data: Mapping[str, Any] | None) -> Pose2D | None:
    return None if data is None else Pose2D(float(data["x"]), float(data["y"]), float(data.get("yaw", 0.0)))


def provenance_to_dict(p: Provenance) -> dict[str, Any]:
    return {"source": p.source, "time": p.time, "by": p.by, "robot_pose": pose_to_dict(p.robot_pose), "note": p.note}


def provenance_from_dict(d: Mapping[str, Any]) -> Provenance:
    return Provenance(BeliefSource(d["source"]), d.get("time"), d.get("by"), pose_from_dict(d.get("robot_pose")), d.get("note", ""))


def item_to_dict(item: Item) -> dict[str, Any]:
    """A JSON-ready dict of an item (the journal's storage form)."""
    last = item.last_known
    return {
        "type": item.type, "name": item.name, "status": item.status,
        "attributes": dict(item.attributes), "pose": pose_to_dict(item.pose), "grasp": item.grasp,
        "zone": item.zone, "room": item.room,
        "possession": None if item.possession is None else {"kind": item.possession.kind,
                                                             "holder": item.possession.holder},
        "num": item.num, "provenance": provenance_to_dict(item.provenance),
        "last_known": None if last is None else {
            "zone": last.zone, "room": last.room, "pose": pose_to_dict(last.pose),
            "provenance": provenance_to_dict(last.provenance)},
        "doubt": item.doubt,
        "evidence": {key: {"provenance": provenance_to_dict(e.provenance), "from_front": e.from_front}
                     for key, e in item.evidence.items()},
        "members": [{"name": m.name, "x": m.x, "y": m.y, "time": m.time} for m in item.members],
    }


def item_from_dict(d: Mapping[str, Any]) -> Item:
    """The inverse of `item_to_dict` (an item journaled before attributes had their own
    evidence and counts their members has neither)."""
    poss = d.get("possession")
    last = d.get("last_known")
    return Item(
        type=d["type"], name=d["name"], status=BeliefStatus(d["status"]), attributes=d.get("attributes") or {},
        pose=pose_from_dict(d.get("pose")), grasp=d.get("grasp"), zone=d.get("zone"), room=d.get("room"),
        possession=None if poss is None else Possession(poss["kind"], poss["holder"]),
        num=int(d.get("num", 1)), provenance=provenance_from_dict(d["provenance"]),
        last_known=None if last is None else LastKnown(
            last.get("zone"), last.get("room"), pose_from_dict(last.get("pose")),
            provenance_from_dict(last["provenance"])),
        doubt=d.get("doubt"),
        evidence={key: AttributeEvidence(provenance_from_dict(e["provenance"]), e.get("from_front"))
                  for key, e in (d.get("evidence") or {}).items()},
        members=tuple(Counted(str(m["name"]), float(m["x"]), float(m["y"]), m.get("time"))
                      for m in (d.get("members") or ())),
    )


def robot_to_dict(state: RobotState) -> dict[str, Any]:
    return {"pose": pose_to_dict(state.pose), "room": state.room, "holding": list(state.holding),
            "hands": {str(hand): obj for hand, obj in state.hands.items()},
            "command_pose": pose_to_dict(state.command_pose), "command_room": state.command_room,
            "time": state.time}


def robot_from_dict(d: Mapping[str, Any]) -> RobotState:
    """The inverse of `robot_to_dict` (a journal written before the robot had two hands has no
    ``hands``: what it holds is then in no known hand)."""
    return RobotState(pose_from_dict(d.get("pose")), d.get("room"), tuple(d.get("holding") or ()),
                      pose_from_dict(d.get("command_pose")), d.get("command_room"), d.get("time"),
                      hands={Hand(h): str(obj) for h, obj in (d.get("hands") or {}).items()})
