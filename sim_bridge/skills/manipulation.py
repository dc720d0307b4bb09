"""Arm skills: move the arm, grasp (a fixed constraint once a hand is at the object),
release (onto a placement, into a person's hand, or just let go).

The robot has two hands, each holding one object (`Robot.grips`): a grasp uses the hand its
goal names, else a free one (the right first), and fails when both are full; a release uses
the hand that holds the named object. Results say which hand acted (`hand`) and what each
hand holds after it (`held_left`, `held_right`).

The arm reaches by its analytic IK (`Robot.arm_solution`): the base turns in place so that
the hand faces the target, the lift goes to its height, the arm extends to its distance;
every joint moves at its speed in sim time.
"""

from __future__ import annotations

import math
from typing import Any

from sim_bridge.robot import ARM_EXTEND, ARM_LIFT, NAMED_ARM_POSES, BaseMotion, JointMotion
from sim_bridge.simulation import Simulation as Sim
from sim_bridge.simulation import SkillContext, SkillResult
from sim_bridge.skills.navigation import _nearest_on_polygon, _reason_of
from world_model.hands import GRASP_ORDER, Hand, hands_full, parse_hand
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


def hands_data(sim: Sim, hand: Hand | None = None) -> dict[str, Any]:
    """The result fields about the hands: the hand that acted, what it and each hand hold now."""
    held = sim.robot.holding()
    return {"hand": hand or "", "held_object": held.get(hand, "") if hand else "",
            "held_left": held.get(Hand.LEFT, ""), "held_right": held.get(Hand.RIGHT, "")}


def _reach_motions(sim: Sim, target: tuple[float, float, float],
                   hand: Hand) -> list[BaseMotion | JointMotion] | None:
    sol = sim.robot.arm_solution(target, hand)
    if sol is None:
        return None
    yaw, lift, ext = sol
    return [BaseMotion(final_yaw=yaw), JointMotion(targets={ARM_EXTEND: 0.0, ARM_LIFT: max(lift, 0.2)}),
            JointMotion(targets={ARM_EXTEND: ext})]


def _home(lift: float | None = None) -> list[BaseMotion | JointMotion]:
    home_lift, _ = NAMED_ARM_POSES["home"]
    return [JointMotion(targets={ARM_EXTEND: 0.0}), JointMotion(targets={ARM_LIFT: lift or home_lift})]


def _place_target(sim: Sim, location: str, obj: str | None) -> tuple[float, float, float]:
    """Where the hand holding `obj` puts it down on a placement: the free spot of the top
    nearest the robot (clear of what stands there, so it does not land on another object and
    fall: `Scene.free_spots`), else just inside the top's near edge; the object's bottom a
    little above the top."""
    loc = sim.arena.locations[location]
    x, y, _ = sim.robot.base_pose()
    spec = sim.arena.objects.get(obj or "")
    half = spec.size[2] / 2 if spec is not None else 0.05
    spots = sim.scene.free_spots(loc, spec, exclude=obj or "") if spec is not None else []
    if spots:
        sx, sy = min(spots, key=lambda p: math.dist(p, (x, y)))
        return (sx, sy, loc.height + half + 0.03)
    near = _nearest_on_polygon(loc.footprint, (x, y))
    cx, cy = loc.center
    d = math.dist(near, (cx, cy))
    inward = min(0.12, d)
    px = near[0] + (cx - near[0]) / max(d, 1e-6) * inward
    py = near[1] + (cy - near[1]) / max(d, 1e-6) * inward
    return (px, py, loc.height + half + 0.03)


def _placing_hand(sim: Sim, object_name: str) -> tuple[Hand, str | None]:
    """The hand that puts something down, and what it holds: the one holding the named
    object, else the one holding something (the right if both do), else the first hand."""
    name = sim.arena.resolve(object_name) if object_name else None
    held = sim.robot.holding()
    hand = sim.robot.hand_of(name) if name else None
    if hand is None:
        hand = next(iter(held), GRASP_ORDER[0])
    return hand, held.get(hand)


