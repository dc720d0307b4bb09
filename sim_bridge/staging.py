"""Staging: the scene back to the arena's start (`reset`), or objects, people, faults,
scripts and the robot put where a scenario or a demo command needs them (`stage`).

Plain functions of the whole simulation, since a staging touches every part of it (robot,
scene, faults, belief, walkers, speech); each bad entry is reported and skipped, the others
still apply, so one typo in a scenario does not leave the world half-built.
"""

from __future__ import annotations

import math
import zlib
from dataclasses import replace
from typing import TYPE_CHECKING, Any

import pybullet as pb

from sim_bridge import bodies
from sim_bridge.people_motion import GuideStyle
from sim_bridge.person_staging import PersonStaging
from sim_bridge.robot import ARM_EXTEND, ARM_LIFT, HEAD_PAN, HEAD_TILT, NAMED_ARM_POSES
from sim_bridge.scenario import Staging
from sim_bridge.scene import PERSON_RADIUS
from world_model import standing
from world_model.arena import Pose2D
from world_model.attributes import Gesture

if TYPE_CHECKING:  # the simulation composes this module; only its type is needed here
    from sim_bridge.simulation import Simulation


def reset(sim: Simulation) -> None:
    """Back to the arena's start: robot, objects, people, doors; faults' effects re-applied."""
    with sim.lock:
        sim.epoch = sim.now
        sim.robot.motion = None
        sim.robot.head_motion = None
        sim.robot.detach_all()
        s = sim.arena.robot_start
        sim.robot.set_base_pose(s.x, s.y, s.yaw)
        sim.robot.set_joint(ARM_LIFT, NAMED_ARM_POSES["home"][0])
        sim.robot.set_joint(ARM_EXTEND, 0.0)
        sim.robot.set_joint(HEAD_PAN, 0.0)
        sim.robot.set_joint(HEAD_TILT, 0.0)
        sim.localisation.clear()
        sim.known_obstacles.clear()
        sim.walkers.clear()
        sim.people_motion.guide_styles.clear()
        sim.people_motion.after_met.clear()
        sim.faces.reset(sim.arena)
        for name in sim.scene.objects:
            sim.scene.remove_object(name)
        for name, spec in sim.arena.objects.items():
            if spec.start is not None and spec.start in sim.arena.locations:
                sim.scene.place_object(name, spec.start)
        for name, st in sim.scene.people.items():
            st.absent = not st.spec.present
            st.present_from = None if st.spec.arrives_at is None else sim.epoch + st.spec.arrives_at
            st.route = st.spec.route
            sim.scene.restore_looks(name)
            sim.scene.pose_person(name, st.spec.pose)
        sim.scene.restart_waves()
        sim.scene.update_people(sim.now)
        for name, door in sim.scene.doors.items():
            door_spec = sim.arena.doors[name]
            door.opened_at = None
            door.opens_at = None if door_spec.opens_at is None else sim.epoch + door_spec.opens_at
            if door.body is not None and door_spec.opens_at is None:
                door.opens_at = sim.epoch  # a panel of a door without opening time stands open
        sim.scene.clear_obstacles()
        sim.conversation.forget()
        sim.set_scripts(sim.scripts_raw)
        sim.apply_faults()
        sim.scene.update_doors(sim.now)
        _settle(sim)


def stage(sim: Simulation, staging: Staging, faults: dict[str, Any] | None = None,
          clear_faults: bool = False, scripts: dict[str, Any] | None = None) -> list[str]:
    """Apply a staging: reset, clear faults, objects, people, faults, scripts, robot place.
    Returns the problems (nothing changes for a bad entry; the others still apply)."""
    problems: list[str] = []
    with sim.lock:
        if clear_faults:
            sim.clear_faults()
        if scripts is not None:
            sim.scripts_raw = scripts
        if staging.reset:
            sim.reset()
        for obj, where in staging.objects.items():
            problems += _stage_object(sim, obj, where)
        for person, entry in staging.person_stagings().items():
            problems += _stage_person(sim, person, entry)
        if faults:
            sim.faults.apply(faults)
            sim.apply_faults()
        if scripts is not None and not staging.reset:
            sim.set_scripts(scripts)
        if staging.robot:
            pose = sim.place_pose(staging.robot)
            if pose is None:
                problems.append(f"robot: unknown place {staging.robot!r}")
            else:
                sim.robot.set_base_pose(pose.x, pose.y, pose.yaw)
                sim.localisation.clear()
        _settle(sim)
    return problems


