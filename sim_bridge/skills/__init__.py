"""The robot's skills on the simulation, one function per skill, free of ROS.

Each takes the `Simulation`, a `SkillContext` (cancel, feedback) and the goal's fields as
keyword arguments named as in `gpsr_interfaces`, and returns a `SkillResult` whose `data`
holds the result's other fields. `servers` turns them into ROS 2 action servers.
"""

from __future__ import annotations

from collections.abc import Callable

from sim_bridge.simulation import SkillResult
from sim_bridge.skills.manipulation import grasp, move_arm, release
from sim_bridge.skills.navigation import (
    attend,
    follow_person,
    guide_person,
    navigate,
    wait_for_door,
)
from sim_bridge.skills.sensing import find_objects, find_people, look
from sim_bridge.skills.speech import listen, say

SKILLS: dict[str, Callable[..., SkillResult]] = {
    "navigate": navigate, "look": look, "find_objects": find_objects, "find_people": find_people,
    "attend": attend, "move_arm": move_arm, "grasp": grasp, "release": release,
    "follow_person": follow_person, "guide_person": guide_person, "say": say, "listen": listen,
    "wait_for_door": wait_for_door,
}
