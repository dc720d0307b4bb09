"""What a command left unsaid, and how the robot settles it at run time (RoboCup 2016 GPSR
Category III): a category instead of an object ("find a snacks in the kitchen": the first
one it sees is the one it takes), a room instead of a placement ("put it in the kitchen": a
placement of the room it chooses), and a `Marker` word ("guide Noah to the room": the
operator is asked which one).

Plain functions over the arena and the beliefs: the subtask builders call them when their
states run, and what they settle travels in the plan's userdata (`PlanKey.CHOSEN`: the
object chosen for a category word, the placement chosen for a room; `PlanKey.TOLD`: what
the operator named for a marker word).
"""

from __future__ import annotations

import re
from collections.abc import Mapping

from interpretation.actions import Marker, is_marker
from world_model.arena import Arena
from world_model.world import WorldModel

__all__ = ["Marker", "category_of", "category_zone", "chosen_object", "heard_name", "is_marker",
           "names_said", "placement_for", "told_name"]


def category_of(arena: Arena, word: str | None) -> str | None:
    """The category ``word`` names (its canonical name), or None for anything else."""
    canon = arena.resolve(word or "")
    return canon if canon is not None and canon in arena.categories else None


def category_zone(world: WorldModel, category: str) -> str | None:
    """Where to look for an object of ``category`` when the command names no place: the
    category's usual placement, else where the beliefs put any object of it (in the arena's
    order); None when nothing is known (the robot then asks)."""
    arena = world.arena
    spec = arena.categories.get(category)
    if spec is None:
        return None
    if spec.default_location:
        return spec.default_location
    for obj in spec.objects:
        zone = world.location_of(obj)
        if zone:
            return zone
    return None


def placement_for(arena: Arena, room: str, what: str | None) -> str | None:
    """The placement of ``room`` the robot puts ``what`` (an object, or a category word) on:
    the placement where its category usually is when that is in the room (the category's
    ``default_location``, else a placement of the category), else the room's first placement
    by name; trash bins and pieces the arm cannot work on are left out. None for a room with
    no placement."""
    here = sorted(name for name, loc in arena.locations.items()
                  if loc.room == room and loc.is_placement and loc.manipulable and not loc.trash_bin)
    if not here:
        return None
    spec = arena.objects.get(arena.resolve(what or "") or "")
    category = spec.category if spec is not None else category_of(arena, what)
    if category is not None:
        usual = arena.categories[category].default_location
        if usual in here:
            return usual
        for name in here:
            if arena.locations[name].category == category:
                return name
    return here[0]


def chosen_object(world: WorldModel, chosen: Mapping[str, str] | None, word: str | None) -> str | None:
    """The object a task's ``word`` stands for: the object it names; for a category, the one
    an earlier find of the plan chose for it (``chosen``), else one of that category the robot
    holds (taken before the plan); None when there is none."""
    arena = world.arena
    category = category_of(arena, word)
    if category is None:
        return arena.resolve(word or "") or word or None
    picked = (chosen or {}).get(category)
    if picked:
        return str(picked)
    return next((held for held in world.robot.holding
                 if held in arena.objects and arena.objects[held].category == category), None)


def told_name(told: Mapping[str, str] | None, word: str | None) -> str | None:
    """What the operator named for the marker ``word`` (`PlanKey.TOLD`), or None."""
    name = (told or {}).get(word or "")
    return str(name) if name else None


def names_said(arena: Arena, text: str) -> list[tuple[str, str, int]]:
    """The arena names said in ``text`` as (name, noun type, word position), the longest
    wording first ("the living room": living_room before any one-word name in it)."""
    words = re.findall(r"[a-z0-9']+", text.lower())
    found: list[tuple[str, str, int]] = []
    for n in (3, 2, 1):
        for i in range(len(words) - n + 1):
            name = arena.resolve(" ".join(words[i:i + n]))
            kind = arena.kind_of(name) if name is not None else None
            if name is not None and kind is not None:
                found.append((name, kind, i))
    return found


def heard_name(arena: Arena, text: str, kind: str) -> str | None:
    """The arena name of noun type ``kind`` (``room``: see `Marker`) said in ``text``, the
    longest wording first ("the living room" -> living_room); None when none is said."""
    return next((name for name, said, _ in names_said(arena, text) if said == kind), None)