#: How many of its room's spots nearest a boxed-in piece a person staged at it may take.
NEAREST_ROOM_SPOTS = 3


def person_spot(sim: Simulation, person: str, where: str, look: bodies.Look | None = None) -> Pose2D | None:
    """Where a person stands when staged at a place: their own spot if it is in that room;
    else one of the spots where a person plausibly stands there (`world_model.standing`),
    picked by a stable hash of person and place (the same every run, but not the same spot
    for everyone, so evaluations exercise the search), the next one along when someone
    already stands there or where an arm their gesture holds out (in ``look``, else the one
    they have) would go into a wall, a piece of furniture or another person (a referee does
    not stage someone pointing into the wall; the body would show the arm inside it); at a
    piece where nobody fits, one of its room's spots nearest it; where nothing fits at all,
    ahead of its stand pose, moved to free space."""
    spec = sim.scene.people[person].spec
    look = look or sim.scene.looks[person]
    canon = sim.arena.resolve(where) or where
    if canon in sim.arena.rooms and spec.room == canon:
        return spec.pose
    pose = sim.place_pose(where)
    if pose is None:
        return None
    if canon in sim.arena.locations or canon in sim.arena.rooms:
        spots = standing.spots_at(sim.arena, canon)
        if not spots and canon in sim.arena.locations:
            # a piece boxed in so that nobody fits beside it: the spots of its room nearest it
            # (the search at it looks at its room's spots then)
            piece = sim.arena.locations[canon]
            near = sorted(standing.spots_at(sim.arena, piece.room), key=lambda s: math.dist(s.point, piece.center))
            spots = tuple(near[:NEAREST_ROOM_SPOTS])
        if spots:
            # crc32, not hash(): Python salts str hashes per process
            first = zlib.crc32(f"{person}@{canon}".encode()) % len(spots)
            others = [st.pose.point for name, st in sim.scene.people.items()
                      if name != person and st.present(sim.now)]
            order = spots[first:] + spots[:first]
            free = [s for s in order if all(math.dist(s.point, o) >= standing.PEOPLE_GAP for o in others)]
            return next((s for s in free if arms_clear(sim, person, s, look)), free[0] if free else order[0])
        sp = pose
        ahead = 1.2 if canon in sim.arena.rooms else 0.9
        side = 0.0 if canon in sim.arena.rooms else 0.7
        px = sp.x + ahead * math.cos(sp.yaw) - side * math.sin(sp.yaw)
        py = sp.y + ahead * math.sin(sp.yaw) + side * math.cos(sp.yaw)
        grid = sim.static_grid.with_obstacles(sim.scene.door_obstacles(sim.now))
        spot = grid.nearest_free((px, py), PERSON_RADIUS + 0.05, 1.5) or (px, py)
        return Pose2D(spot[0], spot[1], math.atan2(sp.y - spot[1], sp.x - spot[0]))
    return pose


#: How far past the hand (m) an arm held out keeps clear: the arm's half breadth and a little.
ARM_CLEARANCE = 0.07


def arms_clear(sim: Simulation, person: str, pose: Pose2D, look: bodies.Look) -> bool:
    """Whether the arms ``look``'s gesture holds out (through the whole of a wave) run free
    of everything solid in the scene (walls, furniture, other people) with the person on
    ``pose``: a ray along each upper arm and forearm, on to `ARM_CLEARANCE` past the hand."""
    swings = (-bodies.WAVE_SWING, 0.0, bodies.WAVE_SWING) if look.gesture is Gesture.WAVING else (0.0,)
    starts: list[tuple[float, float, float]] = []
    ends: list[tuple[float, float, float]] = []
    for swing in swings:
        for shoulder, elbow, hand in bodies.arm_segments(pose, look.posture, look.gesture, swing).values():
            length = math.dist(elbow, hand)
            past = tuple(h + (h - e) * ARM_CLEARANCE / length for h, e in zip(hand, elbow, strict=True))
            starts += [shoulder, elbow]
            ends += [elbow, (past[0], past[1], past[2])]
    if not starts:
        return True
    own = {sim.scene.people[person].body, sim.robot.body, -1}
    hits = pb.rayTestBatch(starts, ends, physicsClientId=sim.client)
    return all(hit[0] in own for hit in hits)


