"""Arm skills: move the arm, grasp (a fixed constraint once the gripper is at the object),
release (onto a placement, into a person's hand, or just let go).

The arm reaches by its analytic IK (`Robot.arm_solution`): the base turns in place to face
the target, the lift goes to its height, the arm extends to its distance; every joint moves at
its speed in sim time.
"""

from __future__ import annotations

import math

from sim_bridge.robot import ARM_EXTEND, ARM_LIFT, NAMED_ARM_POSES, BaseMotion, JointMotion
from sim_bridge.simulation import Simulation as Sim
from sim_bridge.simulation import SkillContext, SkillResult
from sim_bridge.skills.navigation import _nearest_on_polygon, _reason_of
from world_model.reasons import Reason

HANDOVER_RANGE = 1.6
ARM_TIMEOUT = 30.0


def _arm_result(sim: Sim, result: SkillResult) -> SkillResult:
    with sim.lock:
        x, y, z = sim.robot.gripper_point()
    result.data.update(x=x, y=y, z=z)
    return result


def _run(sim: Sim, ctx: SkillContext, *motions: BaseMotion | JointMotion) -> str:
    """Run motions one after another; the first status that is not "done" ends it."""
    for m in motions:
        status = sim.run_motion(m, ARM_TIMEOUT, ctx, check_collisions=False,
                                feedback=lambda: {"progress": 0.5})
        if status != "done":
            return status
    return "done"


def _reach_motions(sim: Sim, target: tuple[float, float, float]) -> list[BaseMotion | JointMotion] | None:
    sol = sim.robot.arm_solution(target)
    if sol is None:
        return None
    yaw, lift, ext = sol
    return [BaseMotion(final_yaw=yaw), JointMotion(targets={ARM_EXTEND: 0.0, ARM_LIFT: max(lift, 0.2)}),
            JointMotion(targets={ARM_EXTEND: ext})]


def _home(lift: float | None = None) -> list[BaseMotion | JointMotion]:
    home_lift, _ = NAMED_ARM_POSES["home"]
    return [JointMotion(targets={ARM_EXTEND: 0.0}), JointMotion(targets={ARM_LIFT: lift or home_lift})]


def _place_target(sim: Sim, location: str) -> tuple[float, float, float]:
    loc = sim.arena.locations[location]
    x, y, _ = sim.robot.base_pose()
    near = _nearest_on_polygon(loc.footprint, (x, y))
    cx, cy = loc.center
    d = math.dist(near, (cx, cy))
    inward = min(0.12, d)
    px = near[0] + (cx - near[0]) / max(d, 1e-6) * inward
    py = near[1] + (cy - near[1]) / max(d, 1e-6) * inward
    held = sim.robot.held
    half = sim.arena.objects[held].size[2] / 2 if held in sim.arena.objects else 0.05
    return (px, py, loc.height + half + 0.03)


def _handover_person(sim: Sim, person: str) -> tuple[str | None, str]:
    x, y, _ = sim.robot.base_pose()
    best = None
    for name, st in sim.scene.people.items():
        if not st.present(sim.now) or (person and name != person):
            continue
        d = math.hypot(st.pose.x - x, st.pose.y - y)
        if best is None or d < best[0]:
            best = (d, name)
    if best is None:
        return None, f"{person or 'nobody'} is not here"
    if best[0] > HANDOVER_RANGE:
        return None, f"{sim.arena.display(best[1])} is too far away ({best[0]:.1f} m)"
    return best[1], ""


