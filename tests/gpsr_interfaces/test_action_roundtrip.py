"""A gpsr_interfaces action across two processes: goal, feedback, result and cancel."""

import select
import subprocess
import sys
import textwrap
import time
from collections.abc import Iterator

import pytest

rclpy = pytest.importorskip("rclpy")
from rclpy.action import ActionClient  # noqa: E402
from rclpy.executors import SingleThreadedExecutor  # noqa: E402

from gpsr_interfaces.action import Navigate  # noqa: E402

# A Navigate server that "drives" 10 feedback steps, honouring cancel.
SERVER = textwrap.dedent(
    """
    import time, rclpy
    from rclpy.action import ActionServer, CancelResponse
    from rclpy.callback_groups import ReentrantCallbackGroup
    from rclpy.executors import MultiThreadedExecutor
    from gpsr_interfaces.action import Navigate
    from gpsr_interfaces.msg import Reason

    def execute(handle):
        fb = Navigate.Feedback()
        for i in range(10):
            if handle.is_cancel_requested:
                handle.canceled()
                return Navigate.Result(success=False, reason=Reason.CANCELLED, message="cancelled")
            fb.distance_remaining = float(10 - i)
            handle.publish_feedback(fb)
            time.sleep(0.05)
        handle.succeed()
        g = handle.request
        return Navigate.Result(success=True, reason=Reason.OK, message="arrived at " + g.place,
                               x=g.x, y=g.y)

    rclpy.init()
    node = rclpy.create_node("roundtrip_server")
    ActionServer(node, Navigate, "/gpsr/skills/navigate", execute_callback=execute,
                 cancel_callback=lambda _: CancelResponse.ACCEPT,
                 callback_group=ReentrantCallbackGroup())
    ex = MultiThreadedExecutor()
    ex.add_node(node)
    print("ready", flush=True)
    try:
        ex.spin()
    except (KeyboardInterrupt, rclpy.executors.ExternalShutdownException):
        pass
    finally:
        ex.shutdown(); node.destroy_node(); rclpy.try_shutdown()
    """
)


@pytest.fixture(scope="module")
def server() -> Iterator[subprocess.Popen[str]]:
    proc = subprocess.Popen([sys.executable, "-c", SERVER], stdout=subprocess.PIPE, text=True)
    try:
        assert proc.stdout is not None
        ready, _, _ = select.select([proc.stdout], [], [], 60.0)  # bounded: a server that never starts
        assert ready, "the navigate server did not start within 60 s"
        assert proc.stdout.readline().strip() == "ready"
        yield proc
    finally:
        proc.send_signal(subprocess.signal.SIGINT)
        try:
            proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait(timeout=5)


@pytest.fixture()
def client(server: subprocess.Popen[str]) -> Iterator[tuple[ActionClient, SingleThreadedExecutor]]:
    context = rclpy.Context()
    rclpy.init(context=context)
    node = rclpy.create_node("roundtrip_client", context=context)
    executor = SingleThreadedExecutor(context=context)
    executor.add_node(node)
    action = ActionClient(node, Navigate, "/gpsr/skills/navigate")
    assert action.wait_for_server(timeout_sec=20), "the navigate server did not appear"
    _round_trip_once(action, executor)
    yield action, executor
    action.destroy()
    executor.shutdown()
    node.destroy_node()
    rclpy.try_shutdown(context=context)


def _round_trip_once(action: ActionClient, executor: SingleThreadedExecutor) -> None:
    """One goal answered and ended, sent again while its answer does not come (a few times).

    Fast DDS drops a service answer when the server has not yet matched the new client's
    reply reader (the server logs "failed to send response"): the first goal of a new client
    can go unanswered on a loaded machine. The tests below are about the interface's round
    trip, so they start once this client is heard both ways."""
    for _ in range(4):
        future = action.send_goal_async(Navigate.Goal(place="warm up"))
        deadline = time.monotonic() + 5.0
        while not future.done() and time.monotonic() < deadline:
            executor.spin_once(timeout_sec=0.05)
        if not future.done():
            continue  # unanswered: a goal that did reach the server ends by itself in 0.5 s
        ended = future.result().get_result_async()
        deadline = time.monotonic() + 10.0
        while not ended.done() and time.monotonic() < deadline:
            executor.spin_once(timeout_sec=0.05)
        if ended.done():
            return
    pytest.fail("the navigate server never answered a goal of this client")


def spin_until(executor: SingleThreadedExecutor, future, timeout: float = 10.0):  # type: ignore[no-untyped-def]
    deadline = time.monotonic() + timeout
    while not future.done() and time.monotonic() < deadline:
        executor.spin_once(timeout_sec=0.05)
    assert future.done(), "no answer within the bound"
    return future.result()


def test_goal_feedback_result(client: tuple[ActionClient, SingleThreadedExecutor]) -> None:
    action, executor = client
    feedback: list[float] = []
    goal = Navigate.Goal(place="kitchen", x=1.5, y=-2.0)
    handle = spin_until(executor, action.send_goal_async(goal, feedback_callback=lambda m: feedback.append(m.feedback.distance_remaining)))
    assert handle.accepted
    result = spin_until(executor, handle.get_result_async()).result
    assert result.success and result.reason == "OK"
    assert result.message == "arrived at kitchen" and (result.x, result.y) == (1.5, -2.0)
    assert feedback and feedback[0] == 10.0 and feedback == sorted(feedback, reverse=True)


def test_cancel(client: tuple[ActionClient, SingleThreadedExecutor]) -> None:
    action, executor = client
    got_feedback: list[float] = []
    handle = spin_until(executor, action.send_goal_async(Navigate.Goal(place="bar"), feedback_callback=lambda m: got_feedback.append(1.0)))
    deadline = time.monotonic() + 30  # a bound: the loop ends when the condition holds
    while not got_feedback and time.monotonic() < deadline:
        executor.spin_once(timeout_sec=0.05)
    cancel = spin_until(executor, handle.cancel_goal_async())
    assert len(cancel.goals_canceling) == 1
    wrapped = spin_until(executor, handle.get_result_async())
    assert wrapped.result.reason == "CANCELLED" and not wrapped.result.success
