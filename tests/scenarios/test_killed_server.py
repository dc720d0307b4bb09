"""A skill server killed mid-goal (its result never arrives): the executor's bounded waits end
the task, the plan goes on, the command ends, and the executor takes the next command.
The skill servers here are a small fake process of our own (SIGKILLed mid-goal)."""

from __future__ import annotations

import select
import subprocess
import sys
import textwrap
import time

import pytest

pytest.importorskip("rclpy")

from .nodes import ROOT, Node, ros_env, running  # noqa: E402
from .rosclient import ExecutorClient  # noqa: E402

pytestmark = pytest.mark.timeout(240)

FAKE_SERVERS = textwrap.dedent("""
    import time, rclpy
    from rclpy.action import ActionServer, CancelResponse
    from rclpy.callback_groups import ReentrantCallbackGroup
    from rclpy.executors import MultiThreadedExecutor
    from states.skill_context import SKILLS, skill_server_name

    def make(action, hang):
        def execute(handle):
            if hang:
                print("goal", flush=True)  # the test kills the process once it reads this
                while True:           # drives forever: the process is killed meanwhile
                    time.sleep(0.05)
            handle.succeed()
            return action.Result(success=True, reason="OK", message="done")
        return execute

    rclpy.init()
    node = rclpy.create_node("fake_skills")
    group = ReentrantCallbackGroup()
    servers = [ActionServer(node, a, skill_server_name(s), execute_callback=make(a, s == "navigate"),
                            cancel_callback=lambda _h: CancelResponse.ACCEPT, callback_group=group)
               for s, a in SKILLS.items()]
    ex = MultiThreadedExecutor(num_threads=4)
    ex.add_node(node)
    print("ready", flush=True)
    ex.spin()
""")


def next_line(proc: subprocess.Popen[str], timeout: float) -> str:
    """The process's next stdout line, waiting at most ``timeout`` wall seconds ("" if none)."""
    assert proc.stdout is not None
    ready, _, _ = select.select([proc.stdout], [], [], timeout)
    return proc.stdout.readline().strip() if ready else ""


def test_server_killed_mid_goal() -> None:
    fake = subprocess.Popen([sys.executable, "-c", FAKE_SERVERS], cwd=ROOT, env=ros_env(),
                            stdout=subprocess.PIPE, text=True)
    # the time caps are far off: only noticing that the server left the graph ends the wait
    params = {"skill_timeout": 60.0, "wall_timeout": 60.0, "server_wait": 2.0, "attempts": 2,
              "long_skill_timeout": 60.0}
    try:
        assert next_line(fake, 60.0) == "ready"
        with running(("gpsr_smach.node.executor_node", params)) as nodes:
            client = ExecutorClient("killed_server_client")
            try:
                deadline = time.monotonic() + 60
                while not client.action.server_is_ready() and time.monotonic() < deadline:
                    time.sleep(0.1)
                handle, run = client.send("go to the kitchen and look for the coke")
                assert run.accepted
                assert next_line(fake, 60.0) == "goal", "the navigate goal never reached the fake server"
                fake.kill()               # the navigate goal's result will never come
                fake.wait(timeout=5)
                try:
                    client.result(handle, run, timeout=120)  # the bound: it gives up, it does not hang
                except TimeoutError:
                    assert isinstance(nodes[0], Node)
                    pytest.fail("the command did not end within 120 s; the executor's log ends:\n"
                                + nodes[0].output()[-4000:])
                outcomes = run.summary["outcomes"]
                assert run.summary["outcome"] == "failed"
                assert outcomes[0]["outcome"] == "failed"
                assert outcomes[0]["reason"] == "INTERNAL", outcomes
                assert "stopped answering" in outcomes[0]["message"], outcomes
                # the plan went on: the second task ran (and failed, its servers being gone)
                assert outcomes[1]["outcome"] == "failed" and outcomes[1]["reason"] != "PLAN_STOPPED", outcomes
                assert len(outcomes) == 2   # the plan went on to the second task
                # not stuck: the next command is taken and ends (the servers are gone)
                second = client.execute("go to the kitchen", timeout=60)
                assert second.accepted and second.summary["outcome"] == "failed"
                assert isinstance(nodes[0], Node) and nodes[0].alive()
            finally:
                client.close()
    finally:
        if fake.poll() is None:
            fake.kill()
            fake.wait(timeout=5)
