"""Writes a generated home as an arena file, in the shipped arenas' layout: one flow mapping a
line per entry, sections in `ARENA_FORMAT.md`'s order, metres and radians.

The text is a pure function of the plan, so the same seed gives the same bytes.
"""

from __future__ import annotations

import json
import re
from collections.abc import Iterable

from world_model.arena import Arena
from world_model.generate.furniture import Layout, Pose
from world_model.generate.population import Population
from world_model.generate.rooms import FloorPlan

_PLAIN = re.compile(r"[A-Za-z][A-Za-z0-9_ ]*")
#: Words YAML might read as something other than a string.
_SPECIAL = {"true", "false", "yes", "no", "on", "off", "null", "y", "n", "none"}


def text(value: str) -> str:
    """A string as a YAML scalar: plain when it is a simple phrase, else double-quoted."""
    if _PLAIN.fullmatch(value) and value.lower() not in _SPECIAL and not value.endswith(" "):
        return value
    return json.dumps(value)


def metres(mm: float) -> str:
    """Millimetres as metres, exactly (2325 -> "2.325")."""
    return repr(mm / 1000 + 0.0)


def number(value: float) -> str:
    return repr(float(value) + 0.0)


def point(p: tuple[float, float]) -> str:
    return f"[{metres(p[0])}, {metres(p[1])}]"


def pose(p: Pose) -> str:
    return f"[{metres(p.x)}, {metres(p.y)}, {number(p.yaw)}]"


def flow(fields: Iterable[tuple[str, str]]) -> str:
    return "{" + ", ".join(f"{k}: {v}" for k, v in fields) + "}"


def flow_list(items: Iterable[str]) -> str:
    return "[" + ", ".join(items) + "]"


def emit(name: str, command: str, plan: FloorPlan, layout: Layout, population: Population) -> str:
    """The arena file's text. `command` is the command line that makes it (for the header)."""
    words: Arena = population.vocabulary
    lines = [
        f"# A generated home ({command}).",
        "# Rooms, doors and furniture are drawn from the seed; the words (objects, categories,",
        f"# people, questions, robot facts) are those of {words.name}.",
        "#",
        "# Frame: x east, y north, metres; yaw in radians (0 east, 1.5708 north).",
        f"name: {text(name)}",
        "description: " + text(
            f"Generated home ({command}): {len(plan.rooms)} rooms, {len(layout.pieces)} pieces of "
            f"furniture, {len(population.people)} people; the vocabulary of {words.name}."),
        "",
        "rooms:",
    ]
    for room in plan.rooms:
        outline = flow_list(point(c) for c in room.rect.outline())
        lines.append(f"  {room.name}: " + flow([("outline", outline), ("stand_pose", pose(layout.room_stands[room.name]))]))
    lines += ["", "doors:"]
    for door in plan.doors:
        fields = [("between", flow_list(door.rooms)), ("center", point(door.center)),
                  ("width", metres(door.width))]
        if door.opens_at is not None:
            fields.append(("opens_at", number(door.opens_at)))
        if door.entrance:
            fields.append(("entrance", "true"))
        lines.append(f"  {door.name}: " + flow(fields))
    start = plan.start
    facing = {"east": 0.0, "north": 1.5708, "west": 3.1416, "south": -1.5708}[plan.start_facing]
    lines += [
        "", "robot:",
        f"  start: {pose(Pose(start[0], start[1], facing))}        # outside, in front of the entrance",
        f"  entrance_door: {plan.entrance.name}",
        f"  waiting_pose: {pose(population.waiting)}",
        f"  radius: {number(words.robot_radius)}",
        "", "operator:",
        f"  pose: {pose(population.operator)}        # facing the robot at its waiting pose",
        "", "robot_facts:",
    ]
    lines += [f"  {key}: {text(value)}" for key, value in words.robot_facts.items()]
    lines += ["", "locations:"]
    for room in plan.rooms:
        pieces = layout.in_room(room.name)
        if pieces:
            lines.append(f"  # {room.name}")
        for piece in pieces:
            width, depth = piece.size
            fields = [("room", room.name), ("center", point(piece.rect.center)),
                      ("size", f"[{metres(width)}, {metres(depth)}]"), ("height", metres(piece.height))]
            if piece.turned:
                fields.append(("yaw", "1.5708"))
            fields.append(("stand_pose", pose(piece.stand)))
            if piece.kind.placement:
                fields.append(("placement", "true"))
            if piece.kind.beacon:
                fields.append(("beacon", "true"))
            if piece.kind.beacon and not piece.kind.manipulable:
                fields.append(("manipulable", "false"))
            category = population.location_category.get(piece.name)
            if category is not None:
                fields.append(("category", category))
            if piece.kind.trash_bin:
                fields.append(("trash_bin", "true"))
            lines.append(f"  {piece.name}: " + flow(fields))
    lines += ["", "categories:"]
    for c, place in population.categories.items():
        fields = [("default_location", place)]
        cat = words.categories[c]
        fields += [(key, word) for key, word in (("singular", cat.singular), ("plural", cat.plural)) if word != c]
        lines.append(f"  {c}: " + flow(fields))
    lines += ["", "objects:"]
    for obj in population.objects:
        fields = [("category", obj.category), ("kind", obj.kind), ("shape", obj.shape),
                  ("size", flow_list(number(v) for v in obj.size))]
        if obj.start is not None:
            fields.append(("start", obj.start))
        fields.append(("mass", number(obj.mass)))
        lines.append(f"  {obj.name}: " + flow(fields))
    lines += ["", "people:"]
    for person in population.people:
        fields = [("gender", person.gender), ("room", person.room), ("pose", pose(person.pose))]
        if person.posture != "standing":
            fields.append(("posture", str(person.posture)))
        if person.gesture is not None:
            fields.append(("gesture", str(person.gesture)))
        if person.clothes is not None:
            fields.append(("clothes", flow([("colour", str(person.clothes.colour)),
                                            ("garment", str(person.clothes.garment))])))
        if person.arrives_at is not None:
            fields.append(("arrives_at", number(person.arrives_at)))
        if person.route:
            fields.append(("route", flow_list(point(p.point) for p in person.route)))
        if not person.present:
            fields.append(("present", "false"))
        lines.append(f"  {person.name}: " + flow(fields))
    lines += ["", "aliases:"]
    lines += [f"  {text(alias)}: {target}" for alias, target in population.aliases]
    lines += ["", "questions:"]
    for q in words.questions:
        lines += [f"- q: {text(q.text)}", f"  a: {text(q.answer)}"]
    return "\n".join(lines) + "\n"
