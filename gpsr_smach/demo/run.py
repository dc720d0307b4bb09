"""The demo's run: a GPSR session in simulation, printed as a dialogue (scripts/demo).

Starts the simulator and the executor in session mode (``mode:=session``: the executor node
itself runs the dialogue loop) as child processes on this process's ROS domain (scripts/demo
claims one and keeps discovery on loopback), then plays the demo's steps (`steps`): before
each of the operator's sentences the world is staged through the simulator's Stage service
and the operator is given that one sentence to say (the simulator's scripted operator says it
when the robot announces it is ready). The dialogue (with sim time), every plan and every
task's outcome are printed as they happen (`printing`); `--json` writes the demo summary.
Child processes are always stopped: SIGINT, then SIGKILL after a bound.
"""

from __future__ import annotations

import argparse
import datetime as dt
import json
import os
import queue
import sys
import tempfile
import threading
import time
from pathlib import Path
from typing import Any

import yaml
from rich.console import Console
from rich.text import Text

from gpsr_smach.demo.printing import Printer, outcome_table, plan_table, speech_line, summary_table
from gpsr_smach.demo.steps import Step, steps_for
from gpsr_smach.node.processes import NodeProcess, clean_shared_memory, console_script
from gpsr_smach.node.ros_env import use_local_ros_env
from gpsr_smach.node.service_calls import call_again
from gpsr_smach.phrases import READY
from sim_bridge.topics import OPERATOR_SPEECH_TOPIC, ROBOT_SPEECH_TOPIC, speech_qos

STOP_WAIT = 8.0          # wall seconds a node has after SIGINT, before harder signals
STEP_WAIT = 300.0        # wall seconds one step may take
START_WAIT = 60.0        # wall seconds for the simulator to come up
CALL_WAIT = 10.0         # wall seconds for one service answer (a lost one is asked again, twice)
END_WAIT = 60.0          # wall seconds for the executor to end the session and write its trace
#: Session events after which the operator's sentence has been dealt with.
STEP_DONE_EVENTS = ("summary", "answer", "check", "finished")
#: The executor's service that drops what the robot learnt (gpsr_smach.node.executor_node).
FORGET_SERVICE = "/gpsr/executor/forget"


