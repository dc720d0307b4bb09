"""Step mode on ROS 2: ``/gpsr/executor/step`` (gpsr_interfaces/srv/StepControl) on the executor node.

One `StepController` for the node; a plan hook puts its gate in front of every state of each
compiled plan before it runs (and removes it after), so "pause", "step", "run" and "status"
act on whatever plan runs now and on the next ones. ``step_mode:=true`` starts paused: every
plan then waits before its first state until "step" or "run".
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from gpsr_smach.compiler import PLAN_LABEL, CompiledPlan
from gpsr_smach.step_mode import StepController, StepReply, enable_stepping

STEP_SERVICE = "/gpsr/executor/step"


class StepService:
    """The step-mode service of a node over an `Executor`'s plans."""

    def __init__(self, node: Any, executor: Any, paused: bool = False, callback_group: Any = None,
                 on_change: Callable[[StepReply], None] | None = None) -> None:
        from gpsr_interfaces.srv import StepControl  # type: ignore[attr-defined]

        self.controller = StepController(paused=paused, on_change=on_change)
        self._type = StepControl
        executor.plan_hooks.append(self._install)
        self._service = node.create_service(StepControl, STEP_SERVICE, self._serve, callback_group=callback_group)
        self._node = node

    def _install(self, plan: CompiledPlan) -> Callable[[], None]:
        return enable_stepping(plan.machine, self.controller, root_path=PLAN_LABEL).remove

    def _serve(self, request: Any, response: Any) -> Any:
        reply = self.controller.command(str(request.command))
        response.success, response.paused = reply.success, reply.paused
        response.next_state, response.message = reply.next_state, reply.message
        return response

    def close(self) -> None:
        """Let a waiting plan go (shutdown) and stop serving."""
        self.controller.release()
        try:
            self._node.destroy_service(self._service)
        except Exception:  # noqa: BLE001 - the node may be gone
            pass
