"""The demo: a GPSR session in simulation, printed as a dialogue (scripts/demo).

Starts the simulator and the executor in session mode (``mode:=session``: the executor node
itself runs the dialogue loop) as child processes on this process's ROS domain (scripts/demo
claims one and keeps discovery on loopback), then plays a demo session: before each of the
operator's sentences the world is staged through the simulator's Stage service and the
operator is given that one sentence to say (the simulator's scripted operator says it when the
robot announces it is ready). The session comes from a file per arena (`data/demo_session.yaml`
for leipzig_2016, or ``--session FILE``); for any other arena it is made from that arena's own
vocabulary (`session_for_arena`), so an arena written anywhere works. The dialogue (with sim
time), every plan and every task's outcome are printed with rich, as they happen; `--json`
writes the demo summary. Child processes are always stopped: SIGINT, then SIGKILL after a bound.
"""

from __future__ import annotations

import argparse
import datetime as dt
import heapq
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
from rich.console import Console, Group
from rich.padding import Padding
from rich.rule import Rule
from rich.table import Table
from rich.text import Text

from gpsr_smach.ros_env import use_local_ros_env
from gpsr_smach.session import READY
from world_model.reasons import Reason

DEMO_SESSION = Path(__file__).with_name("data") / "demo_session.yaml"
#: The session file of each arena that has one; other arenas get `session_for_arena`.
DEMO_SESSIONS = {"leipzig_2016": DEMO_SESSION}
STOP_WAIT = 8.0          # wall seconds between SIGINT and SIGKILL
STEP_WAIT = 300.0        # wall seconds one step may take
START_WAIT = 60.0        # wall seconds for the simulator to come up
END_WAIT = 60.0          # wall seconds for the executor to end the session and write its trace
#: Session events after which the operator's sentence has been dealt with.
STEP_DONE_EVENTS = ("summary", "answer", "check", "finished")
#: The executor's service that drops what the robot learnt (gpsr_smach.executor_node).
FORGET_SERVICE = "/gpsr/executor/forget"


@dataclass
class Step:
    """One thing the operator says, and the world it needs."""

    say: str
    title: str = ""
    objects: dict[str, str] = field(default_factory=dict)
    people: dict[str, str] = field(default_factory=dict)
    rules: list[dict[str, Any]] = field(default_factory=list)
    #: After staging, the robot forgets what it learnt (the world was staged anew); False when
    #: the staging is the world changing behind its back for it to find out (a belief check).
    forget: bool = True

    @property
    def stages(self) -> bool:
        return bool(self.objects or self.people)


def load_steps(path: Path = DEMO_SESSION) -> list[Step]:
    raw = yaml.safe_load(path.read_text(encoding="utf-8"))
    if not isinstance(raw, dict) or not isinstance(raw.get("steps"), list):
        raise ValueError(f"{path}: a demo session needs a list of steps")
    steps = []
    for s in raw["steps"]:
        staging = s.get("staging") or {}
        steps.append(Step(str(s["say"]), str(s.get("title", "")), dict(staging.get("objects") or {}),
                          dict(staging.get("people") or {}), list(s.get("rules") or []),
                          bool(s.get("forget", True))))
    return steps


def _words(name: str) -> str:
    return name.replace("_", " ")


def session_for_arena(arena: Any) -> list[Step]:
    """A demo session made from an arena's own vocabulary: a question to a person, a fetch and
    delivery with the plan explained, a question about the world, a belief check after the
    object was moved behind the robot's back, a "bring it to me", and the end. Only sentences
    the interpreters understand are kept."""
    from interpretation.interpreter import Interpreter
    from interpretation.requests import RequestInterpreter

    people = [p for p in arena.people.values() if p.present and p.arrives_at is None and not p.route]
    placed = [o for o in arena.objects.values() if o.start and o.start in arena.locations
              and arena.locations[o.start].manipulable]
    steps: list[Step] = []
    if people:
        person = people[0]
        room = person.room
        steps.append(Step(f"find a person in the {_words(room)} and say your name", "a question to a person",
                          people={person.name: room}))
    if people and placed:
        person, obj = people[0], placed[0]
        assert obj.start is not None
        place, room = obj.start, people[0].room
        steps += [
            Step(f"get the {_words(obj.name)} from the {_words(place)} and deliver it to {_words(person.name)} "
                 f"in the {_words(room)}", "fetch and deliver, with the plan explained first",
                 objects={obj.name: place}, people={person.name: room},
                 rules=[{"when_robot_says": "you want me to", "reply": "explain the plan", "times": 1}]),
            Step(f"where is the {_words(obj.name)}", "a question about the world"),
            Step(f"is the {_words(obj.name)} with {_words(person.name)}",
                 f"a belief check (the {_words(obj.name)} was taken from {_words(person.name)} "
                 "behind the robot's back)", objects={obj.name: place}, forget=False),
        ]
    others = [o for o in placed[1:] if o.start != placed[0].start] or placed[1:]
    if others:
        obj = others[0]
        assert obj.start is not None
        steps.append(Step(f"grasp the {_words(obj.name)} from the {_words(obj.start)} and take it to me",
                          "bring it to me", objects={obj.name: obj.start}))
    commands, requests = Interpreter(arena), RequestInterpreter(arena)
    kept = []
    for step in steps:
        request = requests.interpret(step.say)
        if (request is not None and request.ok) or commands.interpret(step.say).ok:
            kept.append(step)
    return kept + [Step("that is all", "the end")]


