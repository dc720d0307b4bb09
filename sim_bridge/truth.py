"""The simulation's truth: where every object, person and the robot really is, for the
simulator's truth service (tests and evaluation read it; the executor never does).

One plain function over the scene and the robot, so what counts as truth (an object in a
hand has no placement, an absent person is not listed) is stated in one place.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from sim_bridge.operator import OPERATOR
from sim_bridge.robot import Robot
from sim_bridge.scene import Scene
from world_model.geometry import Point
from world_model.hands import Hand


def ground_truth(scene: Scene, robot: Robot, now: float, room_at: Callable[[Point], str]) -> list[dict[str, Any]]:
    """Where everything really is: one record per object in the scene, present person and
    the robot (name, kind, x, y, z, yaw, room, location, held_by, hand); an object in one of
    the robot's hands names that hand, the robot's record names what each hand holds. A
    person's record also says what their body shows: posture, gesture ("" for none) and
    clothes ("red jacket", "" for none), the truth perception is tested against (the
    ground-truth service's EntityState has no fields for them: the node leaves them out)."""
    out: list[dict[str, Any]] = []
    for name in scene.objects:
        if not scene.object_in_scene(name):
            continue
        (x, y, z), yaw = scene.object_pose(name)
        hand = robot.hand_of(name)
        held = "robot" if hand is not None else scene.held_by_person.get(name, ("", 0))[0]
        out.append(dict(name=name, kind="object", x=x, y=y, z=z, yaw=yaw, room=room_at((x, y)),
                        location="" if held else (scene.location_of(name) or ""), held_by=held, hand=hand or ""))
    for name, st in scene.people.items():
        if not st.present(now):
            continue
        out.append(dict(name=name, kind="operator" if name == OPERATOR else "person", x=st.pose.x,
                        y=st.pose.y, z=0.0, yaw=st.pose.yaw, room=room_at(st.pose.point), location="",
                        held_by="", posture=str(st.posture), gesture=str(st.gesture or ""),
                        clothes=f"{st.clothes.colour} {st.clothes.garment}" if st.clothes is not None else ""))
    x, y, yaw = robot.base_pose()
    holding = robot.holding()
    out.append(dict(name="robot", kind="robot", x=x, y=y, z=0.0, yaw=yaw, room=room_at((x, y)),
                    location="", held_by="", held_left=holding.get(Hand.LEFT, ""),
                    held_right=holding.get(Hand.RIGHT, "")))
    return out


def robot_holding(robot: Robot) -> str:
    """What the truth service's `robot_holding` says: the one held object, "" for none, both
    names joined by "," (right hand first) when both hands hold one."""
    return ",".join(robot.holding().values())
