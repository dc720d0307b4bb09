"""The targeted faults made true in the scene: objects taken away or hidden behind a box,
people kept away (for a time or for a number of looks), boxes blocking a path, doors that
open late; and all of it undone again.

The `Faults` record says what a scenario asks for; these functions change the world to
match, relative to the sim time they run at, so a staging can apply them at any moment.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

from sim_bridge.scene import Scene
from world_model.arena import Arena
from world_model.geometry import Point

if TYPE_CHECKING:  # the simulation composes this module; only its type is needed here
    from sim_bridge.simulation import Simulation

#: The box of an `object_hidden` fault: its gap in front of the object's surface, its
#: thickness and its margin on each side of the object's silhouette (metres).
OCCLUDER_GAP = 0.1
OCCLUDER_THICKNESS = 0.03
OCCLUDER_MARGIN = 0.012


def apply_faults(sim: Simulation) -> None:
    """Make the targeted faults true in the scene (times relative to now)."""
    f = sim.faults
    for obj in f.object_absent:
        if obj in sim.scene.objects:
            sim.robot.detach_object(obj)
            sim.scene.remove_object(obj)
    for obj in f.object_hidden:
        hide_object(sim.scene, sim.arena, obj)
    for person, t in f.person_absent_until.items():
        if person in sim.scene.people:
            sim.scene.people[person].present_from = sim.now + t
    sim.looks_left.clear()
    for person, n in f.person_absent_looks.items():
        if person in sim.scene.people and n > 0:
            sim.looks_left[person] = n
            sim.walkers.pop(person, None)
            sim.scene.people[person].present_from = math.inf
    for i, block in enumerate(f.path_blocked):
        center: Point = (block.x, block.y)
        if block.at:
            pose = sim.place_pose(block.at)
            if pose is None:
                continue
            center = pose.point
        sim.scene.add_obstacle_box(f"blocked_{i}", center, block.size)
    for door, t in f.door_opens_at.items():
        if door in sim.scene.doors:
            sim.scene.doors[door].opens_at = sim.now + t
            sim.scene.doors[door].opened_at = None
    sim.scene.update_people(sim.now)
    sim.scene.update_doors(sim.now)


def hide_object(scene: Scene, arena: Arena, obj: str) -> None:
    """Put a narrow box right in front of an object, on the line of sight from its
    placement's stand pose: from the stand pose the object is hidden, from a step aside
    (about 0.4 m, the executor's lateral move) or another side of the furniture it shows."""
    loc_name = scene.location_of(obj)
    if loc_name is None:
        return
    loc = arena.locations[loc_name]
    (ox, oy, _), _ = scene.object_pose(obj)
    sp = loc.stand_pose
    d = math.hypot(sp.x - ox, sp.y - oy)
    if d < 1e-6:
        return
    ux, uy = (sp.x - ox) / d, (sp.y - oy) / d
    spec = scene.object_specs[obj]
    radius = max(spec.size[:2]) / 2
    # just wide enough to cover the object's silhouette from the stand pose (the shadow a
    # box at gap g casts grows by d / (d - g)), plus a margin for where the robot stops
    width = 2 * radius * d / (d - OCCLUDER_GAP) + 2 * OCCLUDER_MARGIN
    height = spec.size[2] + 0.25
    gap = radius + OCCLUDER_GAP
    cx, cy = ox + ux * gap, oy + uy * gap
    scene.add_occluder(f"occluder_{obj}", (cx, cy, loc.height + height / 2),
                       (OCCLUDER_THICKNESS, width, height), math.atan2(uy, ux))


def clear_faults(sim: Simulation) -> None:
    """No targeted fault any more: obstacles gone, belief true, people and doors on the
    arena's own times (from the last reset)."""
    with sim.lock:
        sim.faults.clear_targeted()
        sim.scene.clear_obstacles()
        sim.known_obstacles.clear()
        sim.localisation.clear()
        sim.looks_left.clear()
        for st in sim.scene.people.values():
            st.present_from = None if st.spec.arrives_at is None else sim.epoch + st.spec.arrives_at
        for name, door in sim.scene.doors.items():
            opens = sim.arena.doors[name].opens_at
            door.opens_at = sim.epoch if opens is None else sim.epoch + opens
        sim.scene.update_people(sim.now)
        sim.scene.update_doors(sim.now)