class Demo:
    """A ROS node that stages the world, watches the dialogue and prints it."""

    def __init__(self, console: Console, steps: list[Step]) -> None:
        import rclpy
        from rclpy.executors import SingleThreadedExecutor
        from std_msgs.msg import String
        from std_srvs.srv import Trigger

        from gpsr_interfaces.srv import Stage
        from gpsr_smach.node.session_ros import SESSION_TOPIC, session_qos

        self.console, self.steps = console, steps
        self.printer = Printer(console)
        self.rclpy = rclpy
        rclpy.init()
        self.node = rclpy.create_node("gpsr_demo")
        self.stage_client = self.node.create_client(Stage, "/gpsr/sim/stage")
        self.Stage = Stage
        self.forget_client = self.node.create_client(Trigger, FORGET_SERVICE)
        self.Trigger = Trigger
        self.events: queue.Queue[dict[str, Any]] = queue.Queue()
        self.summaries: list[dict[str, Any]] = []
        self.last_speech = 0.0  # the latest sim time stamp of a sentence heard on the speech topics
        self.node.create_subscription(String, ROBOT_SPEECH_TOPIC, self._speech, speech_qos())
        self.node.create_subscription(String, OPERATOR_SPEECH_TOPIC, self._speech, speech_qos())
        self.node.create_subscription(String, SESSION_TOPIC, self._session, session_qos())
        self.executor = SingleThreadedExecutor()
        self.executor.add_node(self.node)
        self.spinner = threading.Thread(target=self.executor.spin, daemon=True)
        self.spinner.start()

    def _speech(self, msg: Any) -> None:
        try:
            d = json.loads(msg.data)
            speaker, text = str(d.get("speaker", "?")), str(d.get("text", ""))
            stamp = float(d.get("stamp", 0.0))
            self.last_speech = max(self.last_speech, stamp)
            if speaker == "robot" and text == READY:
                self.printer.ready(stamp)
            self.printer.add(speech_line(stamp, speaker, text), stamp)
        except (ValueError, TypeError):
            self.printer.add(Text(str(msg.data)))

    def _session(self, msg: Any) -> None:
        try:
            self._show_event(json.loads(msg.data))
        except Exception as exc:  # noqa: BLE001 - printing must never stop the demo
            self.printer.add(Text(f"  (could not show a session event: {exc!r})", style="dim"))

    def _show_event(self, event: dict[str, Any]) -> None:
        kind, data = event.get("kind"), event.get("data") or {}
        # the executor's sim clock (its /clock) lags the simulator's speech stamps a little; a
        # session event answers what was said before it, so it goes after the speech heard so far
        stamp = max(float(event.get("sim_time") or 0.0), self.last_speech)
        if kind == "plan":
            self.printer.add(plan_table(event.get("text", ""), data.get("tasks", [])), stamp)
        elif kind == "summary":
            self.summaries.append(data.get("summary", {}))
            self.printer.add(outcome_table(data.get("summary", {})), stamp)
        elif kind == "not_understood":
            self.printer.add(Text(f"           not understood (attempt {data.get('attempt')}): "
                                  f"{data.get('reason')}", style="red"), stamp)
        self.events.put(event)

    def stage(self, step: Step) -> bool:
        if not self.stage_client.wait_for_service(timeout_sec=START_WAIT):
            return False
        scripts = {"operator": {"commands": [step.say] if step.say else [], "rules": step.rules}}
        req = self.Stage.Request(reset=False, clear_faults=False,
                                 objects=[f"{k}={v}" for k, v in step.objects.items()],
                                 people=step.people_items(),
                                 faults_yaml="", scripts_yaml=yaml.safe_dump(scripts), robot_place="")
        try:
            res = call_again(self.stage_client, req, _wait_future, CALL_WAIT)
        except TimeoutError:
            self.printer.add(Text("  staging timed out", style="red"))
            return False
        if not res.success:
            self.printer.add(Text(f"  staging failed: {res.message}", style="red"))
        return bool(res.success)

    def forget(self) -> bool:
        """The world was staged anew: the robot drops what it learnt (``/gpsr/executor/forget``)."""
        if not self.forget_client.wait_for_service(timeout_sec=START_WAIT):
            self.printer.add(Text("  the executor offers no forget service", style="red"))
            return False
        try:
            res = call_again(self.forget_client, self.Trigger.Request(), _wait_future, CALL_WAIT)
        except TimeoutError:
            res = None
        if res is None or not res.success:
            self.printer.add(Text("  the robot could not forget what it learnt", style="red"))
            return False
        return True

    def wait_step_done(self, step: Step, executor: NodeProcess) -> str:
        """Until the robot has dealt with the sentence ("done"), the session ended ("ended"), the
        executor died ("died") or the step took too long ("timeout")."""
        heard = False
        deadline = time.monotonic() + STEP_WAIT
        while time.monotonic() < deadline:
            try:
                event = self.events.get(timeout=0.5)
            except queue.Empty:
                if not executor.alive:
                    return "died"
                continue
            kind, text = event.get("kind"), str(event.get("text", ""))
            if kind == "finished":
                return "ended"
            if kind == "heard" and text.strip().lower() == step.say.strip().lower():
                heard = True
            elif heard and (kind in STEP_DONE_EVENTS or (kind == "say" and text == READY)):
                return "done"
            elif heard and kind == "not_understood" and int((event.get("data") or {}).get("attempt", 0)) >= 3:
                return "done"
        return "timeout"

    def wait_finished(self, executor: NodeProcess, timeout: float) -> bool:
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline and executor.alive:
            try:
                if self.events.get(timeout=0.5).get("kind") == "finished":
                    return True
            except queue.Empty:
                pass
        return False

    def close(self) -> None:
        self.executor.shutdown(timeout_sec=2.0)
        self.node.destroy_node()
        self.rclpy.try_shutdown()


def _wait_future(future: Any, timeout: float) -> Any:
    """The future's result once done (the demo's spinner thread completes it); TimeoutError after `timeout`."""
    done = threading.Event()
    future.add_done_callback(lambda _f: done.set())
    if not done.wait(timeout):
        raise TimeoutError
    return future.result()


def parse_args(argv: list[str] | None) -> argparse.Namespace:
    p = argparse.ArgumentParser(prog="scripts/demo", description=__doc__.splitlines()[0])
    p.add_argument("--command", help="one command for the operator to give (instead of the demo session)")
    p.add_argument("--arena", default="leipzig_2016", help="arena name or file (default: leipzig_2016)")
    p.add_argument("--session", help="a demo session file (default: the arena's, or one made from its vocabulary)")
    p.add_argument("--profile", default="ideal", help="fault profile of the simulator (default: ideal)")
    p.add_argument("--json", dest="json_path", help="write the demo summary here")
    p.add_argument("--trace", help="rerun recording (default: traces/<date>.rrd)")
    p.add_argument("--gui", action="store_true", help="show the pybullet window")
    p.add_argument("--seed", type=int, default=1)
    return p.parse_args(argv)


def simulator_argv(args: argparse.Namespace, arena: str) -> list[str]:
    return [console_script("simulator"), "--ros-args", "-p", f"arena:={arena}",
            "-p", f"profile:={args.profile}", "-p", f"seed:={args.seed}",
            "-p", f"gui:={'true' if args.gui else 'false'}"]


def executor_argv(args: argparse.Namespace, arena: str, trace: Path, summary_file: Path) -> list[str]:
    """The executor in session mode, ending (and writing the summary and the trace) with the session."""
    return [console_script("executor"), "--ros-args", "-p", f"arena:={arena}", "-p", "use_sim_time:=true",
            "-p", f"profile:={args.profile}", "-p", f"seed:={args.seed}", "-p", f"trace:={trace}",
            "-p", "mode:=session", "-p", "confirm:=true", "-p", "wait_for_door:=true", "-p", "max_silences:=4",
            "-p", "listen_timeout:=8.0",
            "-p", f"session_summary:={summary_file}", "-p", "exit_after_session:=true"]


