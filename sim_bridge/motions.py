"""Running one of the robot's motions (a drive, an arm or a head move) to its end on sim time.

Skills hand a `Motion` over and wait; the robot advances it every physics tick. A base
motion is checked for contact against the truth grid of the moment it starts (walking
people left out: they step aside), so a blockage the robot's map lacks stops it. Whatever
ends the wait, the motion never goes on running unattended.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import TYPE_CHECKING, Any

from sim_bridge.robot import Motion
from sim_bridge.skill_io import SkillContext

if TYPE_CHECKING:  # the simulation composes this module; only its type is needed here
    from sim_bridge.simulation import Simulation


def run_motion(sim: Simulation, motion: Motion, timeout: float, ctx: SkillContext, head: bool = False,
               feedback: Callable[[], dict[str, Any]] | None = None, check_collisions: bool = True) -> str:
    """Run a motion until it ends; returns its status, "cancelled", "timeout" or "wall_timeout"
    (then the motion is stopped where it is). `feedback`, if given, goes to the caller every
    half sim second."""
    with sim.lock:
        if head:
            sim.robot.head_motion = motion
        else:
            sim._truth_grid = sim.truth_grid(tuple(sim.walkers)) if check_collisions else None
            sim.robot.motion = motion
    last_fb = [sim.now]

    def finished() -> bool:
        if feedback is not None and sim.now - last_fb[0] >= 0.5:
            last_fb[0] = sim.now
            ctx.feedback(feedback())
        return motion.status != "running"

    outcome = sim.wait_until(finished, timeout, ctx)
    with sim.lock:
        if motion.status == "running":
            motion.status = "stopped"
        if head and sim.robot.head_motion is motion:
            sim.robot.head_motion = None
        if not head and sim.robot.motion is motion:
            sim.robot.motion = None
    return motion.status if outcome == "ok" else outcome
