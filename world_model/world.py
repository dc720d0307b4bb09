"""The world model: the robot's beliefs about an arena, and the one API skills update it through.

A `WorldModel` starts from the arena's priors (objects on their start
placements, people in their usual rooms, furniture where the map says) and
changes only through its update methods, each of which names the evidence
(the skill that saw it, the sim time, the robot's pose; the operator's word;
the robot's own action). Every change produces a `BeliefEvent` that is handed
to subscribers synchronously and in order, while the model's lock is held, so
a journal that commits inside its callback has committed the change before the
update returns ("acknowledged").

Thread-safe: the executor calls it from ROS callback threads. Subscribers must
be quick and must not wait for other threads that use the model.
"""

from __future__ import annotations

import functools
import logging
import math
import threading
from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass, replace
from typing import Any, TypeVar, cast

from world_model import approach
from world_model.arena import Arena, Pose2D
from world_model.beliefs import (
    ACTED,
    CLOTHES_ATTRIBUTES,
    COUNT,
    COUNTED_PEOPLE,
    FORGOTTEN,
    HELD_BY_PERSON,
    HELD_BY_ROBOT,
    LOCATION,
    LOST,
    NOT_FOUND,
    OBJECT,
    ON_PLACEMENT,
    PERSON,
    PERSON_ATTRIBUTES,
    PRIOR,
    RESTORED,
    ROOM,
    SEEN,
    STATUS_EXPECTED,
    STATUS_GIVEN,
    STATUS_HELD,
    STATUS_LOST,
    STATUS_MISSING,
    STATUS_SEEN,
    STATUS_UNKNOWN,
    TOLD,
    AttributeEvidence,
    BeliefEvent,
    Counted,
    Counting,
    Item,
    LastKnown,
    Perception,
    Possession,
    Provenance,
    RobotState,
    count_name,
)
from world_model.hands import Hand

log = logging.getLogger(__name__)

#: The name the executor uses for the remembered command position (the thesis's `current_loc`).
COMMAND_POSITION = "current_loc"
#: The item name the robot's own state is reported under in events.
ROBOT_ITEM = "robot"
#: The name the operator (the person who gives the commands) goes by in beliefs and detections.
OPERATOR = "operator"

#: Two things counted at one place (by different looks) within this distance (metres) are one,
#: unless their names differ: an object, and a person (who stands less still).
SAME_OBJECT_M = 0.3
SAME_PERSON_M = 0.5

Subscriber = Callable[[BeliefEvent], None]



F = TypeVar("F", bound=Callable[..., Any])


def _keeps_clock_on_error(method: F) -> F:
    """An update that is refused (it raises) leaves the model's clock where it was: a bad
    time stamp or name must not age every belief."""
    @functools.wraps(method)
    def wrapper(self: WorldModel, *args: Any, **kwargs: Any) -> Any:
        with self._lock:
            before = self._now
            try:
                return method(self, *args, **kwargs)
            except Exception:
                self._now = before
                raise
    return cast(F, wrapper)

def _same_thing(a: Counted, b: Counted, radius: float) -> bool:
    """Whether two things counted are one: the same name, or (one unnamed) within `radius`."""
    if a.name and b.name:
        return a.name == b.name
    return math.hypot(a.x - b.x, a.y - b.y) <= radius


class WorldModelError(ValueError):
    """An update or lookup named nothing the model knows, or made no sense; nothing changed."""


@dataclass(frozen=True)
class WorldSnapshot:
    """Everything the model believes at one moment (for persistence and tests)."""

    items: Mapping[str, Item]
    robot: RobotState
    time: float
    seq: int
    last_perception: Perception | None = None


