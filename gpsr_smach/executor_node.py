"""The executor node: `/gpsr/execute_command` on the `Executor` core, over ROS 2.

    executor --ros-args -p arena:=leipzig_2016 -p use_sim_time:=true -p attempts:=4

Offers the ExecuteCommand action at ``/gpsr/execute_command`` (feedback: the active state
path; result: the command summary, typed and as ``summary_json``; a goal that arrives while
another runs is rejected, and the reason is logged and published on the status topic),
publishes `ExecutorStatus` on ``/gpsr/executor/status``, serves the SMACH introspection
topics of each running plan under ``/gpsr``, keeps the robot's believed pose from
``/gpsr/robot/pose``, and shuts down cleanly on SIGINT and SIGTERM (a running command is
cancelled first, its goals too, within bounds).

Parameters: ``arena`` (a shipped arena name or a file), ``profile`` (logged only),
``trace`` (a .rrd path, "" for none), ``seed`` (logged), the behaviours (``recovery``,
``skip_navigation``, ``ask_for``, ``viewpoints``, ``retries``, ``announce_failures``,
``go_on``, ``preconditions``, ``attempts``), the bounds (``skill_timeout`` sim seconds,
``wall_timeout`` wall seconds (0: the same number), ``long_skill_timeout``, ``server_wait``,
``command_timeout``), ``introspection`` (bool) and ``object_priors`` (bool: false starts
without believing the arena's object placements).
"""

from __future__ import annotations

import json
import logging
import math
import signal
import sys
import threading
import time
from collections.abc import Callable
from dataclasses import replace
from typing import Any

import rclpy
from rclpy.action import ActionServer, CancelResponse, GoalResponse
from rclpy.callback_groups import ReentrantCallbackGroup
from rclpy.executors import ExternalShutdownException, MultiThreadedExecutor
from rclpy.node import Node
from rclpy.signals import SignalHandlerOptions

from gpsr_smach.behaviours import Behaviours
from gpsr_smach.compiler import PLAN_LABEL, CompiledPlan
from gpsr_smach.errors import BusyError
from gpsr_smach.executor import CommandSummary, Executor
from gpsr_smach.ros_types import ExecuteCommand, ExecutorStatus, RobotPose, TaskMsg, TaskOutcomeMsg
from states.skill_context import SkillConfig, SkillContext
from world_model.arena import Pose2D, load_arena
from world_model.beliefs import OBJECT, PRIOR, STATUS_UNKNOWN, Item
from world_model.world import WorldModel, WorldModelError

log = logging.getLogger(__name__)

COMMAND_ACTION = "/gpsr/execute_command"
STATUS_TOPIC = "/gpsr/executor/status"
POSE_TOPIC = "/gpsr/robot/pose"
SHUTDOWN_WAIT = 8.0   # wall seconds a running command gets to stop on shutdown

PARAMETERS: dict[str, Any] = {
    "arena": "leipzig_2016", "profile": "ideal", "trace": "", "seed": 0,
    "recovery": True, "skip_navigation": True, "ask_for": True, "viewpoints": True, "retries": True,
    "announce_failures": True, "go_on": True, "preconditions": True, "attempts": 4,
    "skill_timeout": 120.0, "wall_timeout": 0.0, "long_skill_timeout": 300.0, "server_wait": 10.0,
    "command_timeout": 1800.0, "introspection": True, "object_priors": True,
}
BEHAVIOUR_NAMES = ("skip_navigation", "ask_for", "viewpoints", "retries", "announce_failures", "go_on",
                   "preconditions", "attempts")


