"""The static map of an arena, as rerun archetypes.

Read from the world model's arena dataclasses (duck-typed: any object with
the fields of `docs/arena-api.md`), so the trace shows the rooms as outlines,
the furniture as boxes of its real height and yaw, the doors, and the
objects' and people's start places as labelled points. Logged once, static.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import rerun as rr

from gpsr_smach.tracing import entity_paths as ep

ROOM_COLOR = (120, 120, 120)
FURNITURE_COLOR = (160, 110, 60)
DOOR_COLOR = (40, 160, 40)
OBJECT_COLOR = (230, 60, 60)
PERSON_COLOR = (60, 90, 230)
#: Height at which object points are drawn when their placement has no height.
DEFAULT_TABLE_HEIGHT = 0.75
PERSON_HEIGHT = 1.0


@dataclass(frozen=True)
class MapLayer:
    """One static entity of the map: its path and what is logged there."""

    path: str
    archetype: Any


def _display(name: str) -> str:
    return name.replace("_", " ")


def arena_layers(arena: Any) -> list[MapLayer]:
    """The map layers of `arena` (empty layers are left out)."""
    layers: list[MapLayer] = []
    rooms = list(getattr(arena, "rooms", {}).values())
    if rooms:
        strips = [[(float(x), float(y), 0.0) for x, y in [*r.outline, r.outline[0]]] for r in rooms]
        layers.append(MapLayer(ep.MAP_ROOMS, rr.LineStrips3D(
            strips, labels=[_display(r.name) for r in rooms], colors=ROOM_COLOR)))
    locations = list(getattr(arena, "locations", {}).values())
    if locations:
        layers.append(MapLayer(ep.MAP_FURNITURE, rr.Boxes3D(
            centers=[(loc.center[0], loc.center[1], loc.height / 2) for loc in locations],
            half_sizes=[(loc.size[0] / 2, loc.size[1] / 2, max(loc.height, 0.01) / 2)
                        for loc in locations],
            rotation_axis_angles=[rr.RotationAxisAngle(axis=(0, 0, 1), radians=float(loc.yaw))
                                  for loc in locations],
            labels=[_display(loc.name) for loc in locations], colors=FURNITURE_COLOR)))
    doors = list(getattr(arena, "doors", {}).values())
    if doors:
        layers.append(MapLayer(ep.MAP_DOORS, rr.Points3D(
            [(d.center[0], d.center[1], 0.0) for d in doors],
            labels=[_display(d.name) for d in doors], colors=DOOR_COLOR, radii=0.08)))
    objects = [(o.name, arena.locations[o.start]) for o in getattr(arena, "objects", {}).values()
               if getattr(o, "start", None) in getattr(arena, "locations", {})]
    if objects:
        layers.append(MapLayer(ep.MAP_OBJECTS, rr.Points3D(
            [(loc.center[0], loc.center[1], loc.height or DEFAULT_TABLE_HEIGHT) for _, loc in objects],
            labels=[_display(name) for name, _ in objects], colors=OBJECT_COLOR, radii=0.04)))
    people = [p for p in getattr(arena, "people", {}).values() if getattr(p, "present", True)]
    if people:
        layers.append(MapLayer(ep.MAP_PEOPLE, rr.Points3D(
            [(p.pose.x, p.pose.y, PERSON_HEIGHT) for p in people],
            labels=[_display(p.name) for p in people], colors=PERSON_COLOR, radii=0.12)))
    return layers
