"""The demo: a GPSR session in simulation, printed as a dialogue (scripts/demo).

Starts the simulator, the executor and the session as child processes on this process's ROS
domain (scripts/demo claims one and keeps discovery on loopback), then plays the demo session
(`data/demo_session.yaml`): before each of the operator's sentences the world is staged through
the simulator's Stage service and the operator is given that one sentence to say (the
simulator's scripted operator says it when the robot announces it is ready). The dialogue (with
sim time), every plan and every task's outcome are printed with rich; `--json` writes the demo
summary. Child processes are always stopped: SIGINT, then SIGKILL after a bound.
"""

from __future__ import annotations

import argparse
import datetime as dt
import json
import os
import queue
import signal
import subprocess
import sys
import tempfile
import threading
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml
from rich.console import Console
from rich.table import Table
from rich.text import Text

from gpsr_smach.session import READY

DEMO_SESSION = Path(__file__).with_name("data") / "demo_session.yaml"
STOP_WAIT = 8.0          # wall seconds between SIGINT and SIGKILL
STEP_WAIT = 300.0        # wall seconds one step may take
START_WAIT = 60.0        # wall seconds for the simulator to come up


@dataclass
class Step:
    """One thing the operator says, and the world it needs."""

    say: str
    title: str = ""
    objects: dict[str, str] = field(default_factory=dict)
    people: dict[str, str] = field(default_factory=dict)
    rules: list[dict[str, Any]] = field(default_factory=list)


def load_steps(path: Path = DEMO_SESSION) -> list[Step]:
    raw = yaml.safe_load(path.read_text(encoding="utf-8"))
    steps = []
    for s in raw["steps"]:
        staging = s.get("staging") or {}
        steps.append(Step(str(s["say"]), str(s.get("title", "")), dict(staging.get("objects") or {}),
                          dict(staging.get("people") or {}), list(s.get("rules") or [])))
    return steps


# --------------------------------------------------------------------------- printing


SPEAKER_STYLE = {"robot": "bold cyan", "operator": "bold yellow"}


def speech_line(stamp: float, speaker: str, text: str) -> Text:
    """One line of the dialogue: sim time, who, what."""
    line = Text(f"[{stamp:7.1f}s] ", style="dim")
    line.append(f"{speaker:>8}: ", style=SPEAKER_STYLE.get(speaker, "bold magenta"))
    line.append(text)
    return line


def plan_table(text: str, tasks: list[dict[str, Any]]) -> Table:
    """The task list of an understood command."""
    table = Table(title=f"plan for “{text}”", title_justify="left", show_edge=False, header_style="bold")
    table.add_column("step", justify="right")
    table.add_column("action_type", style="green")
    table.add_column("params")
    for t in tasks:
        table.add_row(str(t.get("step")), str(t.get("action_type")), " ".join(map(str, t.get("params", []))))
    return table


OUTCOME_STYLE = {"succeeded": "green", "failed": "red", "skipped": "yellow", "cancelled": "yellow",
                 "not_understood": "red"}


def outcome_table(summary: dict[str, Any]) -> Table:
    """How each task of a command went."""
    overall = str(summary.get("outcome", "?"))
    table = Table(title=Text.assemble("outcome: ", (overall, OUTCOME_STYLE.get(overall, "bold"))),
                  title_justify="left", show_edge=False, header_style="bold")
    table.add_column("step", justify="right")
    table.add_column("action_type")
    table.add_column("outcome")
    table.add_column("reason / message")
    for o in summary.get("outcomes", []):
        oc = str(o.get("outcome"))
        why = " — ".join(x for x in (str(o.get("reason") or ""), str(o.get("message") or "")) if x)
        table.add_row(str(o.get("step")), str(o.get("action_type")), Text(oc, OUTCOME_STYLE.get(oc, "")), why)
    return table


# --------------------------------------------------------------------------- processes


@dataclass
class Children:
    """Child processes, each in its own process group; `stop` ends them all, bounded."""

    procs: list[tuple[str, subprocess.Popen[bytes]]] = field(default_factory=list)

    def start(self, name: str, argv: list[str], log: Path) -> subprocess.Popen[bytes]:
        out = log.open("wb")
        proc = subprocess.Popen(argv, stdout=out, stderr=subprocess.STDOUT, start_new_session=True)
        self.procs.append((name, proc))
        return proc

    def stop(self) -> None:
        for _name, p in self.procs:
            if p.poll() is None:
                try:
                    os.killpg(p.pid, signal.SIGINT)
                except ProcessLookupError:
                    pass
        deadline = time.monotonic() + STOP_WAIT
        for _name, p in self.procs:
            try:
                p.wait(max(0.1, deadline - time.monotonic()))
            except subprocess.TimeoutExpired:
                try:
                    os.killpg(p.pid, signal.SIGKILL)
                except ProcessLookupError:
                    pass
                p.wait(5)