def _handover_person(sim: Sim, person: str) -> tuple[str | None, str]:
    """Who takes a handover: the person named, else the nearest present one (one in the
    robot's room before one behind a wall); within `HANDOVER_RANGE`."""
    x, y, _ = sim.robot.base_pose()
    here = sim.room_at((x, y))
    best = None
    for name, st in sim.scene.people.items():
        if not st.present(sim.now) or (person and name != person):
            continue
        key = (sim.room_at(st.pose.point) != here, math.hypot(st.pose.x - x, st.pose.y - y), name)
        if best is None or key < best:
            best = key
    if best is None:
        return None, f"{person or 'nobody'} is not here"
    _, d, name = best
    if d > HANDOVER_RANGE:
        return None, f"{sim.arena.display(name)} is too far away ({d:.1f} m)"
    return name, ""


def move_arm(sim: Sim, ctx: SkillContext, pose: str = "home", object_name: str = "", location: str = "",
             person: str = "") -> SkillResult:
    """Move the arm to a named pose, to an object, over a placement, or to present to a person.
    "reach" brings the hand the next grasp uses (the first free one) to the object; "place"
    brings the hand holding `object_name` (or the one holding something) over the placement."""
    pose = pose or "home"
    presented = ""  # the person the arm is held out to, once it is
    with sim.lock:
        if pose == "home":
            motions: list[BaseMotion | JointMotion] = _home()
        elif pose == "reach":
            name = sim.arena.resolve(object_name) if object_name else None
            if name is None or name not in sim.scene.objects or not sim.scene.object_in_scene(name):
                return _arm_result(sim, SkillResult.fail(Reason.NOT_FOUND, f"I see no {object_name or 'object'} to reach"))
            (ox, oy, oz), _ = sim.scene.object_pose(name)
            found = _reach_motions(sim, (ox, oy, oz), sim.robot.hand_of(name) or sim.robot.free_hand() or GRASP_ORDER[0])
            if found is None:
                return _arm_result(sim, SkillResult.fail(Reason.OUT_OF_REACH, f"the {sim.arena.display(name)} is out of "
                                                         "reach from here"))
            motions = found
        elif pose == "place":
            name = sim.arena.resolve(location) if location else None
            if name is None or name not in sim.arena.locations:
                return _arm_result(sim, SkillResult.fail(Reason.NOT_FOUND, f"I know no placement called {location!r}"))
            hand, held = _placing_hand(sim, object_name)
            found = _reach_motions(sim, _place_target(sim, name, held), hand)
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
            presented = who
        else:
            return _arm_result(sim, SkillResult.fail(Reason.INVALID_GOAL, f"unknown arm pose {pose!r}; "
                                                     "known: home, reach, place, handover"))
    with sim.lock:
        sim.robot.presented_to = ""
    status = _run(sim, ctx, *motions)
    if status != "done":
        reason, text = _reason_of(status)
        return _arm_result(sim, SkillResult.fail(reason, f"arm motion {text}"))
    with sim.lock:
        sim.robot.presented_to = presented
    return _arm_result(sim, SkillResult.ok(f"arm at {pose}"))


def _hands_full(sim: Sim) -> SkillResult:
    held = [sim.arena.display(obj) for obj in sim.robot.holding().values()]
    return SkillResult.fail(Reason.INVALID_GOAL, hands_full(held), **hands_data(sim))


