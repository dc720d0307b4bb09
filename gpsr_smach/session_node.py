"""Running a GPSR session on ROS 2: the dialogue machine over the skill servers.

`run_session` is what the executor node's session mode calls (it owns the node, the skill
context, the world model and a `CommandRunner`). `main` runs the same session as a node of its
own (console use and the demo) whose commands go to the executor's `/gpsr/execute_command`
action, so it works with any executor that offers that action.

Parameters: arena, confirm (bool), wait_for_door (bool), waiting_pose (bool), max_silences,
listen_timeout (sim s), command_timeout (wall s), summary (a JSON file for the demo summary).
"""

from __future__ import annotations

import json
import sys
import threading
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

from gpsr_smach.session import Session, SessionConfig, SessionEvent, SessionReport
from gpsr_smach.session_ros import SESSION_TOPIC, RosSessionRobot, event_json
from interpretation.interpreter import Interpreter
from interpretation.requests import RequestInterpreter
from interpretation.results import InterpretationResult
from states.skill_context import SkillContext
from world_model.arena import load_arena
from world_model.world import WorldModel


class ActionCommandRunner:
    """`CommandRunner` that sends the command to `/gpsr/execute_command` and waits (bounded)."""

    def __init__(self, node: Any, timeout: float = 600.0, server_wait: float = 30.0) -> None:
        from rclpy.action import ActionClient

        from gpsr_interfaces.action import ExecuteCommand

        self.node, self.timeout, self.server_wait = node, timeout, server_wait
        self.action = ExecuteCommand
        self.client = ActionClient(node, ExecuteCommand, "/gpsr/execute_command")

    def run(self, text: str, result: InterpretationResult) -> dict[str, Any]:
        failed = {"text": text, "tasks": result.tasks.to_list(), "outcomes": [], "outcome": "failed"}
        if not self.client.wait_for_server(timeout_sec=self.server_wait):
            return failed | {"message": "the executor's /gpsr/execute_command is not available"}
        sent = self.client.send_goal_async(self.action.Goal(text=text))
        handle = _wait(sent, 10.0)
        if handle is None or not handle.accepted:
            return failed | {"message": "the executor rejected the command"}
        done = _wait(handle.get_result_async(), self.timeout)
        if done is None:
            handle.cancel_goal_async()
            return failed | {"outcome": "cancelled", "message": "the command took too long"}
        res = done.result
        try:
            summary: dict[str, Any] = json.loads(res.summary_json)
        except (ValueError, TypeError):
            summary = failed | {"outcome": res.outcome, "message": res.message}
        return summary


def _wait(future: Any, timeout: float) -> Any:
    event = threading.Event()
    future.add_done_callback(lambda _f: event.set())
    if not event.wait(timeout):
        return None
    return future.result()


def run_session(ctx: SkillContext, runner: Any, arena: Any, config: SessionConfig,
                publish: Callable[[str], None] | None = None,
                interpreter: Interpreter | None = None) -> SessionReport:
    """Run one dialogue session on the robot's skills until the operator is done."""
    observers = []
    if publish is not None:
        def observe(event: SessionEvent) -> None:
            publish(event_json(event))
        observers.append(observe)
    session = Session(RosSessionRobot(ctx), runner, interpreter or Interpreter(arena),
                      RequestInterpreter(arena), ctx.world, config, observers=observers)
    return session.run()


def main(args: list[str] | None = None) -> int:
    import rclpy
    from rclpy.executors import MultiThreadedExecutor
    from rclpy.parameter import Parameter
    from std_msgs.msg import String

    rclpy.init(args=args)
    node = rclpy.create_node("gpsr_session", parameter_overrides=[Parameter("use_sim_time", value=True)])
    params: dict[str, Any] = {"arena": "leipzig_2016", "confirm": True, "wait_for_door": False, "waiting_pose": True,
              "max_silences": 3, "listen_timeout": 20.0, "command_timeout": 600.0, "summary": ""}
    for name, default in params.items():
        params[name] = node.declare_parameter(name, default).value
    arena = load_arena(str(params["arena"]) or "leipzig_2016")
    world = WorldModel(arena)
    executor = MultiThreadedExecutor(num_threads=4)
    executor.add_node(node)
    spinner = threading.Thread(target=executor.spin, daemon=True)
    spinner.start()
    pub = node.create_publisher(String, SESSION_TOPIC, 50)
    ctx = SkillContext(node, world)
    code = 0
    try:
        missing = ctx.wait_for_servers(30.0, ("say", "listen", "navigate"))
        if missing:
            print(f"session: no skill server for {', '.join(missing)}", file=sys.stderr)
            return 3
        deadline = time.monotonic() + 10.0
        while ctx.sim_now() <= 0.0 and time.monotonic() < deadline:  # wait for the first /clock
            time.sleep(0.05)
        config = SessionConfig(confirm=bool(params["confirm"]), wait_for_door=bool(params["wait_for_door"]),
                               go_to_waiting_pose=bool(params["waiting_pose"]),
                               max_silences=int(params["max_silences"]),
                               listen_timeout=float(params["listen_timeout"]))
        runner = ActionCommandRunner(node, float(params["command_timeout"]))
        report = run_session(ctx, runner, arena, config, lambda s: pub.publish(String(data=s)))
        if params["summary"]:
            Path(str(params["summary"])).write_text(json.dumps(report.summary(), indent=2))
        time.sleep(0.3)  # let the last events go out
    except KeyboardInterrupt:
        code = 130
    finally:
        ctx.destroy()
        executor.shutdown(timeout_sec=2.0)
        node.destroy_node()
        rclpy.try_shutdown()
    return code


if __name__ == "__main__":
    sys.exit(main())
