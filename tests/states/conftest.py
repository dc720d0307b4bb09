"""Fake in-process skill servers for the leaf-state tests.

One rclpy context per test module: a client node (the skill context's) and a server node
with scriptable skill servers, both spun by one MultiThreadedExecutor in a thread.
"""

from __future__ import annotations

import threading
import time
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from dataclasses import dataclass, field
from typing import Any

import pytest

rclpy = pytest.importorskip("rclpy")
from rclpy.action import ActionServer, CancelResponse, GoalResponse  # noqa: E402
from rclpy.callback_groups import ReentrantCallbackGroup  # noqa: E402
from rclpy.executors import MultiThreadedExecutor  # noqa: E402

from gpsr_smach.node.executor_node import spin  # noqa: E402
from states.skill_context import SKILLS, SkillConfig, SkillContext, SkillLimits, skill_server_name  # noqa: E402
from world_model.arena import load_arena  # noqa: E402
from world_model.world import WorldModel  # noqa: E402

#: Wall seconds a rig waits for its skill servers to be discovered (a bound), and how many
#: rigs are tried; together below the tests' own timeout.
SERVER_WAIT_S = 12.0
RIG_ATTEMPTS = 3

Behaviour = Callable[[Any, Any], Any]
"""(goal_handle, Action) -> result (the handle is already succeeded/aborted/canceled by it)."""


def succeed(**fields: Any) -> Behaviour:
    def run(handle: Any, action: Any) -> Any:
        handle.succeed()
        return action.Result(success=True, reason="OK", message="done", **fields)
    return run


def abort(reason: str = "NOT_FOUND", message: str = "nothing there") -> Behaviour:
    def run(handle: Any, action: Any) -> Any:
        handle.abort()
        return action.Result(success=False, reason=reason, message=message)
    return run


def fail_softly(reason: str = "NOT_FOUND") -> Behaviour:
    """SUCCEEDED at the action level but success=false (a skill that did not do its job)."""
    def run(handle: Any, action: Any) -> Any:
        handle.succeed()
        return action.Result(success=False, reason=reason, message="soft failure")
    return run


#: Set when a rig is torn down: work still going (a killed server's goal) stops, so its node
#: can be destroyed at once and is not still serving skills when the next test starts.
STOP_WORK = threading.Event()


def slow(seconds: float, then: Behaviour | None = None) -> Behaviour:
    """Work for `seconds` wall time, honouring cancel."""
    def run(handle: Any, action: Any) -> Any:
        end = time.monotonic() + seconds
        while time.monotonic() < end and not STOP_WORK.is_set():
            if handle.is_cancel_requested:
                handle.canceled()
                return action.Result(success=False, reason="CANCELLED", message="cancelled")
            time.sleep(0.01)
        return (then or succeed())(handle, action)
    return run


@dataclass
class FakeSkills:
    """Scriptable servers for every skill: set ``script[skill]`` to a list of behaviours
    (one per goal, the last repeats) or ``reject[skill] = True``."""

    node: Any
    script: dict[str, list[Behaviour]] = field(default_factory=dict)
    reject: dict[str, bool] = field(default_factory=dict)
    goals: dict[str, list[Any]] = field(default_factory=dict)
    cancels: dict[str, int] = field(default_factory=dict)
    servers: dict[str, Any] = field(default_factory=dict)

    def __post_init__(self) -> None:
        group = ReentrantCallbackGroup()
        for skill, action in SKILLS.items():
            self.servers[skill] = ActionServer(
                self.node, action, skill_server_name(skill),
                execute_callback=self._execute(skill, action),
                goal_callback=self._goal(skill),
                cancel_callback=self._cancel(skill), callback_group=group)

    def _goal(self, skill: str) -> Callable[[Any], Any]:
        def cb(goal: Any) -> Any:
            self.goals.setdefault(skill, []).append(goal)
            return GoalResponse.REJECT if self.reject.get(skill) else GoalResponse.ACCEPT
        return cb

    def _cancel(self, skill: str) -> Callable[[Any], Any]:
        def cb(_handle: Any) -> Any:
            self.cancels[skill] = self.cancels.get(skill, 0) + 1
            return CancelResponse.ACCEPT
        return cb

    def _execute(self, skill: str, action: Any) -> Callable[[Any], Any]:
        def cb(handle: Any) -> Any:
            plan = self.script.get(skill) or [succeed()]
            behaviour = plan.pop(0) if len(plan) > 1 else plan[0]
            return behaviour(handle, action)
        return cb

    def kill(self, skill: str) -> None:
        """The server vanishes (as when its process dies): its goals never end."""
        self.servers.pop(skill).destroy()

    def close(self) -> None:
        """Every server leaves the graph now. Left to the garbage collector (each server's
        callbacks refer back to this object: a cycle), they stayed discovered, unanswering,
        long after their test, and later tests in the same process and ROS domain (a
        scenario's killed skill server) saw a skill server that was not there."""
        for skill in list(self.servers):
            self.kill(skill)