def _bin(name: str) -> str:
    here = Path(sys.executable).parent / name
    return str(here) if here.exists() else name


# --------------------------------------------------------------------------- the demo


class Demo:
    """A ROS node that stages the world, watches the dialogue and prints it."""

    def __init__(self, console: Console, steps: list[Step]) -> None:
        import rclpy
        from rclpy.executors import MultiThreadedExecutor
        from std_msgs.msg import String

        from gpsr_interfaces.srv import Stage
        from gpsr_smach.session_ros import SESSION_TOPIC

        self.console, self.steps = console, steps
        self.rclpy = rclpy
        rclpy.init()
        self.node = rclpy.create_node("gpsr_demo")
        self.stage_client = self.node.create_client(Stage, "/gpsr/sim/stage")
        self.Stage = Stage
        self.events: queue.Queue[dict[str, Any]] = queue.Queue()
        self.summaries: list[dict[str, Any]] = []
        self.node.create_subscription(String, "/gpsr/speech/robot", self._speech, 50)
        self.node.create_subscription(String, "/gpsr/speech/operator", self._speech, 50)
        self.node.create_subscription(String, SESSION_TOPIC, self._session, 50)
        self.executor = MultiThreadedExecutor(num_threads=3)
        self.executor.add_node(self.node)
        self.spinner = threading.Thread(target=self.executor.spin, daemon=True)
        self.spinner.start()

    def _speech(self, msg: Any) -> None:
        try:
            d = json.loads(msg.data)
            self.console.print(speech_line(float(d.get("stamp", 0.0)), str(d.get("speaker", "?")),
                                           str(d.get("text", ""))))
        except (ValueError, TypeError):
            self.console.print(Text(str(msg.data)))

    def _session(self, msg: Any) -> None:
        try:
            self._show_event(json.loads(msg.data))
        except Exception as exc:  # noqa: BLE001 - printing must never stop the demo
            self.console.print(Text(f"  (could not show a session event: {exc!r})", style="dim"))

    def _show_event(self, event: dict[str, Any]) -> None:
        kind, data = event.get("kind"), event.get("data") or {}
        if kind == "plan":
            self.console.print(plan_table(event.get("text", ""), data.get("tasks", [])))
        elif kind == "summary":
            self.summaries.append(data.get("summary", {}))
            self.console.print(outcome_table(data.get("summary", {})))
        elif kind == "not_understood":
            self.console.print(Text(f"  not understood (attempt {data.get('attempt')}): {data.get('reason')}",
                                    style="red"))
        self.events.put(event)

    def stage(self, step: Step) -> bool:
        if not self.stage_client.wait_for_service(timeout_sec=START_WAIT):
            return False
        scripts = {"operator": {"commands": [step.say], "rules": step.rules}}
        req = self.Stage.Request(reset=False, clear_faults=False,
                                 objects=[f"{k}={v}" for k, v in step.objects.items()],
                                 people=[f"{k}={v}" for k, v in step.people.items()],
                                 faults_yaml="", scripts_yaml=yaml.safe_dump(scripts), robot_place="")
        done = threading.Event()
        future = self.stage_client.call_async(req)
        future.add_done_callback(lambda _f: done.set())
        if not done.wait(30.0):
            self.console.print(Text("  staging timed out", style="red"))
            return False
        res = future.result()
        if not res.success:
            self.console.print(Text(f"  staging failed: {res.message}", style="red"))
        return bool(res.success)

    def wait_step_done(self, step: Step, session: subprocess.Popen[bytes]) -> str:
        """Until the robot handled the sentence and is ready again (or the session ended)."""
        heard = False
        deadline = time.monotonic() + STEP_WAIT
        while time.monotonic() < deadline:
            if session.poll() is not None:
                return "ended"
            try:
                event = self.events.get(timeout=0.5)
            except queue.Empty:
                continue
            kind, text = event.get("kind"), str(event.get("text", ""))
            if kind == "heard" and text.strip().lower() == step.say.strip().lower():
                heard = True
            elif kind == "finished":
                return "ended"
            elif heard and kind == "say" and text == READY:
                return "done"
        return "timeout"

    def close(self) -> None:
        self.executor.shutdown(timeout_sec=2.0)
        self.node.destroy_node()
        self.rclpy.try_shutdown()