def play(demo: Demo, steps: list[Step], executor: NodeProcess) -> str:
    """Stage each step and wait until the robot dealt with it: "finished" when the session
    ended as it should, else what went wrong."""
    for i, step in enumerate(steps):
        if i > 0 and not demo.stage(step):
            return f"staging step {i + 1} failed"
        if i > 0 and step.stages and step.forget and not demo.forget():
            return f"the executor did not forget before step {i + 1}"
        ended = demo.wait_step_done(step, executor)
        if ended == "ended" and i == len(steps) - 1:  # "that is all" ended it, as it should
            return "finished"
        if ended != "done":
            return f"step {i + 1} ({step.title or step.say}): {ended}"
    return "finished" if demo.wait_finished(executor, END_WAIT) else "the session did not end"


def report(console: Console, summary: dict[str, Any], ended: str, trace: Path, logs: Path) -> int:
    """Print the demo summary; 0 only when the session finished and the trace was written."""
    counts: dict[str, int] = {}
    for c in summary["commands"]:
        counts[c.get("outcome", "?")] = counts.get(c.get("outcome", "?"), 0) + 1
    console.rule("done")
    console.print(summary_table(summary["commands"]))
    console.print(f"{len(summary['commands'])} command(s): "
                  + (", ".join(f"{n} {k}" for k, n in sorted(counts.items())) or "none")
                  + (f"; trace {trace}" if trace.exists() else "; no trace") + f"; logs in {logs}")
    if ended != "finished":
        console.print(f"the session did not finish: {ended}; see {logs / 'executor.log'}", style="red")
        return 1
    if not trace.exists():
        console.print(f"the executor wrote no trace; see {logs / 'executor.log'}", style="red")
        return 1
    return 0


def main(argv: list[str] | None = None) -> int:
    args = parse_args(argv)
    console = Console(highlight=False)
    use_local_ros_env()
    if "ROS_DOMAIN_ID" not in os.environ:
        console.print("demo: set ROS_DOMAIN_ID (scripts/demo claims one)", style="red")
        return 2
    domain_id = int(os.environ["ROS_DOMAIN_ID"])
    from world_model.arena import ARENAS_DIR, load_arena

    arena_arg = str(Path(args.arena).resolve()) if Path(args.arena).exists() else args.arena
    shipped = not Path(arena_arg).is_absolute() or Path(arena_arg).parent == ARENAS_DIR
    try:
        arena = load_arena(arena_arg)
        steps = steps_for(arena, args.session, args.command, shipped)
    except (OSError, ValueError) as exc:
        console.print(f"demo: {exc}", style="red")
        return 2
    trace = Path(args.trace or f"traces/{dt.datetime.now():%Y-%m-%d_%H%M%S}.rrd").resolve()
    trace.parent.mkdir(parents=True, exist_ok=True)
    logs = Path(tempfile.mkdtemp(prefix="gpsr-demo-"))
    summary_file = logs / "summary.json"
    nodes: list[NodeProcess] = []
    demo: Demo | None = None
    code = 1
    try:
        console.rule(f"GPSR session — arena {arena.name}, profile {args.profile}")
        simulator = NodeProcess("simulator", simulator_argv(args, arena_arg), domain_id, logs / "simulator.log")
        nodes.append(simulator)
        simulator.start()
        demo = Demo(console, steps)
        # the first sentence is staged before the executor starts, so its first "I am ready" is answered
        if not demo.stage(steps[0]):
            console.print(f"the simulator did not come up (log: {simulator.log_path})", style="red")
            return 1
        for step in steps:
            demo.printer.titles.put(step.title)
        executor = NodeProcess("executor", executor_argv(args, arena_arg, trace, summary_file), domain_id,
                               logs / "executor.log")
        nodes.append(executor)
        executor.start()
        ended = play(demo, steps, executor)
        executor.wait(END_WAIT)  # it writes the summary and closes the trace on the way out
        time.sleep(0.3)  # the last sentences
        demo.printer.close()
        summary = {"commands": demo.summaries}
        if summary_file.exists():
            summary = json.loads(summary_file.read_text())
        if args.json_path:
            Path(args.json_path).write_text(json.dumps(summary, indent=2))
        code = report(console, summary, ended, trace, logs)
    except FileNotFoundError as exc:  # a console script is not installed
        console.print(f"demo: {exc}", style="red")
        code = 2
    except KeyboardInterrupt:
        code = 130
    finally:
        if demo is not None:
            demo.printer.close()
            demo.close()
        for node in reversed(nodes):  # the executor first: it still talks to the simulator
            node.stop(STOP_WAIT)
        clean_shared_memory()
    return code


if __name__ == "__main__":
    sys.exit(main())