def move_arm(sim: Sim, ctx: SkillContext, pose: str = "home", object_name: str = "", location: str = "",
             person: str = "") -> SkillResult:
    """Move the arm to a named pose, to an object, over a placement, or to present to a person."""
    pose = pose or "home"
    with sim.lock:
        if pose == "home":
            motions: list[BaseMotion | JointMotion] = _home()
        elif pose == "reach":
            name = sim.arena.resolve(object_name) if object_name else None
            if name is None or name not in sim.scene.objects or not sim.scene.object_in_scene(name):
                return _arm_result(sim, SkillResult.fail(Reason.NOT_FOUND, f"I see no {object_name or 'object'} to reach"))
            (ox, oy, oz), _ = sim.scene.object_pose(name)
            found = _reach_motions(sim, (ox, oy, oz))
            if found is None:
                return _arm_result(sim, SkillResult.fail(Reason.OUT_OF_REACH, f"the {sim.arena.display(name)} is out of "
                                                         "reach from here"))
            motions = found
        elif pose == "place":
            name = sim.arena.resolve(location) if location else None
            if name is None or name not in sim.arena.locations:
                return _arm_result(sim, SkillResult.fail(Reason.NOT_FOUND, f"I know no placement called {location!r}"))
            found = _reach_motions(sim, _place_target(sim, name))
            if found is None:
                return _arm_result(sim, SkillResult.fail(Reason.OUT_OF_REACH, f"the {sim.arena.display(name)} is out of "
                                                         "reach from here"))
            motions = found
        elif pose == "handover":
            who, why = _handover_person(sim, sim.arena.resolve(person) or person if person else "")
            if who is None:
                return _arm_result(sim, SkillResult.fail(Reason.OUT_OF_REACH, why))
            st = sim.scene.people[who]
            x, y, _ = sim.robot.base_pose()
            face = math.atan2(st.pose.y - y, st.pose.x - x)
            motions = [BaseMotion(final_yaw=face), JointMotion(targets={ARM_LIFT: st.hand_point()[2]}),
                       JointMotion(targets={ARM_EXTEND: 0.3})]
        else:
            return _arm_result(sim, SkillResult.fail(Reason.INVALID_GOAL, f"unknown arm pose {pose!r}; "
                                                     "known: home, reach, place, handover"))
    status = _run(sim, ctx, *motions)
    if status != "done":
        reason, text = _reason_of(status)
        return _arm_result(sim, SkillResult.fail(reason, f"arm motion {text}"))
    return _arm_result(sim, SkillResult.ok(f"arm at {pose}"))


def grasp(sim: Sim, ctx: SkillContext, object_name: str = "") -> SkillResult:
    """Reach the object if the gripper is not at it yet, close the gripper, lift and retract."""
    with sim.lock:
        name = sim.arena.resolve(object_name) if object_name else None
        if sim.robot.held is not None:
            if sim.robot.held == name:
                return SkillResult.ok(f"I already hold the {sim.arena.display(name)}", held_object=name)
            return SkillResult.fail(Reason.INVALID_GOAL, f"I already hold the {sim.arena.display(sim.robot.held)}",
                                    held_object=sim.robot.held)
        if name is None or name not in sim.scene.objects or not sim.scene.object_in_scene(name):
            return SkillResult.fail(Reason.NOT_FOUND, f"there is no {object_name or 'object'} here", held_object="")
        if name in sim.scene.held_by_person:
            return SkillResult.fail(Reason.OUT_OF_REACH, f"{sim.scene.held_by_person[name][0]} holds the "
                                    f"{sim.arena.display(name)}", held_object="")
        (ox, oy, oz), _ = sim.scene.object_pose(name)
        gx, gy, gz = sim.robot.gripper_point()
        motions: list[BaseMotion | JointMotion] = []
        if math.dist((gx, gy, gz), (ox, oy, oz)) > 0.05:
            found = _reach_motions(sim, (ox, oy, oz))
            if found is None:
                return SkillResult.fail(Reason.OUT_OF_REACH, f"the {sim.arena.display(name)} is out of reach from here",
                                        held_object="")
            motions = found
    status = _run(sim, ctx, *motions)
    if status != "done":
        reason, text = _reason_of(status)
        return SkillResult.fail(reason, f"reaching {text}", held_object="")
    with sim.lock:
        missed = sim.faults.attempt_fails("grasp_object")
        if not missed:
            sim.robot.attach(name, sim.scene.objects[name])
            sim.held_since = math.inf  # no slip while the grasp itself runs
        lift = sim.robot.joint(ARM_LIFT)
        slip = sim.faults.slip_for(name)
    status = _run(sim, ctx, JointMotion(targets={ARM_LIFT: lift + 0.05}))
    if slip is not None and slip.after <= 0 and not missed:
        with sim.lock:
            slip.times -= 1
            sim.robot.detach()
    carry_lift, carry_ext = NAMED_ARM_POSES["carry"]
    _run(sim, ctx, JointMotion(targets={ARM_EXTEND: carry_ext}), JointMotion(targets={ARM_LIFT: carry_lift}))
    sim.sleep(0.3, ctx)
    with sim.lock:
        held = sim.robot.held or ""
        sim.held_since = sim.now  # a slip's timer runs from the end of the grasp
    if missed:
        return SkillResult.fail(Reason.SLIPPED, f"the gripper closed but missed the {sim.arena.display(name)}",
                                held_object=held)
    if held != name:
        return SkillResult.fail(Reason.SLIPPED, f"the {sim.arena.display(name)} slipped out of the gripper",
                                held_object=held)
    if status != "done":
        reason, text = _reason_of(status)
        return SkillResult.fail(reason, f"lifting {text}", held_object=held)
    return SkillResult.ok(f"I hold the {sim.arena.display(name)}", held_object=held)