def grasp(sim: Sim, ctx: SkillContext, object_name: str = "", hand: str = "") -> SkillResult:
    """Reach the object with a hand (the one `hand` names, else the first free one) if that
    hand is not at it yet, close it, lift and retract. Both hands full: INVALID_GOAL."""
    with sim.lock:
        try:
            asked = parse_hand(hand)
        except ValueError as exc:
            return SkillResult.fail(Reason.INVALID_GOAL, str(exc), **hands_data(sim))
        name = sim.arena.resolve(object_name) if object_name else None
        holder = sim.robot.hand_of(name) if name else None
        if name is not None and holder is not None:
            return SkillResult.ok(f"I already hold the {sim.arena.display(name)} in my {holder} hand",
                                  **hands_data(sim, holder))
        use = asked or sim.robot.free_hand()
        if use is None:
            return _hands_full(sim)
        other = sim.robot.held_in(use)
        if other is not None:
            return SkillResult.fail(Reason.INVALID_GOAL, f"my {use} hand holds the {sim.arena.display(other)}",
                                    **hands_data(sim, use))
        if name is None or name not in sim.scene.objects or not sim.scene.object_in_scene(name):
            return SkillResult.fail(Reason.NOT_FOUND, f"there is no {object_name or 'object'} here",
                                    **hands_data(sim, use))
        if name in sim.scene.held_by_person:
            return SkillResult.fail(Reason.OUT_OF_REACH, f"{sim.scene.held_by_person[name][0]} holds the "
                                    f"{sim.arena.display(name)}", **hands_data(sim, use))
        (ox, oy, oz), _ = sim.scene.object_pose(name)
        motions: list[BaseMotion | JointMotion] = []
        if math.dist(sim.robot.hand_point(use), (ox, oy, oz)) > 0.05:
            found = _reach_motions(sim, (ox, oy, oz), use)
            if found is None:
                return SkillResult.fail(Reason.OUT_OF_REACH, f"the {sim.arena.display(name)} is out of reach from here",
                                        **hands_data(sim, use))
            motions = found
    status = _run(sim, ctx, *motions)
    if status != "done":
        reason, text = _reason_of(status)
        return SkillResult.fail(reason, f"reaching {text}", **hands_data(sim, use))
    with sim.lock:
        missed = sim.faults.attempt_fails("grasp_object")
        if not missed:
            sim.robot.attach(use, name, sim.scene.objects[name])  # no slip timer while the grasp runs
        lift = sim.robot.joint(ARM_LIFT)
        slip = sim.faults.slip_for(name)
    status = _run(sim, ctx, JointMotion(targets={ARM_LIFT: lift + 0.05}))
    if slip is not None and slip.after <= 0 and not missed:
        with sim.lock:
            slip.times -= 1
            sim.robot.detach(use)
    carry_lift, carry_ext = NAMED_ARM_POSES["carry"]
    _run(sim, ctx, JointMotion(targets={ARM_EXTEND: carry_ext}), JointMotion(targets={ARM_LIFT: carry_lift}))
    sim.sleep(0.3, ctx)
    with sim.lock:
        grip = sim.robot.grips.get(use)
        if grip is not None and grip.obj == name:
            grip.since = sim.now  # a slip's timer runs from the end of the grasp
        data = hands_data(sim, use)
    if missed:
        return SkillResult.fail(Reason.SLIPPED, f"the gripper closed but missed the {sim.arena.display(name)}", **data)
    if data["held_object"] != name:
        return SkillResult.fail(Reason.SLIPPED, f"the {sim.arena.display(name)} slipped out of my {use} hand", **data)
    if status != "done":
        reason, text = _reason_of(status)
        return SkillResult.fail(reason, f"lifting {text}", **data)
    return SkillResult.ok(f"I hold the {sim.arena.display(name)} in my {use} hand", **data)


def _releasing_hand(sim: Sim, object_name: str) -> tuple[Hand | None, str]:
    """The hand a release opens: the one holding the named object, else (no name) the one
    holding something; None and why not when there is no such hand (or two to choose from)."""
    held = sim.robot.holding()
    if object_name:
        hand = sim.robot.hand_of(sim.arena.resolve(object_name) or object_name)
        return hand, "" if hand is not None else f"I am not holding the {object_name}"
    if len(held) == 1:
        return next(iter(held)), ""
    if not held:
        return None, "I am not holding anything"
    things = " and the ".join(sim.arena.display(obj) for obj in held.values())
    return None, f"I hold the {things}: say which one to release"