class ExecutorNode(Node):
    """The ROS face of one `Executor` (see the module docstring)."""

    def __init__(self, **overrides: Any) -> None:
        super().__init__("gpsr_executor", automatically_declare_parameters_from_overrides=False)
        for name, default in PARAMETERS.items():
            self.declare_parameter(name, overrides.get(name, default))
        p = {name: self.get_parameter(name).value for name in PARAMETERS}
        self.params = p
        arena = load_arena(str(p["arena"]))
        self.arena = arena
        self.world = WorldModel(arena)
        if not p["object_priors"]:
            forget_object_priors(self.world)
        behaviour_params = {"recovery": bool(p["recovery"])}
        overridden = {n for n in BEHAVIOUR_NAMES if n in overrides or self._set_on_command_line(n)}
        behaviour_params.update({n: p[n] for n in overridden})
        self.behaviours = Behaviours.from_params(behaviour_params)
        wall = float(p["wall_timeout"]) or None
        config = SkillConfig.with_timeouts(self.behaviours.budget, float(p["skill_timeout"]), wall,
                                           float(p["server_wait"]), float(p["long_skill_timeout"]))
        self.ctx = SkillContext(self, self.world, config)
        from interpretation.interpreter import Interpreter
        self.core = Executor(self.ctx, Interpreter(arena), self.behaviours,
                                 command_timeout=float(p["command_timeout"]))
        self.core.observers.append(self._on_event)
        self.core.plan_hooks.append(self._introspect)
        self._group = ReentrantCallbackGroup()
        self._status_pub = self.create_publisher(ExecutorStatus, STATUS_TOPIC, 10)
        self.create_subscription(RobotPose, POSE_TOPIC, self._on_pose, 10, callback_group=self._group)
        self._reserve = threading.Lock()
        self._reserved = False
        self._state = "idle"
        self._server = ActionServer(self, ExecuteCommand, COMMAND_ACTION, execute_callback=self._execute,
                                    goal_callback=self._on_goal, cancel_callback=self._on_cancel,
                                    callback_group=self._group)
        self._recorder = self._open_trace(str(p["trace"]))
        self.get_logger().info(
            f"executor ready: arena {arena.name}, profile {p['profile']}, seed {p['seed']}, "
            f"behaviours {self.behaviours}, skill timeout {p['skill_timeout']} s")
        self._publish_status()

    def _set_on_command_line(self, name: str) -> bool:
        return any(f"{name}:=" in arg for arg in sys.argv)

    # ------------------------------------------------------------------ action

    def _on_goal(self, goal: Any) -> GoalResponse:
        with self._reserve:
            if self._reserved or self.core.busy:
                reason = f"rejected '{goal.text}': busy with '{self.core.text}'"
                self.get_logger().warning(reason)
                self._publish_status(note=reason)
                return GoalResponse.REJECT
            self._reserved = True
        return GoalResponse.ACCEPT

    def _on_cancel(self, _handle: Any) -> CancelResponse:
        self.core.cancel()
        return CancelResponse.ACCEPT

    def _execute(self, handle: Any) -> Any:
        text = str(handle.request.text)

        def feedback(path: str, step: int, action_type: str) -> None:
            msg = ExecuteCommand.Feedback(active_path=path, step=step, action_type=action_type)
            try:
                handle.publish_feedback(msg)
            except Exception:  # the goal may be gone
                pass
            self._publish_status()

        try:
            self._state = "executing"
            self._publish_status()
            if handle.is_cancel_requested:
                summary = CommandSummary(text, outcome="cancelled", message="cancelled before it started")
            else:
                summary = self.core.execute_command(text, on_feedback=feedback)
        except BusyError as exc:
            summary = CommandSummary(text, outcome="failed", message=str(exc))
        except Exception as exc:  # never let a command take the node down
            self.get_logger().error(f"command '{text}' failed: {exc!r}")
            summary = CommandSummary(text, outcome="failed", message=f"internal error: {exc}")
        finally:
            with self._reserve:
                self._reserved = False
            self._state = "idle"
            self._publish_status()
        result = summary_to_result(summary)
        try:
            if summary.outcome == "cancelled" and handle.is_cancel_requested:
                handle.canceled()
            elif summary.outcome in ("succeeded",):
                handle.succeed()
            else:
                handle.abort()
        except Exception:
            pass
        self.get_logger().info(f"command '{text}': {summary.outcome} ({summary.message})")
        return result

    # ------------------------------------------------------------------ status, pose, introspection

    def _publish_status(self, note: str = "") -> None:
        msg = ExecutorStatus()
        msg.stamp = self.get_clock().now().to_msg()
        msg.mode = "command"
        msg.state = self._state
        msg.text = self.core.text if not note else note
        msg.active_path = self.core.active_path
        plan = self.core.plan
        path = self.core.active_path
        if plan is not None and path.startswith(PLAN_LABEL + "/STEP_"):
            try:
                msg.step = int(path.split("/")[1].split("_")[1])
                msg.action_type = plan.context.runs[msg.step].action_type
            except (ValueError, KeyError, IndexError):
                pass
        try:
            self._status_pub.publish(msg)
        except Exception:
            pass

    def _on_pose(self, msg: Any) -> None:
        robot = self.world.robot
        pose = Pose2D(float(msg.x), float(msg.y), float(msg.yaw))
        if robot.pose is not None and robot.pose.distance_to(pose) < 0.05 and \
                abs(math.remainder(robot.pose.yaw - pose.yaw, math.tau)) < 0.05 and (msg.room or None) == robot.room:
            return
        try:
            self.world.set_robot_pose(pose, max(self.ctx.sim_now(), self.world.now), room=msg.room or None)
        except (WorldModelError, ValueError):
            pass

    def _introspect(self, plan: CompiledPlan) -> Callable[[], None] | None:
        if self._recorder is not None:
            try:
                self._recorder.record_machine(plan.machine, PLAN_LABEL)
            except Exception:
                pass
        if not self.params["introspection"]:
            return None
        try:
            from gpsr_smach.introspection.server import IntrospectionServer
        except ImportError:
            return None
        server = IntrospectionServer(self, plan.machine, root_path=PLAN_LABEL, prefix="/gpsr")
        server.start()
        return server.stop

    # ------------------------------------------------------------------ tracing

    def _open_trace(self, path: str) -> Any:
        if not path:
            return None
        try:
            from gpsr_smach.tracing import TraceConfig, open_recorder
            recorder = open_recorder(TraceConfig(path=path))
            recorder.record_arena(self.arena)
            return recorder
        except Exception as exc:
            self.get_logger().warning(f"no trace: {exc}")
            return None

    def _on_event(self, event: Any) -> None:
        if event.kind == "skill" and event.name == "result":
            d = event.data
            self.get_logger().info(f"{d.get('label')} ({d.get('skill')}) attempt {d.get('attempt')}: "
                                   f"{d.get('outcome')} {d.get('reason')} {d.get('message')}")
        elif event.kind == "skill" and event.name == "speech":
            self.get_logger().info(f"{event.data.get('speaker')} said: {event.data.get('text')}")
        rec = self._recorder
        if rec is None:
            return
        try:
            rec.set_sim_time(event.sim_time)
            if event.kind == "machine" and event.source is not None:
                rec.record_machine_event(event.source)
            elif event.kind == "skill":
                d = event.data
                if event.name == "goal":
                    rec.record_action_goal(d["skill"], d.get("goal", {}))
                elif event.name == "feedback":
                    rec.record_action_feedback(d["skill"], d.get("feedback", {}))
                elif event.name == "result":
                    rec.record_action_result(d["skill"], d.get("outcome") == "succeeded", d.get("reason", ""),
                                             d.get("message", ""))
                elif event.name == "speech":
                    rec.record_speech(d.get("speaker", "robot"), d.get("text", ""))
            elif event.kind == "belief" and event.source is not None:
                rec.record_belief_event(event.source)
            elif event.kind == "command" and event.name == "started":
                rec.record_command(event.data.get("text", ""))
            elif event.kind == "command" and event.name == "finished":
                rec.record_command_result(event.data)
        except Exception:
            pass

    def close(self) -> None:
        if self._recorder is not None:
            try:
                self._recorder.flush()
                close = getattr(self._recorder, "close", None)
                if close is not None:
                    close()
            except Exception:
                pass
        self.core.close()
        self._server.destroy()
        self.ctx.destroy()


