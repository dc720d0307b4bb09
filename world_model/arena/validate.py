"""The arena validator: cross-checks a structurally sound `Arena` (references between
entries, one meaning per name, and the geometry: furniture inside its room and apart, stand
poses and standing spots in free space, doors on walls and wide enough for the robot).

It works on the model alone, so an arena built in code is checked the same way as one read
from a file; `ArenaError` lives here because this is where problem lines are made and the
loader, which reports them, imports this module (never the other way).
"""

from __future__ import annotations

import math

from world_model import geometry
from world_model.arena.model import OUTSIDE, Arena, Location, PersonSpec, Room, canonical, normalize
from world_model.geometry import Point

#: This part's public names, which the package re-exports.
__all__ = ["DOOR_SLACK", "MAX_STAND_BEARING", "MAX_STAND_DISTANCE", "PERSON_RADIUS", "WALL_MARGIN", "ArenaError",
           "arena_problems", "validate_arena"]

#: Clearance kept from furniture and walls by a person's standing spot (a person's radius).
PERSON_RADIUS = 0.25
#: Furthest a stand pose may be from the furniture it serves (the arm must reach).
MAX_STAND_DISTANCE = 1.0
#: Largest angle between a stand pose's heading and the direction to its furniture.
MAX_STAND_BEARING = math.radians(30.0)
#: Gap furniture keeps from the wall line (half a wall's thickness).
WALL_MARGIN = 0.05
#: Width a door needs beyond the robot's diameter: on each side 0.05 m of wall (half its
#: thickness), the 0.03 m the simulator's planner keeps from obstacles, and 0.02 m to spare.
#: The planner and the reach check measure a door's way along its axis, not at grid cells, so
#: 0.16 m would pass wherever the door lies; the spare keeps a door of exactly the minimum off
#: the edge.
DOOR_SLACK = 0.2


class ArenaError(ValueError):
    """A bad arena file. The message names the file, the entry and the field of every problem;
    `problems` holds them one by one."""

    def __init__(self, source: str, problems: list[str]):
        self.source = source
        self.problems = list(problems)
        head = f"{source}: {len(problems)} problem(s) in the arena file"
        super().__init__(head + "".join(f"\n  {source}: {p}" for p in problems) if len(problems) > 1
                         else f"{source}: {problems[0]}")


def problem(entry: str, fieldname: str | None, message: str) -> str:
    """One problem line: the entry, the field if there is one, and what is wrong."""
    where = entry if fieldname is None else f"{entry}, field '{fieldname}'"
    return f"{where}: {message}"


def arena_problems(arena: Arena) -> list[str]:
    """Every problem the cross-checks find in `arena`, in the order they are checked."""
    validator = _Validator(arena)
    validator.run()
    return validator.problems


def validate_arena(arena: Arena) -> Arena:
    """`arena` itself if it passes the cross-checks; else raises `ArenaError` naming its source."""
    problems = arena_problems(arena)
    if problems:
        raise ArenaError(arena.source, problems)
    return arena