def release(sim: Sim, ctx: SkillContext, object_name: str = "", location: str = "", person: str = "") -> SkillResult:
    """Put the named object (held in either hand) on a placement, hand it to a person, or let
    go where the arm is. Without a name the one held object is released."""
    with sim.lock:
        hand, why = _releasing_hand(sim, object_name)
        if hand is None:
            code = Reason.INVALID_GOAL if sim.robot.grips and not object_name else Reason.NOT_HOLDING
            return SkillResult.fail(code, why, landed_on="", **hands_data(sim))
        held = sim.robot.held_in(hand)
        if location:
            loc = sim.arena.resolve(location)
            if loc is None or loc not in sim.arena.locations:
                return SkillResult.fail(Reason.NOT_FOUND, f"I know no placement called {location!r}", landed_on="",
                                        **hands_data(sim, hand))
            found = _reach_motions(sim, _place_target(sim, loc, held), hand)
            if found is None:
                return SkillResult.fail(Reason.OUT_OF_REACH, f"the {sim.arena.display(loc)} is out of reach from here",
                                        landed_on="", **hands_data(sim, hand))
            if sim.faults.attempt_fails("place_object"):
                return SkillResult.fail(Reason.OUT_OF_REACH, f"I found no free spot on the {sim.arena.display(loc)}",
                                        landed_on="", **hands_data(sim, hand))
            motions = found
            who = None
        elif person:
            who, why = _handover_person(sim, sim.arena.resolve(person) or person)
            if who is None:
                return SkillResult.fail(Reason.OUT_OF_REACH, why, landed_on="", **hands_data(sim, hand))
            if sim.faults.attempt_fails("place_object"):
                return SkillResult.fail(Reason.OUT_OF_REACH, f"{sim.arena.display(who)} could not take it", landed_on="",
                                        **hands_data(sim, hand))
            st = sim.scene.people[who]
            x, y, _ = sim.robot.base_pose()
            face = math.atan2(st.pose.y - y, st.pose.x - x)
            motions = [BaseMotion(final_yaw=face), JointMotion(targets={ARM_LIFT: st.hand_point()[2]}),
                       JointMotion(targets={ARM_EXTEND: 0.3})]
        elif sim.robot.presented_to:
            # letting go where the arm is, held out to a person (move_arm handover to whoever
            # is in front): that person takes it, if they are still within reach
            who, why = _handover_person(sim, sim.robot.presented_to)
            if who is None:
                return SkillResult.fail(Reason.OUT_OF_REACH, why, landed_on="", **hands_data(sim, hand))
            motions = []
        else:
            motions, who = [], None
        sim.robot.presented_to = ""
    status = _run(sim, ctx, *motions)
    if status != "done":
        reason, text = _reason_of(status)
        return SkillResult.fail(reason, f"moving the arm {text}", landed_on="", **hands_data(sim, hand))
    with sim.lock:
        obj = sim.robot.detach(hand) if sim.robot.held_in(hand) == held else None
        if obj is None:
            return SkillResult.fail(Reason.NOT_HOLDING, f"the object had slipped out of my {hand} hand", landed_on="",
                                    **hands_data(sim, hand))
        if who is not None:
            sim.scene.give_to_person(obj, who)
    sim.sleep(1.0, ctx)
    _run(sim, ctx, *_home())
    with sim.lock:
        data = hands_data(sim, hand)
        if who is not None:
            return SkillResult.ok(f"handed the {sim.arena.display(obj)} to {sim.arena.display(who)} with my {hand} hand",
                                  landed_on=who, **data)
        landed = sim.scene.location_of(obj) or "floor"
    if location and landed != sim.arena.resolve(location):
        return SkillResult.fail(Reason.SLIPPED, f"the {sim.arena.display(obj)} fell onto the {sim.arena.display(landed)}",
                                landed_on=landed, **data)
    return SkillResult.ok(f"put the {sim.arena.display(obj)} on the {sim.arena.display(landed)} with my {hand} hand",
                          landed_on=landed, **data)