def steps_for(arena: Any, session: str | None = None, command: str | None = None,
              shipped: bool = True) -> list[Step]:
    """The demo's steps: one command, a session file, the session of a shipped arena, or one
    made from the arena (any other arena file, even one that keeps a shipped arena's name)."""
    if command:
        return [command_step(arena, command), Step("that is all")]
    if session:
        return load_steps(Path(session))
    path = DEMO_SESSIONS.get(arena.name) if shipped else None
    return load_steps(path) if path is not None else session_for_arena(arena)


def command_step(arena: Any, command: str) -> Step:
    """One command, with the world staged as it presumes (the object on the placement it
    names, the person in the room it names); unstaged when it is not understood."""
    from interpretation.generate.truth import staging_of
    from interpretation.interpreter import Interpreter
    from interpretation.results import InterpretationResult

    result = Interpreter(arena).interpret(command)
    if not isinstance(result, InterpretationResult):
        return Step(command, "your command")
    staging = staging_of(result.tasks, arena)
    people = {k: v for k, v in staging.people.items() if k in arena.people}
    return Step(command, "your command", dict(staging.objects), people)


# --------------------------------------------------------------------------- printing


SPEAKER_STYLE = {"robot": "bold cyan", "operator": "bold yellow"}


def speech_line(stamp: float, speaker: str, text: str) -> Table:
    """One line of the dialogue: sim time, who, what (long sentences wrap under the text)."""
    line = Table.grid(padding=(0, 1))
    line.add_column(no_wrap=True)
    line.add_column(no_wrap=True, justify="right", min_width=9)
    line.add_column(ratio=1)
    line.add_row(Text(f"[{stamp:7.1f}s]", style="dim"),
                 Text(f"{speaker}:", style=SPEAKER_STYLE.get(speaker, "bold magenta")), text)
    return line


def plan_table(text: str, tasks: list[dict[str, Any]]) -> Group:
    """The task list of an understood command."""
    table = Table(show_edge=False, header_style="bold", padding=(0, 1))
    table.add_column("step", justify="right")
    table.add_column("action_type", style="green")
    table.add_column("params")
    for t in tasks:
        table.add_row(str(t.get("step")), str(t.get("action_type")), " ".join(map(str, t.get("params", []))))
    return Group(Padding(Text.assemble(("plan", "bold green"), f" for “{text}”"), (0, 0, 0, 11)),
                 Padding(table, (0, 0, 0, 11)))


OUTCOME_STYLE = {"succeeded": "green", "failed": "red", "skipped": "yellow", "cancelled": "yellow",
                 "not_understood": "red"}


def outcome_table(summary: dict[str, Any]) -> Group:
    """How each task of a command went."""
    overall = str(summary.get("outcome", "?"))
    title = Text.assemble(("outcome", "bold"), ": ", (overall, OUTCOME_STYLE.get(overall, "bold")))
    table = Table(show_edge=False, header_style="bold", padding=(0, 1))
    table.add_column("step", justify="right")
    table.add_column("action_type")
    table.add_column("outcome")
    table.add_column("reason / message")
    for o in summary.get("outcomes", []):
        oc = str(o.get("outcome"))
        reason, message = str(o.get("reason") or ""), str(o.get("message") or "")
        why = " — ".join(x for x in (reason if reason != Reason.OK else "", message if message != "done" else "") if x)
        table.add_row(str(o.get("step")), str(o.get("action_type")), Text(oc, OUTCOME_STYLE.get(oc, "")), why)
    return Group(Padding(title, (0, 0, 0, 11)), Padding(table, (0, 0, 0, 11)))