class _Validator:
    """Cross-checks a structurally sound arena: references, unique names, and the geometry
    (furniture inside its room and apart, stand poses and standing spots in free space)."""

    def __init__(self, arena: Arena):
        self.a = arena
        self.problems: list[str] = []

    def fail(self, entry: str, fieldname: str | None, message: str) -> None:
        self.problems.append(problem(entry, fieldname, message))

    def run(self) -> None:
        self.names()
        self.rooms()
        self.doors()
        self.locations()
        self.objects_and_categories()
        self.people()
        self.robot()
        self.aliases()

    def names(self) -> None:
        seen: dict[str, str] = {}
        groups = (("room", self.a.rooms), ("location", self.a.locations), ("object", self.a.objects),
                  ("category", self.a.categories), ("person", self.a.people), ("door", self.a.doors))
        for kind, names in groups:
            for name in names:
                if name == OUTSIDE:
                    self.fail(f"{kind} '{name}'", None, f"'{OUTSIDE}' is reserved for the world beyond the entrance")
                if name in seen:
                    self.fail(f"{kind} '{name}'", None, f"the name is already used by {seen[name]} '{name}'; "
                              "every name in an arena must denote one thing")
                else:
                    seen[name] = kind
        # a category's singular and plural name it too: no other thing may be called so
        said: dict[str, str] = {}
        for cat in self.a.categories.values():
            for key, word in (("singular", cat.singular), ("plural", cat.plural)):
                if word == cat.name:
                    continue
                if word == OUTSIDE:
                    self.fail(f"category '{cat.name}'", key, f"'{OUTSIDE}' is reserved for the world beyond the entrance")
                elif word in seen:
                    self.fail(f"category '{cat.name}'", key, f"'{word}' is already the name of {seen[word]} "
                              f"'{word}'; every name in an arena must denote one thing")
                elif said.get(word, cat.name) != cat.name:
                    self.fail(f"category '{cat.name}'", key, f"'{word}' already names category "
                              f"'{said[word]}'; every name in an arena must denote one thing")
                said.setdefault(word, cat.name)

    def rooms(self) -> None:
        rooms = list(self.a.rooms.values())
        for room in rooms:
            if geometry.polygon_area(room.outline) < 0.5:
                self.fail(f"room '{room.name}'", "outline", "encloses almost no area (under 0.5 m²)")
        for i, r1 in enumerate(rooms):
            for r2 in rooms[i + 1:]:
                if _interiors_overlap(r1.outline, r2.outline):
                    self.fail(f"room '{r2.name}'", "outline", f"overlaps room '{r1.name}'")

    def doors(self) -> None:
        for door in self.a.doors.values():
            entry = f"door '{door.name}'"
            for room_name in door.rooms:
                if room_name == OUTSIDE:
                    continue
                room = self.a.rooms.get(room_name)
                if room is None:
                    self.fail(entry, "between", f"leads to room '{room_name}', which the arena does not define")
                elif geometry.distance_to_outline(room.outline, door.center) > 0.05:
                    self.fail(entry, "center", f"({door.center[0]}, {door.center[1]}) is not on a wall of room '{room_name}'")
            if door.rooms[0] == door.rooms[1]:
                self.fail(entry, "between", "a door must join two different rooms")
            needed = 2 * self.a.robot_radius + DOOR_SLACK
            if door.width < needed - 1e-9:
                self.fail(entry, "width", f"{door.width:g} m is too narrow for the robot (radius "
                          f"{self.a.robot_radius:g} m needs at least {needed:.2f} m: its diameter + {DOOR_SLACK} m)")
            if door.is_entrance and door.name != self.a.entrance_door:
                self.fail(entry, "entrance", f"only the door robot.entrance_door names "
                          f"('{self.a.entrance_door}') is the entrance; drop 'entrance: true' here or name "
                          f"this door in robot.entrance_door")

    def locations(self) -> None:
        locs = list(self.a.locations.values())
        for loc in locs:
            entry = f"location '{loc.name}'"
            room = self.a.rooms.get(loc.room)
            if room is None:
                self.fail(entry, "room", f"is in room '{loc.room}', which the arena does not define")
                continue
            problem = self.footprint_problem(loc, room)
            if problem:
                self.fail(entry, "center", f"its footprint does not fit inside room '{loc.room}' ({problem})")
            if loc.manipulable and not loc.is_placement:
                self.fail(entry, "manipulable", "only a placement can be manipulable "
                          "(set 'placement: true' or drop 'manipulable: true')")
            self.stand_pose(entry, loc, room)
        for i, l1 in enumerate(locs):
            for l2 in locs[i + 1:]:
                if geometry.convex_overlap(l1.footprint, l2.footprint):
                    self.fail(f"location '{l2.name}'", "center", f"its footprint overlaps location '{l1.name}'")

    @staticmethod
    def footprint_problem(loc: Location, room: Room) -> str | None:
        """Why a piece's footprint is not inside its room at least `WALL_MARGIN` from the wall
        line (None if it is). Corners inside and away from the walls are enough in a convex
        room; the room's own corners are tested too, for a corner jutting into the piece."""
        for x, y in loc.footprint:
            if not room.contains((x, y)):
                return f"its corner ({x:.2f}, {y:.2f}) is outside the room"
            if geometry.distance_to_outline(room.outline, (x, y)) < WALL_MARGIN - 1e-9:
                return f"its corner ({x:.2f}, {y:.2f}) is closer than {WALL_MARGIN} m to the wall line"
        for x, y in room.outline:
            if geometry.distance_to_polygon(loc.footprint, (x, y)) < WALL_MARGIN - 1e-9:
                return f"the room's corner ({x:.2f}, {y:.2f}) is closer than {WALL_MARGIN} m to it"
        return None

    def stand_pose(self, entry: str, loc: Location, room: Room) -> None:
        pose = loc.stand_pose
        problem = self.free_space_problem(pose.point, self.a.robot_radius, room)
        if problem:
            self.fail(entry, "stand_pose", problem)
            return
        gap = geometry.distance_to_polygon(loc.footprint, pose.point)
        if gap > MAX_STAND_DISTANCE:
            self.fail(entry, "stand_pose", f"is {gap:.2f} m from the furniture, more than {MAX_STAND_DISTANCE} m")
        bearing = math.atan2(loc.center[1] - pose.y, loc.center[0] - pose.x)
        if geometry.angle_difference(bearing, pose.yaw) > MAX_STAND_BEARING:
            self.fail(entry, "stand_pose", f"does not face the furniture (yaw {pose.yaw:.2f} rad, "
                      f"the furniture is at bearing {bearing:.2f} rad)")

    def free_space_problem(self, point: Point, radius: float, room: Room) -> str | None:
        """Why a disc of `radius` at `point` is not in free space of `room` (None if it is)."""
        x, y = point
        if not room.contains(point):
            return f"({x}, {y}) is not inside room '{room.name}'"
        if geometry.distance_to_outline(room.outline, point) < radius:
            return f"({x}, {y}) is closer than {radius} m to a wall of room '{room.name}'"
        for other in self.a.locations.values():
            if geometry.distance_to_polygon(other.footprint, point) < radius:
                return f"({x}, {y}) is closer than {radius} m to location '{other.name}'"
        return None

    def objects_and_categories(self) -> None:
        for spec in self.a.objects.values():
            entry = f"object '{spec.name}'"
            if spec.start is not None:
                loc = self.a.locations.get(spec.start)
                if loc is None:
                    self.fail(entry, "start", f"starts on '{spec.start}', which is not a location of the arena")
                elif not loc.is_placement:
                    self.fail(entry, "start", f"starts on '{spec.start}', which is not a placement")
        for cat in self.a.categories.values():
            if cat.default_location is not None:
                loc = self.a.locations.get(cat.default_location)
                if loc is None or not loc.is_placement:
                    self.fail(f"category '{cat.name}'", "default_location",
                              f"'{cat.default_location}' is not a placement of the arena")
        bins = [loc for loc in self.a.locations.values() if loc.trash_bin]
        for loc in bins[1:]:
            self.fail(f"location '{loc.name}'", "trash_bin", f"location '{bins[0].name}' is already the "
                      "trash bin; an arena has at most one")
        for loc in bins:
            if not loc.is_placement or not loc.manipulable:
                self.fail(f"location '{loc.name}'", "trash_bin", "the trash bin is where things are put: it must "
                          "be a placement the robot may put objects on (placement: true, not manipulable: false)")
        for loc in self.a.locations.values():
            if loc.category is not None and loc.category not in self.a.categories:
                self.fail(f"location '{loc.name}'", "category",
                          f"category '{loc.category}' is not defined in section 'categories'")

    def people(self) -> None:
        present: list[PersonSpec] = []
        for person in self.a.people.values():
            entry = f"person '{person.name}'"
            room = self.a.rooms.get(person.room)
            if room is None:
                self.fail(entry, "room", f"is in room '{person.room}', which the arena does not define")
                continue
            problem = self.free_space_problem(person.pose.point, PERSON_RADIUS, room)
            if problem:
                self.fail(entry, "pose", problem)
            for i, step in enumerate(person.route, start=1):
                in_room = self.a.room_at(step.point)
                if in_room is None:
                    self.fail(entry, "route", f"step {i} ({step.x}, {step.y}) is not inside any room")
                    continue
                problem = self.free_space_problem(step.point, PERSON_RADIUS, self.a.rooms[in_room])
                if problem:
                    self.fail(entry, "route", f"step {i}: {problem}")
            if person.present:
                present.append(person)
        stands = [(f"the stand pose of location '{loc.name}'", loc.stand_pose) for loc in self.a.locations.values()]
        stands += [(f"the stand pose of room '{r.name}'", r.stand_pose) for r in self.a.rooms.values()]
        stands += [("the robot's waiting pose", self.a.waiting_pose), ("the operator", self.a.operator_pose)]
        clearance = PERSON_RADIUS + self.a.robot_radius
        for i, person in enumerate(present):
            for other in present[i + 1:]:
                gap = person.pose.distance_to(other.pose)
                if gap < 2 * PERSON_RADIUS - 1e-9:
                    self.fail(f"person '{other.name}'", "pose", f"stands on the spot of person '{person.name}' "
                              f"({gap:.2f} m apart; people in the scene stand at least {2 * PERSON_RADIUS} m apart)")
            for what, pose in stands:
                if person.pose.distance_to(pose) < clearance:
                    self.fail(f"person '{person.name}'", "pose", f"blocks {what} (closer than {clearance} m)")

    def robot(self) -> None:
        door = self.a.doors.get(self.a.entrance_door)
        if door is None:
            self.fail("robot", "entrance_door", f"'{self.a.entrance_door}' is not a door of the arena")
        elif OUTSIDE not in door.rooms:
            self.fail("robot", "entrance_door", f"door '{door.name}' does not lead to '{OUTSIDE}'")
        elif not door.is_entrance:
            # the loader marks it; an arena made in code must too (the simulator gives it a panel)
            self.fail(f"door '{door.name}'", "entrance", "robot.entrance_door names this door, "
                      "but it is not marked as the entrance (is_entrance)")
        for entry, key, pose, radius in (("robot", "waiting_pose", self.a.waiting_pose, self.a.robot_radius),
                                         ("operator", "pose", self.a.operator_pose, PERSON_RADIUS)):
            room_name = self.a.room_at(pose.point)
            if room_name is None:
                self.fail(entry, key, f"({pose.x}, {pose.y}) is not inside any room")
                continue
            problem = self.free_space_problem(pose.point, radius, self.a.rooms[room_name])
            if problem:
                self.fail(entry, key, problem)
        for room in self.a.rooms.values():
            problem = self.free_space_problem(room.stand_pose.point, self.a.robot_radius, room)
            if problem:
                self.fail(f"room '{room.name}'", "stand_pose", problem + " (give the room a 'stand_pose')")

    def aliases(self) -> None:
        names = set(self.a.all_names())
        normalized = {normalize(n) for n in names}
        category_words = {normalize(w): cat.name for cat in self.a.categories.values() for w in cat.words}
        for alias, target in self.a.aliases.items():
            entry = f"alias '{alias}'"
            if target in names:
                pass
            elif normalize(target) in self.a.aliases:
                self.fail(entry, "target", f"'{target}' is itself an alias (of "
                          f"'{self.a.aliases[normalize(target)]}'); an alias must name a canonical name")
            else:
                self.fail(entry, "target", f"'{target}' is not a name the arena defines")
            if alias in normalized and canonical(alias) != target:
                self.fail(entry, None, f"'{alias}' is already the name of something else")
            elif category_words.get(alias, target) != target:
                self.fail(entry, None, f"'{alias}' already names category '{category_words[alias]}' "
                          "(its singular or plural)")


def _interiors_overlap(a: tuple[Point, ...], b: tuple[Point, ...]) -> bool:
    """Rooms overlap if a point just inside one is inside the other, tested on a few samples
    (vertices nudged inward and the centroid): enough for apartment-like outlines."""
    for poly, other in ((a, b), (b, a)):
        cx, cy = geometry.centroid(poly)
        samples = [(cx, cy)] + [(x + (cx - x) * 0.02, y + (cy - y) * 0.02) for x, y in poly]
        for s in samples:
            if geometry.contains(poly, s) and geometry.contains(other, s) \
                    and geometry.distance_to_outline(other, s) > 1e-6:
                return True
    return False