def release(sim: Sim, ctx: SkillContext, object_name: str = "", location: str = "", person: str = "") -> SkillResult:
    """Put the held object on a placement, hand it to a person, or let go where the arm is."""
    with sim.lock:
        held = sim.robot.held
        want = sim.arena.resolve(object_name) if object_name else held
        if held is None or (object_name and want != held):
            what = f"the {object_name}" if object_name else "anything"
            return SkillResult.fail(Reason.NOT_HOLDING, f"I am not holding {what}", landed_on="")
        if location:
            loc = sim.arena.resolve(location)
            if loc is None or loc not in sim.arena.locations:
                return SkillResult.fail(Reason.NOT_FOUND, f"I know no placement called {location!r}", landed_on="")
            found = _reach_motions(sim, _place_target(sim, loc))
            if found is None:
                return SkillResult.fail(Reason.OUT_OF_REACH, f"the {sim.arena.display(loc)} is out of reach from here",
                                        landed_on="")
            if sim.faults.attempt_fails("place_object"):
                return SkillResult.fail(Reason.OUT_OF_REACH, f"I found no free spot on the {sim.arena.display(loc)}",
                                        landed_on="")
            motions = found
            who = None
        elif person:
            who, why = _handover_person(sim, sim.arena.resolve(person) or person)
            if who is None:
                return SkillResult.fail(Reason.OUT_OF_REACH, why, landed_on="")
            if sim.faults.attempt_fails("place_object"):
                return SkillResult.fail(Reason.OUT_OF_REACH, f"{sim.arena.display(who)} could not take it", landed_on="")
            st = sim.scene.people[who]
            x, y, _ = sim.robot.base_pose()
            face = math.atan2(st.pose.y - y, st.pose.x - x)
            motions = [BaseMotion(final_yaw=face), JointMotion(targets={ARM_LIFT: st.hand_point()[2]}),
                       JointMotion(targets={ARM_EXTEND: 0.3})]
        else:
            motions, who = [], None
    status = _run(sim, ctx, *motions)
    if status != "done":
        reason, text = _reason_of(status)
        return SkillResult.fail(reason, f"moving the arm {text}", landed_on="")
    with sim.lock:
        obj = sim.robot.detach()
        if obj is None:
            return SkillResult.fail(Reason.NOT_HOLDING, "the object had slipped out of the gripper", landed_on="")
        if who is not None:
            sim.scene.give_to_person(obj, who)
    sim.sleep(1.0, ctx)
    _run(sim, ctx, *_home())
    with sim.lock:
        if who is not None:
            return SkillResult.ok(f"handed the {sim.arena.display(obj)} to {sim.arena.display(who)}", landed_on=who)
        landed = sim.scene.location_of(obj) or "floor"
    if location and landed != sim.arena.resolve(location):
        return SkillResult.fail(Reason.SLIPPED, f"the {sim.arena.display(obj)} fell onto the {sim.arena.display(landed)}",
                                landed_on=landed)
    return SkillResult.ok(f"put the {sim.arena.display(obj)} on the {sim.arena.display(landed)}", landed_on=landed)