def _settle(sim: Simulation) -> None:
    for _ in range(30):
        pb.stepSimulation(physicsClientId=sim.client)


def _stage_object(sim: Simulation, obj: str, where: str) -> list[str]:
    name = sim.arena.resolve(obj)
    if name is None or name not in sim.scene.objects:
        return [f"objects: unknown object {obj!r}"]
    sim.robot.detach_object(name)
    if where == "absent":
        sim.scene.remove_object(name)
        return []
    if where == "robot":  # into a free hand (the right first), the arm in its carry pose
        hand = sim.robot.free_hand()
        if hand is None:
            held = ", ".join(sim.robot.holding().values())
            return [f"objects.{obj}: both of the robot's hands are full ({held})"]
        sim.robot.set_joint(ARM_LIFT, NAMED_ARM_POSES["carry"][0])
        sim.robot.set_joint(ARM_EXTEND, NAMED_ARM_POSES["carry"][1])
        hx, hy, hz = sim.robot.hand_point(hand)
        sim.scene.release_from_person(name)
        pb.changeDynamics(sim.scene.objects[name], -1, mass=sim.arena.objects[name].mass,
                          physicsClientId=sim.client)
        pb.resetBasePositionAndOrientation(sim.scene.objects[name], (hx, hy, hz), (0, 0, 0, 1),
                                           physicsClientId=sim.client)
        sim.robot.attach(hand, name, sim.scene.objects[name], since=sim.now)
        return []
    if where in sim.scene.people:
        sim.scene.give_to_person(name, where)
        return []
    place = sim.arena.resolve(where)
    if place is None or place not in sim.arena.locations:
        return [f"objects.{obj}: unknown placement {where!r}"]
    if not sim.scene.place_object(name, place):
        return [f"objects.{obj}: no room left on {where}"]
    return []


def _stage_person(sim: Simulation, person: str, entry: PersonStaging) -> list[str]:
    """Put a person at a place (`at`; "" keeps them where they are), then how they look,
    whether the robot knows their face, how they walk when guided."""
    name = sim.arena.resolve(person)
    if name is None or name not in sim.scene.people:
        return [f"people: unknown person {person!r}"]
    st = sim.scene.people[name]
    sim.walkers.pop(name, None)
    where = entry.at
    if where == "absent":
        st.absent = True
        sim.scene.update_people(sim.now)
    elif where:
        look = sim.scene.looks[name]
        if entry.posture is not None:
            look = replace(look, posture=entry.posture)
        if entry.gesture is not None:
            look = replace(look, gesture=entry.gesture if isinstance(entry.gesture, Gesture) else None)
        pose = sim.person_spot(name, where, look)
        if pose is None:
            return [f"people.{person}: unknown place {where!r}"]
        st.absent = False
        st.present_from = None
        sim.scene.pose_person(name, pose)
    if entry.posture is not None or entry.gesture is not None or entry.clothes is not None:
        sim.scene.set_person_looks(name, posture=entry.posture, gesture=entry.gesture, clothes=entry.clothes)
    if entry.known is True:
        sim.faces.learn(name, name)
    elif entry.known is False:
        sim.faces.forget(name)
    if entry.guided_style:
        old = sim.people_motion.guide_styles.get(name, GuideStyle())
        sim.people_motion.guide_styles[name] = GuideStyle(
            entry.pace if entry.pace is not None else old.pace,
            entry.stops_after if entry.stops_after is not None else old.stops_after)
    if entry.after_met is not None:
        if sim.resolve_place(entry.after_met)[0] is None:
            return [f"people.{person}.after_met: unknown place {entry.after_met!r}"]
        sim.people_motion.after_met[name] = entry.after_met
    sim.scene.update_people(sim.now)
    return []


