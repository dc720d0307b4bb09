"""A goal answer dispatched while the goal is still being registered is not lost.

rclpy's ActionClient registers a goal's future only after sending the request;
an executor thread that dispatches a fast answer in between drops it. The test
plays that interleaving deterministically: the stand-in transport hands the
answer to another thread from inside the send call.
"""

import asyncio
import threading
from collections.abc import Iterator
from typing import Any

import pytest

rclpy = pytest.importorskip("rclpy")
from rclpy.action import ActionClient  # noqa: E402

from gpsr_interfaces.action import Say  # noqa: E402
from states.action_client import GoalSafeActionClient  # noqa: E402


class _AnswerWhileSending:
    """Transport stand-in: dispatches the goal's answer during send_goal_request."""

    def __init__(self, real: Any, client: ActionClient) -> None:
        self._real = real
        self._client = client
        self.dispatcher: threading.Thread | None = None

    def send_goal_request(self, request: Any) -> int:
        answer = Say.Impl.SendGoalService.Response(accepted=True)
        self.dispatcher = threading.Thread(
            target=lambda: asyncio.run(self._client.execute({"goal": (7, answer)})), daemon=True)
        self.dispatcher.start()
        # Give the dispatching thread every chance to run before registration.
        self.dispatcher.join(timeout=0.3)
        return 7

    def __getattr__(self, name: str) -> Any:
        return getattr(self._real, name)


@pytest.fixture()
def node() -> Iterator[Any]:
    context = rclpy.Context()
    rclpy.init(context=context)
    made = rclpy.create_node("race_test", context=context)
    yield made
    made.destroy_node()
    rclpy.try_shutdown(context=context)


def _send_with_early_answer(client: ActionClient) -> Any:
    transport = _AnswerWhileSending(client._client_handle, client)
    client._client_handle = transport
    try:
        future = client.send_goal_async(Say.Goal(text="hello"))
        assert transport.dispatcher is not None
        transport.dispatcher.join(timeout=5)
        assert not transport.dispatcher.is_alive()
        return future
    finally:
        client._client_handle = transport._real


def test_plain_rclpy_client_drops_the_early_answer(node: Any) -> None:
    client = ActionClient(node, Say, "/race/say")
    future = _send_with_early_answer(client)
    assert not future.done()  # the race this module exists for
    client.destroy()


def test_goal_safe_client_keeps_the_early_answer(node: Any) -> None:
    client = GoalSafeActionClient(node, Say, "/race/say")
    future = _send_with_early_answer(client)
    assert future.done() and future.result().accepted
    client.destroy()
