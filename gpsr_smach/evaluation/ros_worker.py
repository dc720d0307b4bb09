"""One evaluation worker on ROS: its own domain, simulator and executor, and an action client.

Per command: stage the world from the command's ground truth (``/gpsr/sim/stage``:
reset, objects, people), read the sim clock (``/gpsr/sim/ground_truth``), send the
text to ``/gpsr/execute_command`` and wait for the command summary, read the clock
again. Every wait is bounded in wall time. When a node has died (or the executor
does not answer within the per-command cap and a cancel), the command is recorded
as failed with reason INTERNAL (TIMEOUT for the cap), the worker's nodes are
restarted, and the run goes on.

The client side lives in the evaluation process: one rclpy context per worker,
initialised with the worker's domain id, spun by the worker's thread only.
"""

from __future__ import annotations

import enum
import json
import math
import threading
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from ..node.processes import NodeProcess, console_script
from ..node.ros_env import use_local_ros_env
from ..node.service_calls import call_again
from .config import EvaluationConfig
from .domains import DomainLease, claim_domain, preferred_domain
from .jobs import CommandJob
from .judge import Scene, SpeechLog, judge
from .presumed import Presumed, presume
from .records import (
    CommandRecord,
    broken_record,
    parse_summary_json,
    record_from_summary,
    unmatched_record,
)
from .staging import StagingRequest, crowding_objects, staging_for

use_local_ros_env()  # before rclpy is imported and initialised

import rclpy  # noqa: E402
from rclpy.executors import SingleThreadedExecutor  # noqa: E402
from rclpy.task import Future  # noqa: E402
from std_msgs.msg import String  # noqa: E402
from std_srvs.srv import Trigger  # noqa: E402

from gpsr_interfaces.action import ExecuteCommand  # noqa: E402
from gpsr_interfaces.srv import GetGroundTruth, Stage  # noqa: E402
from sim_bridge.topics import ROBOT_SPEECH_TOPIC, speech_qos  # noqa: E402
from states.action_client import GoalSafeActionClient  # noqa: E402
from world_model.reasons import Reason  # noqa: E402

from ..tracing.executor_bridge import last_pose_belief  # noqa: E402

#: Wall-clock caps of the small calls, seconds.
SERVICE_TIMEOUT_S = 15.0
ACCEPT_TIMEOUT_S = 10.0
CANCEL_TIMEOUT_S = 5.0
#: After a result, the robot's last words are awaited this long (wall seconds) at most: the
#: speech topic and the action result travel apart.
SPEECH_SETTLE_S = 0.3
#: ... and no longer than this after the last word heard.
SPEECH_QUIET_S = 0.05


def robot_moved(before: tuple[float, float, float], after: tuple[float, float, float]) -> bool:
    """Whether a pose change is one the executor takes as a new belief (5 cm or 0.05 rad)."""
    turn = abs(math.remainder(after[2] - before[2], math.tau))
    return math.dist(before[:2], after[:2]) >= 0.05 or turn >= 0.05


class Wait(enum.Enum):
    """How a bounded wait ended."""

    DONE = "done"
    TIMEOUT = "timeout"
    DIED = "died"
    STOPPED = "stopped"


def simulator_argv(config: EvaluationConfig, seed: int) -> list[str]:
    return [console_script("simulator"), "--ros-args",
            "-p", f"arena:={config.arena}", "-p", f"profile:={config.profile}",
            "-p", f"seed:={seed}"]


def executor_argv(config: EvaluationConfig, recovery: bool, seed: int, trace: Path | None = None,
                  events: Path | None = None) -> list[str]:
    """The executor's command line; ``trace`` names its recording (None: tracing off),
    ``events`` its events log (which the worker reads for the robot's pose belief)."""
    flag = "true" if recovery else "false"
    return [console_script("executor"), "--ros-args",
            "-p", "use_sim_time:=true",
            "-p", f"arena:={config.arena}", "-p", f"profile:={config.profile}",
            "-p", f"seed:={seed}", "-p", f"recovery:={flag}",
            "-p", f"attempts:={config.attempts if recovery else 1}",
            "-p", "confirm:=false",
            "-p", f"trace:={trace}" if trace is not None else "trace:=off",
            *(["-p", f"events_log:={events}"] if events is not None else [])]