def summary_table(commands: list[dict[str, Any]]) -> Table:
    """The demo summary: each command and how it went."""
    table = Table(title=Text("the session", style="bold"), title_justify="left", show_edge=False,
                  header_style="bold", padding=(0, 1))
    table.add_column("#", justify="right")
    table.add_column("command")
    table.add_column("outcome")
    table.add_column("tasks")
    for i, c in enumerate(commands, 1):
        oc = str(c.get("outcome", "?"))
        tasks = c.get("outcomes", [])
        done = sum(1 for o in tasks if o.get("outcome") == "succeeded")
        table.add_row(str(i), str(c.get("text", "")), Text(oc, OUTCOME_STYLE.get(oc, "")),
                      f"{done}/{len(tasks)}" if tasks else "-")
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


class Printer:
    """Prints the dialogue in sim-time order. Speech (two topics) and session events (a third)
    arrive in no fixed order between topics, so each line waits `HOLD` wall seconds in a buffer
    and lines leave it by sim time stamp (ties: a step's title first, then arrival order) from
    one printing thread. Each step's title goes just before the robot's "I am ready" that asks
    for it."""

    HOLD = 0.5  # wall seconds a line waits for earlier ones from another topic

    def __init__(self, console: Console) -> None:
        self.console = console
        self.titles: queue.Queue[str] = queue.Queue()
        self._lock = threading.Condition()
        self._heap: list[tuple[float, int, int, float, Any]] = []
        self._seq = 0
        self._last = 0.0
        self._closed = False
        self._thread = threading.Thread(target=self._print_loop, name="demo_printer", daemon=True)
        self._thread.start()

    def add(self, renderable: Any, stamp: float | None = None, first: bool = False) -> None:
        """Queue a line at sim time ``stamp`` (None: the latest stamp seen, i.e. now)."""
        with self._lock:
            if stamp is None or stamp <= 0.0:
                stamp = self._last
            self._last = max(self._last, stamp)
            self._seq += 1
            heapq.heappush(self._heap, (stamp, 0 if first else 1, self._seq, time.monotonic(), renderable))
            self._lock.notify()

    def ready(self, stamp: float) -> None:
        """The robot says it is ready: the next step's title goes first."""
        try:
            title = self.titles.get_nowait()
        except queue.Empty:
            return
        if title:
            self.add(Rule(Text(title, style="bold"), align="left"), stamp, first=True)

    def _print_loop(self) -> None:
        with self._lock:
            while True:
                if not self._heap:
                    if self._closed:
                        return
                    self._lock.wait(0.5)
                    continue
                due = self._heap[0][3] + self.HOLD - time.monotonic()
                if due > 0 and not self._closed:
                    self._lock.wait(due)
                    continue
                item = heapq.heappop(self._heap)
                try:
                    self.console.print(item[4])
                except Exception:  # noqa: BLE001 - printing must never stop the demo
                    pass

    def close(self) -> None:
        """Print what is left (in order) and stop the printing thread."""
        with self._lock:
            self._closed = True
            self._lock.notify()
        self._thread.join(5.0)


class Demo:
    """A ROS node that stages the world, watches the dialogue and prints it."""

    def __init__(self, console: Console, steps: list[Step]) -> None:
        import rclpy
        from rclpy.executors import SingleThreadedExecutor
        from std_msgs.msg import String
        from std_srvs.srv import Trigger

        from gpsr_interfaces.srv import Stage
        from gpsr_smach.session_ros import SESSION_TOPIC, session_qos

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
        self.node.create_subscription(String, "/gpsr/speech/robot", self._speech, 50)
        self.node.create_subscription(String, "/gpsr/speech/operator", self._speech, 50)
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
                                 people=[f"{k}={v}" for k, v in step.people.items()],
                                 faults_yaml="", scripts_yaml=yaml.safe_dump(scripts), robot_place="")
        done = threading.Event()
        future = self.stage_client.call_async(req)
        future.add_done_callback(lambda _f: done.set())
        if not done.wait(30.0):
            self.printer.add(Text("  staging timed out", style="red"))
            return False
        res = future.result()
        if not res.success:
            self.printer.add(Text(f"  staging failed: {res.message}", style="red"))
        return bool(res.success)

    def forget(self) -> bool:
        """The world was staged anew: the robot drops what it learnt (``/gpsr/executor/forget``)."""
        if not self.forget_client.wait_for_service(timeout_sec=START_WAIT):
            self.printer.add(Text("  the executor offers no forget service", style="red"))
            return False
        done = threading.Event()
        future = self.forget_client.call_async(self.Trigger.Request())
        future.add_done_callback(lambda _f: done.set())
        if not done.wait(30.0) or future.result() is None or not future.result().success:
            self.printer.add(Text("  the robot could not forget what it learnt", style="red"))
            return False
        return True

    def wait_step_done(self, step: Step, executor: subprocess.Popen[bytes]) -> str:
        """Until the robot has dealt with the sentence ("done"), the session ended ("ended"), the
        executor died ("died") or the step took too long ("timeout")."""
        heard = False
        deadline = time.monotonic() + STEP_WAIT
        while time.monotonic() < deadline:
            try:
                event = self.events.get(timeout=0.5)
            except queue.Empty:
                if executor.poll() is not None:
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

    def wait_finished(self, executor: subprocess.Popen[bytes], timeout: float) -> bool:
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline and executor.poll() is None:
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


