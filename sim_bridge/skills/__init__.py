"""The robot's skills on the simulation, one function per skill, free of ROS.

Each takes the `Simulation`, a `SkillContext` (cancel, feedback) and the goal's fields as
keyword arguments named as in `gpsr_interfaces`, and returns a `SkillResult` whose `data`
holds the result's other fields. `servers` turns them into ROS 2 action servers.
Which function serves which skill is the skill registry's (`world_model.skills`, the
record's ``server``).
"""

from __future__ import annotations

import importlib
from collections.abc import Callable

from sim_bridge.simulation import SkillResult
from world_model.skills import SKILL_RECORDS, split_dotted

SkillFunction = Callable[..., SkillResult]


def server_function(path: str) -> SkillFunction:
    """The skill function a registry record's ``server`` names (``"module.function"``)."""
    module, name = split_dotted(path)
    found: SkillFunction = getattr(importlib.import_module(module), name)
    return found


#: The robot's skills: name -> the function that runs it on the simulation.
SKILLS: dict[str, SkillFunction] = {r.name: server_function(r.server) for r in SKILL_RECORDS}