@dataclass
class RosWorker:
    """A worker's nodes and client; ``run`` never raises for a command that went wrong."""

    index: int
    recovery: bool
    config: EvaluationConfig
    lease: DomainLease
    #: The arena (world_model.arena.Arena), for who plays unnamed people.
    arena: Any = None
    stop_event: threading.Event = field(default_factory=threading.Event)
    log_dir: Path = Path("logs")
    restarts: int = 0
    _nodes: list[NodeProcess] = field(default_factory=list)
    _context: Any = None
    _node: Any = None
    _executor: Any = None
    _action: Any = None
    _stage: Any = None
    _truth: Any = None
    speech: SpeechLog = field(default_factory=SpeechLog)

    # ------------------------------------------------------------ life cycle
    @property
    def domain_id(self) -> int:
        return self.lease.domain_id

    def start(self) -> None:
        """Start both nodes and the client; raises RuntimeError if they do not come up."""
        tag = self._tag()
        # every worker's simulator gets its own fault seed, fixed by the run's seed
        seed = self.config.seed * 100 + self.index
        trace = None
        if self.config.traces:  # one file per start: a restarted executor writes a new one
            trace = (self.config.out / "traces" / f"{tag}_start{self.restarts}.rrd").resolve()
            trace.parent.mkdir(parents=True, exist_ok=True)
        self._nodes = [
            NodeProcess("simulator", simulator_argv(self.config, seed), self.domain_id,
                        self.log_dir / f"{tag}_simulator.log"),
            NodeProcess("executor", executor_argv(self.config, self.recovery, seed, trace, self._events_path(tag)),
                        self.domain_id, self.log_dir / f"{tag}_executor.log"),
        ]
        for node in self._nodes:
            node.start()
        if self._context is None:
            self._open_client()
        deadline = time.monotonic() + self.config.startup_timeout_s
        while True:
            ready = (self._stage.service_is_ready() and self._truth.service_is_ready()
                     and self._action.server_is_ready())
            # a node killed hard stays in the graph for a while: only an answer proves the
            # new simulator is serving
            if ready and self._sim_time(each=2.0, tries=1) is not None:
                return
            dead = [n.name for n in self._nodes if not n.alive]
            if dead:
                raise RuntimeError(f"{', '.join(dead)} exited while starting "
                                   f"(see {self.log_dir}/{tag}_*.log)")
            if time.monotonic() > deadline:
                raise RuntimeError(f"nodes not ready after {self.config.startup_timeout_s:.0f} s "
                                   f"(see {self.log_dir}/{tag}_*.log)")
            if self.stop_event.is_set():
                raise RuntimeError("stopped while starting")
            self._executor.spin_once(timeout_sec=0.1)

    def _open_client(self) -> None:
        self._context = rclpy.Context()
        rclpy.init(context=self._context, domain_id=self.domain_id)
        self._node = rclpy.create_node(f"gpsr_evaluation_{self.index}", context=self._context)
        self._executor = SingleThreadedExecutor(context=self._context)
        self._executor.add_node(self._node)
        self._action = GoalSafeActionClient(self._node, ExecuteCommand, "/gpsr/execute_command")
        self._stage = self._node.create_client(Stage, "/gpsr/sim/stage")
        self._truth = self._node.create_client(GetGroundTruth, "/gpsr/sim/ground_truth")
        self._forget = self._node.create_client(Trigger, "/gpsr/executor/forget")
        self._speech = self._node.create_subscription(String, ROBOT_SPEECH_TOPIC, self._on_speech, speech_qos())

    def _on_speech(self, msg: Any) -> None:
        try:
            self.speech.lines.append(str(json.loads(msg.data).get("text", "")))
        except (ValueError, AttributeError):
            self.speech.lines.append(str(msg.data))

    def _stop_nodes(self) -> None:
        for node in reversed(self._nodes):
            node.stop()
        self._nodes = []

    def restart(self) -> None:
        self.restarts += 1
        self._stop_nodes()
        self.start()

    def close(self) -> None:
        self._stop_nodes()
        if self._context is not None:
            try:
                self._executor.shutdown(timeout_sec=1.0)
                self._node.destroy_node()
            finally:
                rclpy.try_shutdown(context=self._context)
                self._context = None
        self.lease.release()

    # ------------------------------------------------------------ waits
    def _nodes_alive(self) -> bool:
        return all(n.alive for n in self._nodes)

    def _wait(self, future: Future, timeout_s: float) -> Wait:
        deadline = time.monotonic() + timeout_s
        while not future.done():
            if self.stop_event.is_set():
                return Wait.STOPPED
            if not self._nodes_alive():
                return Wait.DIED
            if time.monotonic() > deadline:
                return Wait.TIMEOUT
            self._executor.spin_once(timeout_sec=0.05)
        return Wait.DONE

    def _call(self, client: Any, request: Any, each: float = SERVICE_TIMEOUT_S / 3,
              tries: int = 3) -> tuple[Wait, Any]:
        """A service call, asked again when an answer does not come within `each` seconds (a
        lost answer): (how the wait ended, the answer or None)."""
        def wait(future: Future, each: float) -> tuple[Wait, Any]:
            how = self._wait(future, each)
            if how is Wait.TIMEOUT:
                raise TimeoutError
            return how, future.result() if how is Wait.DONE else None
        try:
            return call_again(client, request, wait, each, tries)  # type: ignore[no-any-return]
        except TimeoutError:
            return Wait.TIMEOUT, None

    def _sim_time(self, each: float = SERVICE_TIMEOUT_S / 3, tries: int = 3) -> float | None:
        how, answer = self._call(self._truth, GetGroundTruth.Request(names=["robot"]), each, tries)
        return float(answer.sim_time) if how is Wait.DONE else None

    # ------------------------------------------------------------ one command
    def run(self, job: CommandJob) -> CommandRecord:
        if job.unmatched:  # nothing to stage or judge against: reported, counted as failed
            return unmatched_record(job.index, self.recovery, job.text, job.unmatched, self.index)
        if not self._nodes_alive():
            try:
                self.restart()
            except RuntimeError as exc:
                return self._broken(job, Reason.INTERNAL, f"nodes could not restart: {exc}", 0.0)
        t0 = time.monotonic()
        presumed = presume(job, self.arena) if self.arena is not None else Presumed(dict(job.objects))
        how, staging_problem = self._stage_world(job, presumed)
        if how is not Wait.DONE:
            return self._fail_and_restart(job, how, "staging", time.monotonic() - t0)
        how, before = self._call(self._truth, GetGroundTruth.Request(names=[]))
        if how is not Wait.DONE:
            return self._fail_and_restart(job, how, "reading the staged truth", time.monotonic() - t0)
        sim_start = float(before.sim_time)
        stage_wall = time.monotonic() - t0
        said_from = self.speech.mark()

        t1 = time.monotonic()
        goal_future = self._action.send_goal_async(ExecuteCommand.Goal(text=job.text))
        how = self._wait(goal_future, ACCEPT_TIMEOUT_S)
        if how is not Wait.DONE:
            return self._fail_and_restart(job, how, "sending the goal", time.monotonic() - t1)
        handle = goal_future.result()
        if not handle.accepted:
            return self._broken(job, Reason.INTERNAL, "the executor rejected the command goal",
                                time.monotonic() - t1)
        result_future = handle.get_result_async()
        how = self._wait(result_future, self.config.command_timeout_s)
        if how is Wait.TIMEOUT:
            cancel = handle.cancel_goal_async()
            self._wait(cancel, CANCEL_TIMEOUT_S)
            settled = self._wait(result_future, CANCEL_TIMEOUT_S)
            wall = time.monotonic() - t1
            record = self._broken(job, Reason.TIMEOUT, f"no result within the "
                                  f"{self.config.command_timeout_s:.0f} s wall-clock cap", wall)
            if settled is not Wait.DONE:
                self._restart_quietly()
            return record
        if how is not Wait.DONE:
            return self._fail_and_restart(job, how, "running the command", time.monotonic() - t1)
        wall = time.monotonic() - t1
        result = result_future.result().result
        self._settle_speech()
        how, after = self._call(self._truth, GetGroundTruth.Request(names=[]))
        sim_s = float(after.sim_time) - sim_start if how is Wait.DONE else 0.0
        summary = parse_summary_json(result.summary_json) or _summary_from_result(job, result)
        summary.setdefault("text", job.text)
        record = record_from_summary(job.index, self.recovery, summary, wall_s=wall, sim_s=sim_s,
                                     stage_wall_s=stage_wall, worker=self.index)
        record.staging_problem = staging_problem
        record.truth_tasks = job.tasks
        if how is Wait.DONE and self.arena is not None and job.tasks:
            scene = Scene(before={e.name: e for e in before.entities}, after={e.name: e for e in after.entities},
                          speech=self.speech.since(said_from))
            record.judged = judge(job.tasks, record.succeeded, self.arena, presumed, scene).problems
        return record

    def _settle_speech(self) -> None:
        """Spin for the robot's last words until none has come for a moment (at most
        `SPEECH_SETTLE_S`): a command's words travel apart from its result."""
        deadline = time.monotonic() + SPEECH_SETTLE_S
        heard, quiet_since = self.speech.mark(), time.monotonic()
        while time.monotonic() < deadline and time.monotonic() - quiet_since < SPEECH_QUIET_S:
            self._executor.spin_once(timeout_sec=0.01)
            if self.speech.mark() != heard:
                heard, quiet_since = self.speech.mark(), time.monotonic()

    def _stage_world(self, job: CommandJob, presumed: Presumed) -> tuple[Wait, str]:
        """Stage the command's world; on "no room" clear the crowded placements and retry once."""
        request = staging_for(job, self.arena, presumed=presumed if self.arena is not None else None)
        how, problem = self._call_stage(request)
        if how is Wait.DONE and "no room" in problem:
            how, truth = self._call(self._truth, GetGroundTruth.Request(names=[]))
            if how is not Wait.DONE:
                return how, problem
            crowd = crowding_objects(job, truth.entities, self.arena, presumed)
            how, problem = self._call_stage(staging_for(job, self.arena, clear=crowd,
                                                        presumed=presumed if self.arena is not None else None))
        return how, "; ".join(p for p in (*request.problems, problem) if p)

    def _tag(self) -> str:
        return f"worker{self.index}_recovery_{'on' if self.recovery else 'off'}"

    def _events_path(self, tag: str) -> Path:
        return (self.log_dir / f"{tag}_start{self.restarts}_executor.events.jsonl").resolve()

    def _robot_pose(self) -> tuple[float, float, float] | None:
        """Where the simulated robot truly is (x, y, yaw), or None without an answer."""
        how, truth = self._call(self._truth, GetGroundTruth.Request(names=["robot"]))
        if how is not Wait.DONE:
            return None
        robot = next((e for e in truth.entities if e.name == "robot"), None)
        return None if robot is None else (float(robot.x), float(robot.y), float(robot.yaw))

    def _wait_pose_belief(self, x: float, y: float) -> Wait:
        """Wait (bounded) until the executor believes the robot where the staging put it (x, y;
        within 0.1 m): after a staging moved the robot, a command must not start from the old
        pose."""
        events = self._events_path(self._tag())
        deadline = time.monotonic() + SERVICE_TIMEOUT_S
        while True:
            belief = last_pose_belief(events)
            if belief is not None and math.dist(belief, (x, y)) <= 0.1:
                break
            if self.stop_event.is_set():
                return Wait.STOPPED
            if time.monotonic() >= deadline or not self._nodes_alive():
                return Wait.TIMEOUT
            self._executor.spin_once(timeout_sec=0.02)
        return Wait.DONE

    def _call_stage(self, staged: StagingRequest) -> tuple[Wait, str]:
        before = self._robot_pose()
        how, result = self._call(self._stage, Stage.Request(
            reset=staged.reset, clear_faults=True, objects=list(staged.objects),
            people=list(staged.people), robot_place=staged.robot_place, scripts_yaml=staged.scripts_yaml))
        if how is not Wait.DONE:
            return how, ""
        # the world was changed behind the robot's back: it forgets the last command's beliefs
        how, _forgot = self._call(self._forget, Trigger.Request())
        if how is not Wait.DONE:
            return how, ""
        # the executor must hear where the staging put the robot (/gpsr/robot/pose, 20 Hz)
        after = self._robot_pose()
        if before is not None and after is not None and robot_moved(before, after):
            heard = self._wait_pose_belief(after[0], after[1])
            if heard is Wait.STOPPED:
                return heard, ""
            if heard is Wait.TIMEOUT:  # the command still runs; the record says why it may fail
                note = f"the executor did not hear the staged robot pose within {SERVICE_TIMEOUT_S:.0f} s"
                return how, "; ".join(p for p in (note, "" if result.success else str(result.message)) if p)
        return how, ("" if result.success else str(result.message))

    def _broken(self, job: CommandJob, reason: str, message: str, wall: float) -> CommandRecord:
        return broken_record(job.index, self.recovery, job.text, job.tasks, reason, message,
                             wall_s=wall, worker=self.index)

    def _fail_and_restart(self, job: CommandJob, how: Wait, doing: str,
                          wall: float) -> CommandRecord:
        if how is Wait.STOPPED:
            return self._broken(job, Reason.CANCELLED, f"evaluation stopped while {doing}", wall)
        dead = [n.name for n in self._nodes if not n.alive]
        what = (f"{' and '.join(dead)} died while {doing}" if dead
                else f"no answer while {doing} within its wall-clock cap")
        record = self._broken(job, Reason.INTERNAL, what, wall)
        self._restart_quietly()
        return record

    def _restart_quietly(self) -> None:
        try:
            self.restart()
        except RuntimeError:
            pass  # the next command tries again and records why


