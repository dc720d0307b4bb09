"""What every leaf state shares: the ROS node, one action client per skill, the world model,
the time limits and the observers of skill events.

The context is built once per executor (clients are created up front, so discovery happens
before the first command, not inside a leaf). The node must be spun by an executor in another
thread (the executor node does that): leaf states only wait on futures, they never spin.

The module imports without ROS (rclpy is imported when a `SkillContext` is built), so plans
can be compiled on any `SkillContextProtocol`; the skills are the registry's
(`world_model.skills`).
"""

from __future__ import annotations

import logging
import math
import threading
import time
from collections.abc import Callable, Iterator, Mapping
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, Protocol

from states.errors import UnknownSkillError
from states.interfaces import action_type as registry_action_type
from world_model import skills as registry
from world_model.world import WorldModel

if TYPE_CHECKING:
    from rclpy.action import ActionClient
    from rclpy.node import Node

log = logging.getLogger(__name__)


class _RegistryActionTypes(Mapping[str, Any]):
    """The registry's skills as name -> action type, each type imported when first read."""

    def __getitem__(self, skill: str) -> Any:
        if skill not in registry.SKILLS:
            raise KeyError(skill)
        return registry_action_type(skill)

    def __iter__(self) -> Iterator[str]:
        return iter(registry.SKILLS)

    def __len__(self) -> int:
        return len(registry.SKILLS)


#: The robot's skills: name -> action type. Servers live at ``/gpsr/skills/<name>``.
SKILLS: Mapping[str, Any] = _RegistryActionTypes()

SKILL_NAMESPACE = registry.SKILL_NAMESPACE


def skill_server_name(skill: str, namespace: str = SKILL_NAMESPACE) -> str:
    """The ROS name of a skill's action server."""
    return f"{namespace.rstrip('/')}/{skill}"


@dataclass
class SkillLimits:
    """Bounds of one skill call (one attempt).

    - ``sim_timeout``: seconds of simulated time (``/clock``) the result may take;
    - ``wall_timeout``: a wall-clock cap on the same wait, so a stopped clock cannot hang us;
    - ``server_wait``: wall seconds to wait for the server to appear (discovery);
    - ``cancel_wait``: wall seconds to wait for a cancelled goal to end;
    - ``accept_wait``: wall seconds to wait for the server to accept or reject a goal. Our
      servers answer at once; a goal sent just after discovery can still lose its answer (the
      server's side has not yet matched the client's reply reader), and the goal is then
      cancelled by its id and sent again, up to ``resends`` times.
    """

    sim_timeout: float = 120.0
    wall_timeout: float = 120.0
    server_wait: float = 10.0
    cancel_wait: float = 3.0
    accept_wait: float = 10.0
    resends: int = 2


#: Skills that legitimately take long (following, guiding, waiting for a door, listening).
LONG_SKILLS = registry.LONG_SKILLS
#: The default sim-time bound of a long skill's call (never shorter than the skill timeout).
LONG_SKILL_TIMEOUT = 300.0


@dataclass
class SkillConfig:
    """Time bounds and the attempt budget of skill calls; per-skill overrides by name."""

    attempts: int = registry.DEFAULT_ATTEMPTS
    limits: SkillLimits = field(default_factory=SkillLimits)
    per_skill: dict[str, SkillLimits] = field(default_factory=dict)

    def limits_for(self, skill: str) -> SkillLimits:
        return self.per_skill.get(skill, self.limits)

    @classmethod
    def with_timeouts(cls, attempts: int = registry.DEFAULT_ATTEMPTS,
                      skill_timeout: float = SkillLimits.sim_timeout,
                      wall_timeout: float | None = None, server_wait: float = SkillLimits.server_wait,
                      long_timeout: float | None = None) -> SkillConfig:
        """A config from the executor's parameters: one sim timeout, a wall cap (default: the
        same number of seconds) and a longer bound for the skills in `LONG_SKILLS`."""
        wall = skill_timeout if wall_timeout is None else wall_timeout
        base = SkillLimits(skill_timeout, wall, server_wait)
        long_t = long_timeout if long_timeout is not None else max(skill_timeout, LONG_SKILL_TIMEOUT)
        per = {s: SkillLimits(long_t, max(wall, long_t if wall_timeout is None else wall), server_wait)
               for s in LONG_SKILLS}
        return cls(attempts=max(1, attempts), limits=base, per_skill=per)


@dataclass(frozen=True)
class SkillEvent:
    """One thing a leaf state did: ``kind`` is "goal", "feedback", "result", "speech", or
    "goal_resent" / "result_asked_again" (an answer was lost, see `SkillLimits`);
    ``skill`` the skill name, ``label`` the state's label, ``data`` plain JSON-ready fields."""

    kind: str
    skill: str
    label: str
    data: Mapping[str, Any]
    wall_time: float
    sim_time: float


SkillObserver = Callable[[SkillEvent], None]


class SkillContextProtocol(Protocol):
    """What leaf states and plan builders use of a skill context: the beliefs, the limits, the
    skills' action types and clients, time and events. `SkillContext` is the ROS one."""

    world: WorldModel
    config: SkillConfig
    observers: list[SkillObserver]

    def action_type(self, skill: str) -> Any:
        """The interface action type of a skill; `UnknownSkillError` if there is no such skill."""
        ...

    def client(self, skill: str) -> Any:
        """The action client that calls a skill's server."""
        ...

    def sim_now(self) -> float:
        """Seconds of simulated time."""
        ...

    def belief_time(self) -> float:
        """A time stamp for a world-model update."""
        ...

    def emit(self, kind: str, skill: str, label: str, data: Mapping[str, Any]) -> None:
        """Hand a skill event to the observers."""
        ...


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
        from rclpy.callback_groups import ReentrantCallbackGroup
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
            from states.action_client import GoalSafeActionClient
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