class WorldModel:
    """The robot's beliefs about one arena. See the module docstring."""

    def __init__(self, arena: Arena, people_priors: bool = True):
        self.arena = arena
        self._lock = threading.RLock()
        self._subscribers: list[Subscriber] = []
        self._seq = 0
        self._now = 0.0
        self._items: dict[str, Item] = {}
        self._robot = RobotState(pose=arena.robot_start, room=arena.room_at(arena.robot_start.point))
        self._last_perception: Perception | None = None
        self._people_priors = people_priors
        self._load_priors(people_priors)

    # ------------------------------------------------------------------ priors

    def _load_priors(self, people_priors: bool) -> None:
        arena = self.arena
        from_file = f"arena {arena.name}"
        for room in arena.rooms.values():
            self._items[room.name] = Item(ROOM, room.name, STATUS_EXPECTED, pose=room.stand_pose,
                                          zone=None, room=room.name,
                                          provenance=Provenance(PRIOR, None, from_file, note="map"))
        for loc in arena.locations.values():
            attributes = {"placement": str(loc.is_placement).lower(), "beacon": str(loc.is_beacon).lower(),
                          "manipulable": str(loc.manipulable).lower()}
            if loc.category:
                attributes["category"] = loc.category
            self._items[loc.name] = Item(LOCATION, loc.name, STATUS_EXPECTED, attributes,
                                         pose=Pose2D(loc.center[0], loc.center[1], loc.yaw), zone=loc.room,
                                         room=loc.room, provenance=Provenance(PRIOR, None, from_file, note="map"))
        for spec in arena.objects.values():
            attributes = {"category": spec.category, "kind": spec.kind}
            place = spec.start
            note = "start placement in the arena file"
            if place is None:
                place = arena.categories[spec.category].default_location
                note = f"usual place of the {arena.display(spec.category)}"
            if place is None:
                self._items[spec.name] = Item(OBJECT, spec.name, STATUS_UNKNOWN, attributes,
                                              provenance=Provenance(PRIOR, None, from_file, note="no known place"))
                continue
            loc = arena.locations[place]
            self._items[spec.name] = Item(
                OBJECT, spec.name, STATUS_EXPECTED, attributes, pose=Pose2D(*loc.center), zone=place,
                room=loc.room, possession=Possession(ON_PLACEMENT, place),
                provenance=Provenance(PRIOR, None, from_file, note=note))
        for person in arena.people.values():
            # only the gender: posture, gesture and clothes are the scene's defaults, which the
            # robot believes once it has seen them (`person_seen`), not before
            attributes = {"gender": person.gender}
            if people_priors and person.present:
                self._items[person.name] = Item(
                    PERSON, person.name, STATUS_EXPECTED, attributes, zone=person.room, room=person.room,
                    provenance=Provenance(PRIOR, None, from_file, note="usual room"))
            else:
                self._items[person.name] = Item(PERSON, person.name, STATUS_UNKNOWN, attributes,
                                                provenance=Provenance(PRIOR, None, from_file))

    # ------------------------------------------------------------------ subscription

    def subscribe(self, callback: Subscriber) -> Callable[[], None]:
        """Call `callback(event)` for every later change; returns a function that unsubscribes."""
        with self._lock:
            self._subscribers.append(callback)

        def unsubscribe() -> None:
            with self._lock:
                if callback in self._subscribers:
                    self._subscribers.remove(callback)
        return unsubscribe

    def _emit(self, kind: str, name: str, before: Item | RobotState | None,
              after: Item | RobotState | None, time: float | None) -> BeliefEvent:
        self._seq += 1
        event = BeliefEvent(kind, name, before, after, time, self._seq)
        for callback in list(self._subscribers):
            try:
                callback(event)
            except Exception:  # a broken subscriber must not break the robot's beliefs
                log.exception("world model subscriber %r failed on %s", callback, kind)
        return event

    def _advance(self, time: float | None) -> None:
        if time is not None:
            if not isinstance(time, (int, float)) or isinstance(time, bool) or not math.isfinite(time):
                raise WorldModelError(f"time must be a finite number of seconds, not {time!r}")
            self._now = max(self._now, float(time))

    def _set(self, kind: str, item: Item, time: float | None) -> Item:
        before = self._items.get(item.name)
        if before == item:
            return item
        self._items[item.name] = item
        self._emit(kind, item.name, before, item, time)
        return item

    def _drop(self, kind: str, name: str, time: float | None) -> None:
        """Forget an item altogether (one the state gone back to does not have)."""
        before = self._items.pop(name, None)
        if before is not None:
            self._emit(kind, name, before, None, time)

    def _set_robot(self, kind: str, state: RobotState, time: float | None) -> RobotState:
        before = self._robot
        if before == state:
            return state
        self._robot = state
        self._emit(kind, ROBOT_ITEM, before, state, time)
        return state

    # ------------------------------------------------------------------ name checks

    def _object(self, name: str) -> Item:
        canon = self.arena.resolve(name)
        item = self._items.get(canon) if canon else None
        if item is None or item.type != OBJECT:
            raise WorldModelError(f"I know no object called '{name}'")
        return item

    def _place(self, name: str) -> tuple[str, str]:
        """(canonical place, its room) for a placement, beacon or room."""
        canon = self.arena.resolve(name)
        if canon in self.arena.locations:
            return canon, self.arena.locations[canon].room
        if canon in self.arena.rooms:
            return canon, canon
        raise WorldModelError(f"I know no place called '{name}'")

    def _person_name(self, name: str) -> str:
        canon = self.arena.resolve(name)
        if canon is not None and canon in self.arena.people:
            return canon
        if canon is not None:
            raise WorldModelError(f"'{name}' is a {self.arena.kind_of(name)}, not a person")
        # an unidentified person: a track id given by the people-finding skill
        track = "_".join(name.strip().lower().split())
        if not track:
            raise WorldModelError("a person needs a name or a track id")
        return track

    def _robot_pose(self, pose: Pose2D | None) -> Pose2D | None:
        return pose if pose is not None else self._robot.pose

    def _place_pose(self, place: str) -> Pose2D:
        if place in self.arena.locations:
            loc = self.arena.locations[place]
            return Pose2D(loc.center[0], loc.center[1], loc.yaw)
        return self.arena.rooms[place].stand_pose

    def _at(self, place: str | None) -> str:
        """"on the desk" / "in the kitchen", for reasons kept in `Item.doubt`."""
        if place in self.arena.locations:
            return f"on the {self.arena.display(place)}"
        return f"in the {self.arena.display(place or 'unknown place')}"

    def _record_perception(self, time: float, by: str, robot_pose: Pose2D | None, place: str | None,
                           obj: str | None = None, person: str | None = None, missing: str | None = None) -> None:
        last = self._last_perception
        if last is None or last.time != time or last.by != by:
            last = Perception(time, by, robot_pose, place)
        self._last_perception = replace(
            last,
            objects=last.objects + ((obj,) if obj and obj not in last.objects else ()),
            people=last.people + ((person,) if person and person not in last.people else ()),
            missing=last.missing + ((missing,) if missing and missing not in last.missing else ()))

    # ------------------------------------------------------------------ updates: objects

    @_keeps_clock_on_error
    def seen_at(self, obj: str, location: str, time: float, pose: Pose2D | None = None,
                by_skill: str = "find_objects", robot_pose: Pose2D | None = None) -> Item:
        """Perception saw `obj` at `location` (a placement or a room), optionally at `pose`."""
        with self._lock:
            self._advance(time)
            item = self._object(obj)
            place, room = self._place(location)
            rpose = self._robot_pose(robot_pose)
            on = Possession(ON_PLACEMENT, place) if place in self.arena.locations else None
            after = item.evolve(status=STATUS_SEEN, pose=pose or self._place_pose(place), grasp=None,
                                zone=place, room=room, possession=on, doubt=None,
                                provenance=Provenance(SEEN, time, by_skill, rpose))
            self._release_from_robot(item.name, time)
            self._record_perception(time, by_skill, rpose, place, obj=item.name)
            return self._set("seen", after, time)

    @_keeps_clock_on_error
    def perceived(self, place: str, time: float, objects: Iterable[str] = (), people: Iterable[str] = (),
                  by_skill: str = "find_objects", robot_pose: Pose2D | None = None) -> Perception:
        """One complete look at `place`: the objects and people it found (possibly none).
        Records the perception even when nothing was seen ("describe what you see")."""
        with self._lock:
            self._advance(time)
            canon, _room = self._place(place)
            rpose = self._robot_pose(robot_pose)
            self._last_perception = Perception(time, by_skill, rpose, canon)
            for obj in objects:
                self.seen_at(obj, canon, time, by_skill=by_skill, robot_pose=rpose)
            for person in people:
                self.person_seen(person, None, time, room=self.arena.room_of(canon), by_skill=by_skill,
                                 robot_pose=rpose)
            assert self._last_perception is not None
            return self._last_perception

    @_keeps_clock_on_error
    def not_found_at(self, obj: str, location: str, time: float, by_skill: str = "find_objects",
                     robot_pose: Pose2D | None = None) -> Item:
        """Perception looked for `obj` at `location` and did not see it. If the robot believed it
        was there, the belief is given up (status missing, kept as `last_known`)."""
        with self._lock:
            self._advance(time)
            item = self._object(obj)
            place, _room = self._place(location)
            rpose = self._robot_pose(robot_pose)
            self._record_perception(time, by_skill, rpose, place, missing=item.name)
            believed_here = item.zone == place or (place in self.arena.rooms and item.room == place
                                                   and item.status not in (STATUS_HELD, STATUS_GIVEN))
            if not believed_here:
                return item
            evidence = Provenance(NOT_FOUND, time, by_skill, rpose, note=f"looked at {place}")
            after = item.evolve(status=STATUS_MISSING, pose=None, zone=None, room=None, possession=None,
                                grasp=None, provenance=evidence,
                                last_known=LastKnown(item.zone, item.room, item.pose, item.provenance),
                                doubt=f"it was not {self._at(place)}, where I believed it was")
            return self._set("not_found", after, time)

    @_keeps_clock_on_error
    def taken(self, obj: str, time: float, by_skill: str = "grasp", hand: Hand | None = None) -> Item:
        """The robot grasped `obj` (with `hand`, when the grasp said which): it is now in that
        hand. Another object believed in that hand is not there any more (the hand was free
        to take this one), so it leaves the robot's hands; where it is, the robot does not know."""
        with self._lock:
            self._advance(time)
            item = self._object(obj)
            rpose = self._robot.pose
            after = item.evolve(status=STATUS_HELD, pose=rpose, grasp=str(hand) if hand else "gripper", zone=None,
                                room=self._robot.room, possession=Possession(HELD_BY_ROBOT, ROBOT_ITEM), doubt=None,
                                last_known=LastKnown(item.zone, item.room, item.pose, item.provenance),
                                provenance=Provenance(ACTED, time, by_skill, rpose, note="taken"))
            hands = {h: o for h, o in self._robot.hands.items() if o != item.name}
            gone = hands.get(hand) if hand is not None else None
            if hand is not None:
                hands[hand] = item.name
            holding = tuple(h for h in self._robot.holding if h not in (item.name, gone)) + (item.name,)
            if holding != self._robot.holding or hands != dict(self._robot.hands):
                self._set_robot("robot_holding", replace(self._robot, holding=holding, hands=hands, time=time), time)
            if gone is not None:
                self._lose_from_hand(gone, time)
            return self._set("taken", after, time)

    @_keeps_clock_on_error
    def placed_on(self, obj: str, location: str, time: float, by_skill: str = "release") -> Item:
        """The robot put `obj` down on `location`."""
        with self._lock:
            self._advance(time)
            item = self._object(obj)
            place, room = self._place(location)
            rpose = self._robot.pose
            on = Possession(ON_PLACEMENT, place) if place in self.arena.locations else None
            after = item.evolve(status=STATUS_SEEN, pose=self._place_pose(place), grasp=None, zone=place,
                                room=room, possession=on, doubt=None,
                                provenance=Provenance(ACTED, time, by_skill, rpose, note="placed"))
            self._release_from_robot(item.name, time)
            return self._set("placed", after, time)

    @_keeps_clock_on_error
    def handed_to(self, obj: str, person: str, time: float, by_skill: str = "release") -> Item:
        """The robot handed `obj` to `person` (a name or a track id, or "operator")."""
        with self._lock:
            self._advance(time)
            item = self._object(obj)
            who = OPERATOR if person.strip().lower() == OPERATOR else self._person_name(person)
            holder = self._items.get(who)
            rpose = self._robot.pose
            after = item.evolve(status=STATUS_GIVEN, grasp=None, zone=None,
                                room=(holder.room if holder and holder.room else self._robot.room),
                                pose=holder.pose if holder and holder.pose else rpose,
                                possession=Possession(HELD_BY_PERSON, who), doubt=None,
                                provenance=Provenance(ACTED, time, by_skill, rpose, note="handed over"))
            self._release_from_robot(item.name, time)
            return self._set("handed", after, time)

    @_keeps_clock_on_error
    def told_by_operator(self, name: str, location: str, time: float, by: str = "operator") -> Item:
        """Someone told the robot where an object or a person is. Recorded as expected (not
        confirmed); if it contradicts what the robot saw, the item carries a doubt."""
        with self._lock:
            self._advance(time)
            canon = self.arena.resolve(name)
            item = self._items.get(canon) if canon else None
            if item is None or item.type not in (OBJECT, PERSON):
                raise WorldModelError(f"I know no object or person called '{name}'")
            place, room = self._place(location)
            doubt = None
            if item.provenance.source == SEEN and item.zone not in (None, place):
                doubt = f"I saw it {self._at(item.zone)}"
            on = Possession(ON_PLACEMENT, place) if item.type == OBJECT and place in self.arena.locations else None
            after = item.evolve(status=STATUS_EXPECTED, zone=place, room=room, possession=on, grasp=None,
                                pose=self._place_pose(place) if item.type == OBJECT else None,
                                doubt=doubt, last_known=LastKnown(item.zone, item.room, item.pose, item.provenance),
                                provenance=Provenance(TOLD, time, by, self._robot.pose))
            if item.type == OBJECT:
                self._release_from_robot(item.name, time)
            return self._set("told", after, time)

    def _lose_from_hand(self, obj: str, time: float) -> None:
        """`obj` was believed in a hand that a grasp has just found free: it slipped out
        somewhere on the way, so it is missing (last known: in the robot's hand)."""
        item = self._items.get(obj)
        if item is None or item.status != STATUS_HELD:
            return
        after = item.evolve(status=STATUS_MISSING, pose=None, zone=None, room=None, possession=None, grasp=None,
                            last_known=LastKnown(item.zone, item.room, item.pose, item.provenance),
                            provenance=Provenance(ACTED, time, "grasp", self._robot.pose, note="not in my hand"),
                            doubt="it was not in my hand any more")
        self._set("not_found", after, time)

    def _release_from_robot(self, obj: str, time: float | None) -> None:
        if obj in self._robot.holding or obj in self._robot.hands.values():
            holding = tuple(h for h in self._robot.holding if h != obj)
            hands = {h: o for h, o in self._robot.hands.items() if o != obj}
            self._set_robot("robot_holding", replace(self._robot, holding=holding, hands=hands, time=time), time)

    # ------------------------------------------------------------------ updates: people

    @_keeps_clock_on_error
    def person_seen(self, name: str, pose: Pose2D | None, time: float, room: str | None = None,
                    by_skill: str = "find_people", robot_pose: Pose2D | None = None,
                    attributes: Mapping[str, str] | None = None, from_front: bool | None = None) -> Item:
        """Perception saw a person (a known name, or a track id for someone not recognised) at
        `pose` in `room` (derived from the pose when not given).

        `attributes` are what the look judged of them (posture, gesture, colour, garment; ""
        for not judged), each believed with its own evidence: this look, and whether the
        person faced the camera (`from_front`). Clothes judged from behind do not replace
        other clothes judged from the front (from behind they may be misjudged)."""
        with self._lock:
            self._advance(time)
            who = self._person_name(name)
            if room is None and pose is not None:
                room = self.arena.room_at(pose.point)
            if room is not None:
                canon_room = self.arena.resolve(room)
                if canon_room not in self.arena.rooms:
                    raise WorldModelError(f"I know no room called '{room}'")
                room = canon_room
            before = self._items.get(who)
            base = before or Item(PERSON, who, attributes={"identified": "no"})
            rpose = self._robot_pose(robot_pose)
            seen = Provenance(SEEN, time, by_skill, rpose)
            merged, evidence = self._judged(base, attributes or {}, seen, from_front)
            after = base.evolve(status=STATUS_SEEN, pose=pose, zone=room, room=room, attributes=merged,
                                evidence=evidence, doubt=None, provenance=seen)
            self._record_perception(time, by_skill, rpose, room, person=who)
            return self._set("person_seen", after, time)

    @staticmethod
    def _judged(base: Item, attributes: Mapping[str, str], seen: Provenance,
                from_front: bool | None) -> tuple[dict[str, str], dict[str, AttributeEvidence]]:
        """A person's attributes and their evidence after one look judged `attributes`."""
        merged, evidence = dict(base.attributes), dict(base.evidence)
        for key, value in attributes.items():
            if key in PERSON_ATTRIBUTES:
                value = "_".join(str(value).strip().lower().split())
            if not value:
                continue  # not judged: what the robot believed stays
            old = evidence.get(key)
            front = from_front
            if key in CLOTHES_ATTRIBUTES and old is not None and old.from_front:
                if merged.get(key) == value:
                    front = True  # seen so from the front before, and now again
                elif from_front is False:
                    continue
            merged[key] = value
            evidence[key] = AttributeEvidence(seen, front)
        return merged, evidence

    @_keeps_clock_on_error
    def person_named(self, track: str, name: str, time: float, by_skill: str = "learn_person",
                     robot_pose: Pose2D | None = None) -> Item:
        """The person seen as `track` (a track id: someone not recognised) told the robot their
        name, `name`: from now on they are that person. The track's sightings merge into the
        named person's belief (the newer sighting; each attribute with the newer evidence),
        the track is forgotten, and what referred to it (an object handed to them, a count,
        the last look) refers to the name. The name's evidence is the person's word (told)."""
        with self._lock:
            self._advance(time)
            who = self._person_name(name)
            if who == OPERATOR:
                raise WorldModelError("the operator is known already")
            seen_as = self._person_name(track) if track.strip() else who
            if seen_as != who and seen_as in self.arena.people:
                raise WorldModelError(f"'{track}' is a person I know, not someone to name")
            rpose = self._robot_pose(robot_pose)
            told = Provenance(TOLD, time, by_skill, rpose,
                              note=f"seen as {seen_as}" if seen_as != who else "told by the person")
            named = self._items.get(who) or Item(PERSON, who, provenance=told)
            tracked = self._items.get(seen_as) if seen_as != who else None
            if seen_as != who and tracked is None:
                raise WorldModelError(f"I have seen nobody as '{track}'")
            after = named
            if tracked is not None:
                if tracked.type != PERSON:
                    raise WorldModelError(f"'{track}' is no person")
                newer = (tracked.provenance.time or 0.0) >= (named.provenance.time or 0.0) or not named.known
                if newer:
                    after = named.evolve(status=tracked.status, pose=tracked.pose, zone=tracked.zone,
                                         room=tracked.room, provenance=tracked.provenance, doubt=tracked.doubt,
                                         last_known=tracked.last_known or named.last_known)
                attributes, evidence = dict(named.attributes), dict(named.evidence)
                for key, value in tracked.attributes.items():
                    mine, theirs = evidence.get(key), tracked.evidence.get(key)
                    if key not in attributes or (theirs is not None and (
                            mine is None or (theirs.provenance.time or 0.0) >= (mine.provenance.time or 0.0))):
                        attributes[key] = value
                        if theirs is not None:
                            evidence[key] = theirs
                after = after.evolve(attributes=attributes, evidence=evidence)
            attributes = {k: v for k, v in after.attributes.items() if k != "identified"}
            attributes["name"] = who
            after = after.evolve(attributes=attributes, evidence={**after.evidence, "name": AttributeEvidence(told)})
            result = self._set("person_named", after, time)
            if tracked is not None:
                self._drop("person_named", seen_as, time)
                self._rename_person(seen_as, who, time)
            return result

    def _rename_person(self, old: str, new: str, time: float) -> None:
        """What referred to the person seen as `old` now refers to `new`."""
        for item in list(self._items.values()):
            if item.possession is not None and item.possession.kind == HELD_BY_PERSON \
                    and item.possession.holder == old:
                self._set("person_named", item.evolve(possession=Possession(HELD_BY_PERSON, new)), time)
            elif item.type == COUNT and any(m.name == old for m in item.members):
                members = tuple(replace(m, name=new) if m.name == old else m for m in item.members)
                self._set("person_named", item.evolve(members=members), time)
        last = self._last_perception
        if last is not None and old in last.people:
            people = tuple(dict.fromkeys(new if p == old else p for p in last.people))
            self._last_perception = replace(last, people=people)

    @_keeps_clock_on_error
    def person_lost(self, name: str, time: float, by_skill: str = "follow") -> Item:
        """The robot lost sight of a person (following, guiding, tracking)."""
        with self._lock:
            self._advance(time)
            who = self._person_name(name)
            item = self._items.get(who)
            if item is None:
                raise WorldModelError(f"I know nothing about a person called '{name}'")
            after = item.evolve(status=STATUS_LOST, pose=None, zone=None, room=None,
                                last_known=LastKnown(item.zone, item.room, item.pose, item.provenance),
                                provenance=Provenance(LOST, time, by_skill, self._robot.pose))
            return self._set("person_lost", after, time)

    # ------------------------------------------------------------------ updates: counts

    def _counting(self, what: Counting) -> Counting:
        """`what` with canonical values (a category word resolved to its category)."""
        if what.kind == COUNTED_PEOPLE:
            return Counting.people(**{k: "_".join(v.strip().lower().split()) for k, v in what.filters.items()})
        if not what.category:
            return Counting.objects()
        category = self.arena.resolve(what.category)
        if category not in self.arena.categories:
            raise WorldModelError(f"I know no category of objects called '{what.category}'")
        return Counting.objects(category)

    @_keeps_clock_on_error
    def counted(self, place: str, what: Counting, seen: Iterable[Counted], time: float,
                by_skill: str = "count_objects", robot_pose: Pose2D | None = None) -> Item:
        """One look at `place` (a placement, or a room for people) counted `seen`, what `what`
        says. Looks from several viewpoints merge by position into one count record per
        (place, what): a thing within `SAME_OBJECT_M` (objects) or `SAME_PERSON_M` (people) of
        one counted before is that one, unless both have names and they differ; so the
        record's `num` is the total over the looks, each thing once."""
        with self._lock:
            self._advance(time)
            canon, room = self._place(place)
            what = self._counting(what)
            name = count_name(canon, what)
            before = self._items.get(name)
            radius = SAME_PERSON_M if what.kind == COUNTED_PEOPLE else SAME_OBJECT_M
            members = list(before.members) if before is not None else []
            matched: set[int] = set()
            for thing in seen:
                thing = replace(thing, time=time if thing.time is None else thing.time)
                same = [i for i, m in enumerate(members) if i not in matched and _same_thing(m, thing, radius)]
                if same:
                    i = min(same, key=lambda k: math.hypot(members[k].x - thing.x, members[k].y - thing.y))
                    members[i] = replace(thing, name=thing.name or members[i].name)
                else:
                    i = len(members)
                    members.append(thing)
                matched.add(i)
            views = int(before.attributes.get("views", "0")) + 1 if before is not None else 1
            rpose = self._robot_pose(robot_pose)
            after = Item(COUNT, name, STATUS_SEEN, {**what.to_attributes(), "views": str(views)}, zone=canon,
                         room=room, num=len(members), members=tuple(members),
                         provenance=Provenance(SEEN, time, by_skill, rpose,
                                               note=f"{views} look{'s' if views != 1 else ''}"))
            self._record_perception(time, by_skill, rpose, canon)
            for m in members:
                if m.name and m.time == time:
                    self._record_perception(time, by_skill, rpose, canon,
                                            obj=m.name if what.kind != COUNTED_PEOPLE else None,
                                            person=m.name if what.kind == COUNTED_PEOPLE else None)
            return self._set("counted", after, time)

    # ------------------------------------------------------------------ updates: the robot

    @_keeps_clock_on_error
    def set_robot_pose(self, pose: Pose2D, time: float, room: str | None = None) -> RobotState:
        """The robot's localisation reports `pose` (its belief, which may drift)."""
        with self._lock:
            self._advance(time)
            room = room if room is not None else self.arena.room_at(pose.point)
            if pose == self._robot.pose and room == self._robot.room:
                # standing still: localisation repeats itself; not a change of belief
                self._robot = replace(self._robot, time=time)
                return self._robot
            return self._set_robot("robot_pose", replace(self._robot, pose=pose, room=room, time=time), time)

    @_keeps_clock_on_error
    def remember_command_position(self, time: float, pose: Pose2D | None = None,
                                  room: str | None = None) -> RobotState:
        """Remember where the current command was given (default: where the robot is now), the
        thesis's `current_loc`, so "bring it to me" has a destination."""
        with self._lock:
            self._advance(time)
            where = pose if pose is not None else self._robot.pose
            if where is None:
                raise WorldModelError("the robot's pose is unknown, so there is no position to remember")
            room = room if room is not None else self.arena.room_at(where.point)
            state = replace(self._robot, command_pose=where, command_room=room, time=time)
            return self._set_robot("command_position", state, time)

    # ------------------------------------------------------------------ reads

    @property
    def now(self) -> float:
        """The latest simulated time any update carried."""
        with self._lock:
            return self._now

    @property
    def robot(self) -> RobotState:
        with self._lock:
            return self._robot

    @property
    def last_perception(self) -> Perception | None:
        with self._lock:
            return self._last_perception

    def item(self, name: str) -> Item | None:
        """The belief about a name (any alias, case), or None."""
        with self._lock:
            canon = self.arena.resolve(name)
            if canon is None:
                canon = "_".join(name.strip().lower().split())
            return self._items.get(canon)

    def items(self, type: str | None = None) -> list[Item]:
        """All items, or those of one type, in a stable order."""
        with self._lock:
            return [i for i in self._items.values() if type is None or i.type == type]

    def count(self, place: str, what: Counting) -> Item | None:
        """The count record of `what` at `place` (all looks merged), or None: never counted."""
        with self._lock:
            try:
                canon, _room = self._place(place)
                return self._items.get(count_name(canon, self._counting(what)))
            except WorldModelError:
                return None

    def counts(self, place: str | None = None) -> list[Item]:
        """Every count record, or those of one place."""
        with self._lock:
            canon = self.arena.resolve(place) if place is not None else None
            return [i for i in self._items.values() if i.type == COUNT and (place is None or i.zone == canon)]

    def looked_at(self, place: str) -> Provenance | None:
        """The latest evidence that the robot looked at `place` (a placement or room): a count
        there, an object seen there (then or before it moved) or looked for and not seen there,
        the last look; None when it never looked."""
        with self._lock:
            canon = self.arena.resolve(place)
            found: list[Provenance] = []
            for item in self._items.values():
                p, last = item.provenance, item.last_known
                if item.type == COUNT and item.zone == canon:
                    found.append(p)
                elif item.type == OBJECT:
                    if p.source == SEEN and item.zone == canon:
                        found.append(p)
                    elif p.source == NOT_FOUND and p.note == f"looked at {canon}":
                        found.append(p)
                    if last is not None and last.provenance.source == SEEN and last.zone == canon:
                        found.append(last.provenance)
            perception = self._last_perception
            if perception is not None and perception.place == canon:
                found.append(Provenance(SEEN, perception.time, perception.by, perception.robot_pose))
            return max(found, key=lambda p: p.time or 0.0, default=None)

    def new_track(self, prefix: str = "person") -> str:
        """A track id no belief has yet ("person_3"), for someone seen but not recognised."""
        with self._lock:
            n = 1
            while f"{prefix}_{n}" in self._items:
                n += 1
            return f"{prefix}_{n}"

    def pose_of(self, name: str) -> Pose2D | None:
        """Believed pose of a person, object, location or room ("current_loc": the remembered
        command position), or None when the robot does not know it."""
        with self._lock:
            if name.strip().lower() in (COMMAND_POSITION, "current loc"):
                return self._robot.command_pose
            item = self.item(name)
            if item is None:
                return None
            if item.type == OBJECT:
                if item.status == STATUS_HELD:
                    return self._robot.pose
                if item.status == STATUS_GIVEN and item.possession is not None:
                    holder = self._items.get(item.possession.holder)
                    if holder is not None and holder.pose is not None and holder.known:
                        return holder.pose
                    return item.pose
            if not item.known:
                return None
            return item.pose

    def location_of(self, obj: str) -> str | None:
        """The placement or room where an object (or person) is believed to be; None when it is
        unknown, missing, held by the robot or given to someone (see `item().possession`)."""
        with self._lock:
            item = self.item(obj)
            if item is None or not item.known or item.status in (STATUS_HELD, STATUS_GIVEN):
                return None
            return item.zone

    def stand_pose_of(self, name: str) -> Pose2D | None:
        """Where the robot should stand to deal with a thing: a location's stand pose, a room's
        stand pose, the stand pose of the placement an object is on, or for a person an approach
        spot facing them (`world_model.approach.approach_pose`: free and reachable on the map,
        0.8 m from them on the side the robot saw them from where that is free, and nearer
        them than anyone else the robot believes is around)."""
        with self._lock:
            canon = self.arena.resolve(name)
            if canon in self.arena.locations:
                return self.arena.locations[canon].stand_pose
            if canon in self.arena.rooms:
                return self.arena.rooms[canon].stand_pose
            item = self.item(name)
            if item is None or not item.known:
                return None
            if item.type == OBJECT and item.zone is not None:
                return self.stand_pose_of(item.zone)
            if item.type != PERSON or item.pose is None:
                return None
            person, others = item.pose, self._people_around(item.name)
        return approach.approach_pose(self.arena, person, others)

    def approach_poses_of(self, name: str) -> list[Pose2D]:
        """Every approach spot for a person the robot believes is somewhere, best first
        (`world_model.approach.approach_poses`; the first is `stand_pose_of`'s when there is
        one); [] for anyone else, or when no spot fits."""
        with self._lock:
            item = self.item(name)
            if item is None or not item.known or item.type != PERSON or item.pose is None:
                return []
            person, others = item.pose, self._people_around(item.name)
        return approach.approach_poses(self.arena, person, others)

    def _people_around(self, name: str) -> list[tuple[float, float]]:
        """Where everyone but ``name`` the robot believes is somewhere stands."""
        return [it.pose.point for it in self._items.values()
                if it.type == PERSON and it.name != name and it.known and it.pose is not None]

    # ------------------------------------------------------------------ forgetting

    def forget(self, time: float | None = None) -> None:
        """Drop everything learnt and go back to the arena's priors.

        For when the world was changed behind the robot's back on purpose (a
        test or an evaluation stages a new scene): beliefs from the last
        command would be wrong. The robot keeps its pose (localisation goes
        on) but holds nothing and remembers no command position. Every item
        that changes emits a "forgotten" event.
        """
        with self._lock:
            self._advance(time)
            fresh = WorldModel(self.arena, self._people_priors)
            for name in sorted(set(self._items) | set(fresh._items)):
                item = fresh._items.get(name)
                if item is not None:
                    self._set(FORGOTTEN, item, time)
                else:  # learnt, not a prior (an unidentified person seen): gone
                    self._drop(FORGOTTEN, name, time)
            self._set_robot(FORGOTTEN, RobotState(pose=self._robot.pose, room=self._robot.room,
                                                  time=self._robot.time), time)
            self._last_perception = None

    # ------------------------------------------------------------------ snapshot / restore

    def snapshot(self) -> WorldSnapshot:
        with self._lock:
            return WorldSnapshot(dict(self._items), self._robot, self._now, self._seq, self._last_perception)

    def restore(self, snapshot: WorldSnapshot) -> None:
        """Replace all beliefs by a snapshot's; emits a "restored" event for each changed item
        (with no ``after`` for an item the snapshot does not have)."""
        with self._lock:
            self._now = max(self._now, snapshot.time)
            for name in sorted(set(self._items) - set(snapshot.items)):
                self._drop(RESTORED, name, snapshot.time)
            for item in snapshot.items.values():
                self._set(RESTORED, item, snapshot.time)
            self._set_robot(RESTORED, snapshot.robot, snapshot.time)
            if snapshot.last_perception is not None:
                self._last_perception = snapshot.last_perception
            self._seq = max(self._seq, snapshot.seq)