def parse_args(argv: list[str] | None) -> argparse.Namespace:
    p = argparse.ArgumentParser(prog="scripts/demo", description=__doc__.splitlines()[0])
    p.add_argument("--command", help="one command for the operator to give (instead of the demo session)")
    p.add_argument("--arena", default="leipzig_2016", help="arena name or file (default: leipzig_2016)")
    p.add_argument("--profile", default="ideal", help="fault profile of the simulator (default: ideal)")
    p.add_argument("--json", dest="json_path", help="write the demo summary here")
    p.add_argument("--trace", help="rerun recording (default: traces/<date>.rrd)")
    p.add_argument("--gui", action="store_true", help="show the pybullet window")
    p.add_argument("--seed", type=int, default=1)
    return p.parse_args(argv)


def main(argv: list[str] | None = None) -> int:
    args = parse_args(argv)
    console = Console(highlight=False)
    os.environ.setdefault("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST")
    if "ROS_DOMAIN_ID" not in os.environ:
        console.print("demo: set ROS_DOMAIN_ID (scripts/demo claims one)", style="red")
        return 2
    steps = [Step(args.command, "your command"), Step("that is all")] if args.command else load_steps()
    trace = Path(args.trace or f"traces/{dt.datetime.now():%Y-%m-%d_%H%M%S}.rrd")
    trace.parent.mkdir(parents=True, exist_ok=True)
    arena = str(Path(args.arena).resolve()) if Path(args.arena).exists() else args.arena
    logs = Path(tempfile.mkdtemp(prefix="gpsr-demo-"))
    summary_file = logs / "summary.json"
    children = Children()
    demo: Demo | None = None
    code = 1
    try:
        console.rule(f"GPSR session — arena {Path(arena).stem}, profile {args.profile}")
        children.start("simulator", [_bin("simulator"), "--ros-args", "-p", f"arena:={arena}",
                                     "-p", f"profile:={args.profile}", "-p", f"seed:={args.seed}",
                                     "-p", f"gui:={'true' if args.gui else 'false'}"], logs / "simulator.log")
        if _executor_available():
            children.start("executor", [_bin("executor"), "--ros-args", "-p", f"arena:={arena}",
                                        "-p", "use_sim_time:=true", "-p", f"trace:={trace}"],
                           logs / "executor.log")
        else:
            console.print("executor node not built yet: commands will be reported as failed", style="yellow")
        demo = Demo(console, steps)
        if not demo.stage(Step("")):
            console.print(f"the simulator did not come up (log: {logs / 'simulator.log'})", style="red")
            return 1
        session = children.start("session", [sys.executable, "-m", "gpsr_smach.session_node", "--ros-args",
                                             "-p", f"arena:={arena}", "-p", "max_silences:=4",
                                             "-p", "listen_timeout:=8.0", "-p", f"summary:={summary_file}"],
                                 logs / "session.log")
        for step in steps:
            if step.title:
                console.rule(Text(step.title, style="bold"), align="left")
            demo.stage(step)
            if demo.wait_step_done(step, session) != "done":
                break
        session.wait(60)
        summary = {"commands": demo.summaries}
        if summary_file.exists():
            summary = json.loads(summary_file.read_text())
        if args.json_path:
            Path(args.json_path).write_text(json.dumps(summary, indent=2))
        counts: dict[str, int] = {}
        for c in summary["commands"]:
            counts[c.get("outcome", "?")] = counts.get(c.get("outcome", "?"), 0) + 1
        console.rule("done")
        console.print(f"{len(summary['commands'])} command(s): "
                      + (", ".join(f"{n} {k}" for k, n in sorted(counts.items())) or "none")
                      + f"; logs in {logs}" + (f"; trace {trace}" if trace.exists() else ""))
        code = 0
    except KeyboardInterrupt:
        code = 130
    finally:
        if demo is not None:
            demo.close()
        children.stop()
        subprocess.run([_bin("fastdds"), "shm", "clean"], stdout=subprocess.DEVNULL,
                       stderr=subprocess.DEVNULL, check=False, timeout=30)
    return code


def _executor_available() -> bool:
    import importlib.util

    return importlib.util.find_spec("gpsr_smach.executor_node") is not None


if __name__ == "__main__":
    sys.exit(main())
