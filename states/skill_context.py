"""What every leaf state shares: the ROS node, one action client per skill, the world model,
the time limits and the observers of skill events.

The context is built once per executor (clients are created up front, so discovery happens
before the first command, not inside a leaf). The node must be spun by an executor in another
thread (the executor node does that): leaf states only wait on futures, they never spin.
"""

from __future__ import annotations

import logging
import math
import threading
import time
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from typing import Any

from rclpy.action import ActionClient
from rclpy.callback_groups import ReentrantCallbackGroup
from rclpy.node import Node

from states.action_client import GoalSafeActionClient
from states.errors import UnknownSkillError
from states.interfaces import (
    Attend,
    FindObjects,
    FindPeople,
    FollowPerson,
    Grasp,
    GuidePerson,
    Listen,
    Look,
    MoveArm,
    Navigate,
    Release,
    Say,
    WaitForDoor,
)
from world_model.world import WorldModel

log = logging.getLogger(__name__)

#: The robot's skills: name -> action type. Servers live at ``/gpsr/skills/<name>``.
SKILLS: Mapping[str, Any] = {
    "navigate": Navigate,
    "look": Look,
    "find_objects": FindObjects,
    "find_people": FindPeople,
    "attend": Attend,
    "move_arm": MoveArm,
    "grasp": Grasp,
    "release": Release,
    "follow_person": FollowPerson,
    "guide_person": GuidePerson,
    "say": Say,
    "listen": Listen,
    "wait_for_door": WaitForDoor,
}

SKILL_NAMESPACE = "/gpsr/skills"


def skill_server_name(skill: str, namespace: str = SKILL_NAMESPACE) -> str:
    """The ROS name of a skill's action server."""
    return f"{namespace.rstrip('/')}/{skill}"


@dataclass
class SkillLimits:
    """Bounds of one skill call (one attempt).

    - ``sim_timeout``: seconds of simulated time (``/clock``) the result may take;
    - ``wall_timeout``: a wall-clock cap on the same wait, so a stopped clock cannot hang us;
    - ``server_wait``: wall seconds to wait for the server to appear (discovery);
    - ``cancel_wait``: wall seconds to wait for a cancelled goal to end.
    """

    sim_timeout: float = 120.0
    wall_timeout: float = 120.0
    server_wait: float = 10.0
    cancel_wait: float = 3.0


#: Skills that legitimately take long (following, guiding, waiting for a door).
LONG_SKILLS = ("follow_person", "guide_person", "wait_for_door", "listen")


@dataclass
class SkillConfig:
    """Time bounds and the attempt budget of skill calls; per-skill overrides by name."""

    attempts: int = 4
    limits: SkillLimits = field(default_factory=SkillLimits)
    per_skill: dict[str, SkillLimits] = field(default_factory=dict)

    def limits_for(self, skill: str) -> SkillLimits:
        return self.per_skill.get(skill, self.limits)

    @classmethod
    def with_timeouts(cls, attempts: int = 4, skill_timeout: float = 120.0,
                      wall_timeout: float | None = None, server_wait: float = 10.0,
                      long_timeout: float | None = None) -> SkillConfig:
        """A config from the executor's parameters: one sim timeout, a wall cap (default: the
        same number of seconds) and a longer bound for the skills in `LONG_SKILLS`."""
        wall = skill_timeout if wall_timeout is None else wall_timeout
        base = SkillLimits(skill_timeout, wall, server_wait)
        long_t = long_timeout if long_timeout is not None else max(skill_timeout, 300.0)
        per = {s: SkillLimits(long_t, max(wall, long_t if wall_timeout is None else wall), server_wait)
               for s in LONG_SKILLS}
        return cls(attempts=max(1, attempts), limits=base, per_skill=per)


@dataclass(frozen=True)
class SkillEvent:
    """One thing a leaf state did: ``kind`` is "goal", "feedback", "result" or "speech";
    ``skill`` the skill name, ``label`` the state's label, ``data`` plain JSON-ready fields."""

    kind: str
    skill: str
    label: str
    data: Mapping[str, Any]
    wall_time: float
    sim_time: float


SkillObserver = Callable[[SkillEvent], None]


class SkillContext:
    """The node, the skill clients, the world model, limits and observers shared by all leaves."""

    def __init__(self, node: Node, world: WorldModel, config: SkillConfig | None = None,
                 namespace: str = SKILL_NAMESPACE, skills: Mapping[str, Any] | None = None) -> None:
        self.node = node
        self.world = world
        self.config = config or SkillConfig()
        self.namespace = namespace
        self.observers: list[SkillObserver] = []
        self._lock = threading.Lock()
        self._group = ReentrantCallbackGroup()
        self._clients: dict[str, ActionClient] = {}
        self._skills = dict(skills or SKILLS)
        for skill in self._skills:
            self.client(skill)

    # ------------------------------------------------------------------ clients

    @property
    def skills(self) -> tuple[str, ...]:
        return tuple(self._skills)

    def client(self, skill: str) -> ActionClient:
        """The action client of a skill (created once)."""
        with self._lock:
            found = self._clients.get(skill)
            if found is not None:
                return found
            action = self._skills.get(skill)
            if action is None:
                raise UnknownSkillError(f"the robot has no skill called '{skill}'")
            made = GoalSafeActionClient(self.node, action, skill_server_name(skill, self.namespace),
                                callback_group=self._group)
            self._clients[skill] = made
            return made

    def action_type(self, skill: str) -> Any:
        action = self._skills.get(skill)
        if action is None:
            raise UnknownSkillError(f"the robot has no skill called '{skill}'")
        return action

    def wait_for_servers(self, timeout: float = 10.0, skills: tuple[str, ...] | None = None) -> list[str]:
        """Wait (wall seconds, in total) until the skill servers are discovered; returns the
        names of those still missing."""
        deadline = time.monotonic() + timeout
        missing = list(skills or self._skills)
        while missing and time.monotonic() < deadline:
            missing = [s for s in missing if not self.client(s).server_is_ready()]
            if missing:
                time.sleep(0.05)
        return missing

    def destroy(self) -> None:
        with self._lock:
            for client in self._clients.values():
                try:
                    client.destroy()
                except Exception:  # the node may already be gone
                    pass
            self._clients.clear()

    # ------------------------------------------------------------------ time and events

    def sim_now(self) -> float:
        """Seconds of the node's clock (simulated time under ``use_sim_time``; 0 before the
        first ``/clock`` message)."""
        ns = self.node.get_clock().now().nanoseconds
        value = ns / 1e9
        return value if math.isfinite(value) else 0.0

    def belief_time(self) -> float:
        """A time stamp for a world-model update: sim time, never behind the model's clock."""
        return max(self.sim_now(), self.world.now)

    def emit(self, kind: str, skill: str, label: str, data: Mapping[str, Any]) -> None:
        """Hand a skill event to every observer; a broken observer never breaks a skill."""
        if not self.observers:
            return
        event = SkillEvent(kind, skill, label, data, time.time(), self.sim_now())
        for observer in list(self.observers):
            try:
                observer(event)
            except Exception:
                log.exception("skill observer %r failed on %s", observer, kind)