def main(argv: list[str] | None = None) -> int:
    args = parse_args(argv)
    console = Console(highlight=False)
    use_local_ros_env()
    if "ROS_DOMAIN_ID" not in os.environ:
        console.print("demo: set ROS_DOMAIN_ID (scripts/demo claims one)", style="red")
        return 2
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
    children = Children()
    demo: Demo | None = None
    code = 1
    try:
        console.rule(f"GPSR session — arena {arena.name}, profile {args.profile}")
        children.start("simulator", [_bin("simulator"), "--ros-args", "-p", f"arena:={arena_arg}",
                                     "-p", f"profile:={args.profile}", "-p", f"seed:={args.seed}",
                                     "-p", f"gui:={'true' if args.gui else 'false'}"], logs / "simulator.log")
        demo = Demo(console, steps)
        # the first sentence is staged before the executor starts, so its first "I am ready" is answered
        if not demo.stage(steps[0]):
            console.print(f"the simulator did not come up (log: {logs / 'simulator.log'})", style="red")
            return 1
        for step in steps:
            demo.printer.titles.put(step.title)
        executor = children.start("executor", [
            _bin("executor"), "--ros-args", "-p", f"arena:={arena_arg}", "-p", "use_sim_time:=true",
            "-p", f"profile:={args.profile}", "-p", f"seed:={args.seed}", "-p", f"trace:={trace}",
            "-p", "mode:=session", "-p", "confirm:=true", "-p", "wait_for_door:=true", "-p", "max_silences:=4",
            "-p", "listen_timeout:=8.0",
            "-p", f"session_summary:={summary_file}", "-p", "exit_after_session:=true"], logs / "executor.log")
        ended = "done"
        for i, step in enumerate(steps):
            if i > 0 and not demo.stage(step):
                ended = f"staging step {i + 1} failed"
                break
            if i > 0 and step.stages and step.forget and not demo.forget():
                ended = f"the executor did not forget before step {i + 1}"
                break
            ended = demo.wait_step_done(step, executor)
            if ended == "ended" and i == len(steps) - 1:  # "that is all" ended it, as it should
                ended = "finished"
                break
            if ended != "done":
                ended = f"step {i + 1} ({step.title or step.say}): {ended}"
                break
        if ended == "done":
            ended = "finished" if demo.wait_finished(executor, END_WAIT) else "the session did not end"
        try:
            executor.wait(END_WAIT)  # it writes the summary and closes the trace on the way out
        except subprocess.TimeoutExpired:
            pass
        time.sleep(0.3)  # the last sentences
        demo.printer.close()
        summary = {"commands": demo.summaries}
        if summary_file.exists():
            summary = json.loads(summary_file.read_text())
        if args.json_path:
            Path(args.json_path).write_text(json.dumps(summary, indent=2))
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
        elif not trace.exists():
            console.print(f"the executor wrote no trace; see {logs / 'executor.log'}", style="red")
        else:
            code = 0
    except KeyboardInterrupt:
        code = 130
    finally:
        if demo is not None:
            demo.printer.close()
            demo.close()
        children.stop()
        subprocess.run([_bin("fastdds"), "shm", "clean"], stdout=subprocess.DEVNULL,
                       stderr=subprocess.DEVNULL, check=False, timeout=30)
    return code


if __name__ == "__main__":
    sys.exit(main())