@dataclass
class Rig:
    ctx: SkillContext
    fake: FakeSkills
    world: WorldModel


@contextmanager
def _rig_attempt() -> Iterator[Rig | list[str]]:
    """One rig: a Rig once every server is discovered, else the skills not seen. Torn down
    on the way out either way (a leaked rig would serve the next test)."""
    # Client and servers in two contexts (two DDS participants, as the executor and the
    # simulator are).
    contexts = [rclpy.Context(), rclpy.Context()]
    for context in contexts:
        rclpy.init(context=context)
    client_node = rclpy.create_node("states_test_client", context=contexts[0])
    server_node = rclpy.create_node("states_test_servers", context=contexts[1])
    executors = [MultiThreadedExecutor(num_threads=6, context=c) for c in contexts]
    executors[0].add_node(client_node)
    executors[1].add_node(server_node)
    fake = FakeSkills(server_node)
    world = WorldModel(load_arena("leipzig_2016"))
    # Bounds for calls that are meant to end by themselves: wide, so a loaded machine (a
    # stress run kept a say goal of an announcement from its server for over 2 s) does not
    # fail them. Tests of timeouts and of missing servers give their own, tight limits.
    config = SkillConfig(attempts=4, limits=SkillLimits(sim_timeout=30.0, wall_timeout=30.0,
                                                        server_wait=15.0, cancel_wait=1.0))
    ctx = SkillContext(client_node, world, config)
    # the executor node's own loop: a test that destroys a client while it spins must not end it
    STOP_WORK.clear()
    spinners = [threading.Thread(target=spin, args=(e,), daemon=True) for e in executors]
    for spinner in spinners:
        spinner.start()
    try:
        missing = ctx.wait_for_servers(SERVER_WAIT_S)
        yield missing if missing else Rig(ctx, fake, world)
    finally:
        STOP_WORK.set()
        for executor in executors:
            executor.shutdown(timeout_sec=2.0)
        for spinner in spinners:
            spinner.join(timeout=5.0)  # nothing is destroyed while it still spins
        ctx.destroy()
        fake.close()
        client_node.destroy_node()
        server_node.destroy_node()
        for context in contexts:
            rclpy.try_shutdown(context=context)
            context.destroy()


@pytest.fixture()
def rig() -> Iterator[Rig]:
    # Now and then (about once in three whole-suite runs) an in-process rig's servers were
    # never discovered, with one context and with two; a new rig is then tried, so the
    # leaf-state tests test leaf states. The cause in DDS discovery is not found yet.
    missing: list[str] = []
    for _ in range(RIG_ATTEMPTS):
        with _rig_attempt() as built:
            if isinstance(built, Rig):
                yield built
                return
            missing = built
    pytest.fail(f"skill servers not discovered in {RIG_ATTEMPTS} rigs of {SERVER_WAIT_S} s each: {missing}")
