"""ROS 2 action servers for the skills: one per skill under `/gpsr/skills/<skill>`.

A goal's fields are passed to the skill function by name, the `SkillResult` fills the result
(`success`, `reason`, `message`, then the other fields by name; detections become
`gpsr_interfaces/Detection`). A cancelled goal ends as CANCELED with reason CANCELLED, a
successful one as SUCCEEDED, a failed one as ABORTED — the result is filled either way, so
clients read `result.success`/`result.reason`. A goal that arrives while the same skill runs
another waits briefly, then gets reason BUSY.
"""

from __future__ import annotations

import importlib
import threading
import time
from typing import Any

from rclpy.action import ActionServer, CancelResponse, GoalResponse
from rclpy.callback_groups import ReentrantCallbackGroup
from rclpy.node import Node

from gpsr_interfaces.msg import Detection  # type: ignore[attr-defined]
from sim_bridge.simulation import Simulation, SkillContext, SkillResult
from sim_bridge.skills import SKILLS
from world_model.reasons import Reason
from world_model.skills import SKILL_NAMESPACE, SKILL_RECORDS

act: Any = importlib.import_module("gpsr_interfaces.action")  # generated: attributes mypy cannot see
#: Each skill's interface action type, as the skill registry names it.
ACTION_TYPES: dict[str, Any] = {r.name: getattr(act, r.action) for r in SKILL_RECORDS}
BUSY_WAIT = 2.0


def fill(msg: Any, data: dict[str, Any]) -> Any:
    """Set a message's fields from a dict by name, converting to the field's type."""
    for name, kind in msg.get_fields_and_field_types().items():
        if name not in data:
            continue
        value = data[name]
        if "Detection" in kind:  # detections (a sequence), or the one person described or learnt
            value = [fill(Detection(), d) for d in value] if kind.startswith("sequence") else fill(Detection(), value)
        elif kind in ("double", "float"):
            value = float(value)
        elif kind.startswith(("uint", "int")):
            value = int(value)
        elif kind == "boolean":
            value = bool(value)
        elif kind == "string":
            value = str(value)
        setattr(msg, name, value)
    return msg


def plain(value: Any) -> Any:
    """A message field as plain Python (sequences as lists)."""
    if isinstance(value, list | tuple) or type(value).__name__ == "array":
        return list(value)
    return value


class SkillServer:
    """One action server running one skill function on the simulation."""

    def __init__(self, node: Node, sim: Simulation, skill: str):
        self.node, self.sim, self.skill = node, sim, skill
        self.action_type = ACTION_TYPES[skill]
        self.function = SKILLS[skill]
        self.goal_fields = list(self.action_type.Goal.get_fields_and_field_types())
        self._busy = threading.Lock()
        self.server = ActionServer(
            node, self.action_type, f"{SKILL_NAMESPACE}/{skill}", execute_callback=self.execute,
            goal_callback=lambda goal: GoalResponse.ACCEPT, cancel_callback=lambda handle: CancelResponse.ACCEPT,
            callback_group=ReentrantCallbackGroup())

    def execute(self, goal_handle: Any) -> Any:
        goal = goal_handle.request
        if not self._busy.acquire(timeout=BUSY_WAIT):
            result = SkillResult.fail(Reason.BUSY, f"{self.skill} is busy with another goal")
            goal_handle.abort()
            return self._result(result)
        try:
            kwargs = {f: plain(getattr(goal, f)) for f in self.goal_fields}
            ctx = SkillContext(cancelled=lambda: bool(goal_handle.is_cancel_requested),
                               feedback=lambda d: goal_handle.publish_feedback(fill(self.action_type.Feedback(), d)))
            started = time.monotonic()
            try:
                result = self.function(self.sim, ctx, **kwargs)
            except Exception as exc:  # a bug must not kill the server: report it
                self.node.get_logger().error(f"{self.skill} failed: {type(exc).__name__}: {exc}")
                result = SkillResult.fail(Reason.INTERNAL, f"{type(exc).__name__}: {exc}")
            self.node.get_logger().debug(f"{self.skill} {result.reason} in {time.monotonic() - started:.3f}s wall")
            if result.reason == Reason.CANCELLED or (goal_handle.is_cancel_requested and not result.success):
                result.reason, result.success = Reason.CANCELLED, False
                goal_handle.canceled()
            elif result.success:
                goal_handle.succeed()
            else:
                goal_handle.abort()
            return self._result(result)
        finally:
            self._busy.release()

    def _result(self, r: SkillResult) -> Any:
        msg = self.action_type.Result()
        fill(msg, dict(r.data, success=r.success, reason=r.reason, message=r.message))
        return msg

    def destroy(self) -> None:
        self.server.destroy()


def make_servers(node: Node, sim: Simulation) -> list[SkillServer]:
    return [SkillServer(node, sim, skill) for skill in ACTION_TYPES]