def _summary_from_result(job: CommandJob, result: Any) -> dict[str, Any]:
    """A command summary from the result's fields, when ``summary_json`` is empty."""
    outcomes = [{"step": o.step, "action_type": o.action_type, "outcome": o.outcome,
                 "reason": o.reason, "message": o.message} for o in result.outcomes]
    return {"text": job.text, "tasks": job.tasks, "outcomes": outcomes,
            "outcome": result.outcome, "message": result.message}


@dataclass
class RosWorkerFactory:
    """Claims a domain and starts a worker's nodes; called in the worker's thread."""

    config: EvaluationConfig
    arena: Any = None

    def __post_init__(self) -> None:
        if self.arena is None:
            from world_model.arena import load_arena

            self.arena = load_arena(self.config.arena)

    def __call__(self, index: int, recovery: bool, stop: threading.Event) -> RosWorker:
        # an already-set ROS_DOMAIN_ID is honoured for the first worker (tests set one)
        prefer = preferred_domain() if index == 0 else None
        lo, hi = self.config.domains
        lease = claim_domain(lo, hi, prefer=prefer)
        worker = RosWorker(index=index, recovery=recovery, config=self.config, lease=lease,
                           arena=self.arena,
                           stop_event=stop, log_dir=self.config.out / "logs")
        try:
            try:
                worker.start()
            except RuntimeError:
                if stop.is_set():
                    raise
                worker.restart()  # one more try: a slow first start is not a broken node
        except BaseException:
            worker.close()
            raise
        return worker


def describe(worker: RosWorker) -> str:
    """One line about a worker, for logs."""
    pids = {n.name: n.pid for n in worker._nodes}
    return json.dumps({"worker": worker.index, "domain": worker.domain_id, "pids": pids,
                       "restarts": worker.restarts})
