"""An rclpy ActionClient that never drops a fast server's answer.

rclpy (Jazzy) sends a goal, result or cancel request first and registers the
future that waits for its answer afterwards. Under a MultiThreadedExecutor
another thread can take and dispatch a fast server's answer in between; the
client then logs "Ignoring unexpected goal response" and the future never
completes, so the caller waits until its timeout. Here sending and registering
happen under one lock, and dispatching answers waits for that lock first, so an
answer is only looked up after its request is registered.
"""

from __future__ import annotations

import threading
from typing import Any

from rclpy.action import ActionClient


class GoalSafeActionClient(ActionClient):
    """``rclpy.action.ActionClient`` with the send/register race closed."""

    def __init__(self, *args: Any, **kwargs: Any) -> None:
        self._register_lock = threading.Lock()
        super().__init__(*args, **kwargs)

    def send_goal_async(self, *args: Any, **kwargs: Any) -> Any:
        with self._register_lock:
            return super().send_goal_async(*args, **kwargs)

    # ClientGoalHandle.get_result_async / cancel_goal_async call these.
    def _get_result_async(self, *args: Any, **kwargs: Any) -> Any:
        with self._register_lock:
            return super()._get_result_async(*args, **kwargs)

    def _cancel_goal_async(self, *args: Any, **kwargs: Any) -> Any:
        with self._register_lock:
            return super()._cancel_goal_async(*args, **kwargs)

    async def execute(self, taken_data: Any) -> None:
        # A barrier, not a critical section: any request whose answer was just
        # taken has finished registering once the lock can be had.
        with self._register_lock:
            pass
        await super().execute(taken_data)