def forget_object_priors(world: WorldModel) -> None:
    """Start without the arena's object placements: the robot knows no object's place until
    it sees it or is told (parameter ``object_priors:=false``)."""
    snap = world.snapshot()
    items = {name: (Item(OBJECT, name, STATUS_UNKNOWN, item.attributes, provenance=item.provenance)
                    if item.type == OBJECT and item.provenance.source == PRIOR else item)
             for name, item in snap.items.items()}
    world.restore(replace(snap, items=items))


def summary_to_result(summary: CommandSummary) -> Any:
    """The ExecuteCommand result of a command summary (typed fields + summary_json)."""
    result = ExecuteCommand.Result()
    result.outcome = summary.outcome
    result.message = summary.message
    result.summary_json = json.dumps(summary.to_dict())
    for t in summary.tasks:
        result.tasks.append(TaskMsg(plan=str(t.get("plan", "user_speech")), action_type=str(t["action_type"]),
                                    params=[str(x) for x in t.get("params", [])], step=int(t.get("step", 0))))
    for o in summary.outcomes:
        result.outcomes.append(TaskOutcomeMsg(step=int(o["step"]), action_type=str(o["action_type"]),
                                              outcome=str(o["outcome"]), reason=str(o.get("reason", "")),
                                              message=str(o.get("message", ""))))
    return result


def main(args: list[str] | None = None) -> int:
    """Console script ``executor``: run the node until SIGINT/SIGTERM."""
    logging.basicConfig(level=logging.INFO, format="[%(levelname)s] [%(name)s] %(message)s")
    rclpy.init(args=args, signal_handler_options=SignalHandlerOptions.NO)
    stop = threading.Event()

    def on_signal(_signum: int, _frame: Any) -> None:
        stop.set()
    signal.signal(signal.SIGINT, on_signal)
    signal.signal(signal.SIGTERM, on_signal)
    try:
        node = ExecutorNode()
    except Exception as exc:
        print(f"executor: {exc}", file=sys.stderr)
        rclpy.try_shutdown()
        return 1
    executor = MultiThreadedExecutor(num_threads=8)
    executor.add_node(node)
    spinner = threading.Thread(target=_spin, args=(executor,), daemon=True)
    spinner.start()
    try:
        while not stop.wait(0.2):
            if not rclpy.ok():
                break
    finally:
        node.get_logger().info("shutting down")
        if node.core.cancel():  # stop the running command (and its goals) first
            deadline = time.monotonic() + SHUTDOWN_WAIT
            while node.core.busy and time.monotonic() < deadline:
                time.sleep(0.05)
        executor.shutdown(timeout_sec=2.0)
        spinner.join(timeout=3.0)
        node.close()
        node.destroy_node()
        rclpy.try_shutdown()
    return 0


def _spin(executor: MultiThreadedExecutor) -> None:
    try:
        executor.spin()
    except (ExternalShutdownException, KeyboardInterrupt):
        pass
    except Exception:
        log.exception("executor spin failed")


if __name__ == "__main__":
    sys.exit(main())
