"""The executor core: interpret a command, compile its task list, run the plan, summarise.

A plain class (no ROS node of its own: it uses the `SkillContext`'s), so the ROS node
(`gpsr_smach.node.executor_node`), the dialogue session and tests wrap the same thing:

    executor = Executor(ctx, interpreter, behaviours)
    executor.observers.append(print)            # every ExecutorEvent
    summary = executor.execute_command("get the coke from the kitchen table and ...")
    summary.to_dict()                           # the command summary contract
    executor.cancel()                           # from any thread: the plan stops

Events (`ExecutorEvent.kind`): ``command`` (started / interpreted / compiled / finished),
``machine`` (smach start, transition with its outcome, termination; from the introspection
module's `instrument`), ``active_path`` (the deepest active state changed), ``skill``
(action goal / feedback / result and robot speech, from the leaf states) and ``belief``
(a world-model change). Observers run synchronously in the thread of the event: keep them
quick; one that raises is logged and skipped.
"""

from __future__ import annotations

import logging
import threading
import time
from collections.abc import Callable, Iterable
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, cast

from gpsr_smach.behaviours import Behaviours
from gpsr_smach.compiler import PLAN_LABEL, CompiledPlan, PlanCompiler
from gpsr_smach.decomposition import Decomposition
from gpsr_smach.errors import BusyError, CompileError
from gpsr_smach.introspection import StartEvent, TerminationEvent, TransitionEvent, instrument
from gpsr_smach.outcomes import CommandOutcome, TaskOutcome
from gpsr_smach.protocols import InterpreterProtocol, TaskProtocol
from states.outcomes import ActionOutcome
from states.skill_context import SkillContext, SkillEvent
from world_model.beliefs import BeliefEvent, RobotState, pose_to_dict
from world_model.reasons import Reason
from world_model.world import WorldModelError

#: How long a command waits for the first pose from localisation (wall seconds).
POSE_BELIEF_WAIT_S = 3.0
#: The default bound of one whole command (wall seconds): it is cancelled after that.
COMMAND_TIMEOUT_S = 1800.0
#: The nap while waiting for that first pose (wall s): nothing announces it to this thread,
#: and a command should not start much later than the pose arrived.
POSE_POLL_S = 0.02
#: How many containers deep the active path is followed: a compiled plan nests only a few
#: (plan, task, attempts, subtask machine), so this is never reached; it keeps the walk, run on
#: every transition, bounded whatever the active-state table holds.
MAX_ACTIVE_DEPTH = 32

if TYPE_CHECKING:  # the interpreter's results bring in spaCy: the core does not need it
    from interpretation.results import InterpretationResult

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class ExecutorEvent:
    """One thing the executor did; ``data`` is plain JSON-ready, ``source`` the original
    event object (a smach TransitionEvent, a SkillEvent, a BeliefEvent, the interpreter's
    result for ``command``/``interpreted``) when there is one."""

    kind: str
    name: str
    data: dict[str, Any]
    wall_time: float
    sim_time: float
    source: Any = None


ExecutorObserver = Callable[[ExecutorEvent], None]
PlanHook = Callable[[CompiledPlan], Callable[[], None] | None]
"""Called with each compiled plan before it runs; may return a cleanup called after it."""
FeedbackCallback = Callable[[str, int, str], None]
"""(active path, step, action_type) whenever the active state changes."""


@dataclass
class CommandSummary:
    """The command summary of the contract, plus the explanation and the machine as text."""

    text: str
    tasks: list[dict[str, Any]] = field(default_factory=list)
    outcomes: list[dict[str, Any]] = field(default_factory=list)
    outcome: str = CommandOutcome.NOT_UNDERSTOOD
    message: str = ""
    explanation: str = ""
    wall_seconds: float = 0.0
    #: Every skill attempt, in order: ``{"step", "skill", "success", "reason"}`` (release adds
    #: ``"mode"``: "place" or "handover"); the evaluation counts table 5-14 from it.
    attempts: list[dict[str, Any]] = field(default_factory=list)
    #: How sure the reading of ``text`` was (1: read as said; below: reworded or words left
    #: over), and the command in the grammars' wording when it was reworded.
    confidence: float = 1.0
    reworded: str = ""

    def to_dict(self) -> dict[str, Any]:
        """``{"text", "tasks", "outcomes", "outcome"}`` (and ``message``, ``attempts``, the
        plan shown: ``explanation``, and the reading's ``confidence`` and ``reworded``)."""
        return {"text": self.text, "tasks": self.tasks, "outcomes": self.outcomes,
                "outcome": self.outcome, "message": self.message, "attempts": list(self.attempts),
                "explanation": self.explanation, "confidence": self.confidence,
                "reworded": self.reworded}


class Executor:
    """Runs one command at a time on the robot's skills (see the module docstring)."""

    def __init__(self, ctx: SkillContext, interpreter: InterpreterProtocol | None = None, behaviours: Behaviours | None = None,
                 decomposition: Decomposition | None = None, command_timeout: float = COMMAND_TIMEOUT_S) -> None:
        self.ctx = ctx
        self.world = ctx.world
        self.interpreter = interpreter
        self.behaviours = behaviours or Behaviours()
        self.compiler = PlanCompiler(ctx, self.behaviours, decomposition)
        self.command_timeout = command_timeout
        self.observers: list[ExecutorObserver] = []
        self.plan_hooks: list[PlanHook] = []
        self._lock = threading.Lock()
        self._busy = False
        self._plan: CompiledPlan | None = None
        self._cancelled = threading.Event()
        self._active: dict[str, str] = {}
        self.active_path = ""
        self.text = ""
        self._attempts: list[dict[str, Any]] = []
        self._release_modes: dict[str, str] = {}
        ctx.observers.append(self._on_skill)
        self._unsubscribe = self.world.subscribe(self._on_belief)

    # ------------------------------------------------------------------ state

    @property
    def busy(self) -> bool:
        return self._busy

    @property
    def plan(self) -> CompiledPlan | None:
        """The plan running now (None when idle)."""
        return self._plan

    def close(self) -> None:
        """Stop listening to the skill context and the world model."""
        self._unsubscribe()
        if self._on_skill in self.ctx.observers:
            self.ctx.observers.remove(self._on_skill)

    # ------------------------------------------------------------------ steps

    def interpret(self, text: str) -> Any:
        """Interpret a command; observers get an ``interpreted`` event either way, so a
        dialogue that interprets through the core is traced like a command goal."""
        if self.interpreter is None:
            raise CompileError("this executor has no interpreter")
        result = self.interpreter.interpret(text)
        if getattr(result, "ok", False):
            understood = cast("InterpretationResult", result)
            self._emit("command", "interpreted", {"text": text, "ok": True, "tasks": understood.tasks.to_list()},
                       result)
        else:
            reason = str(getattr(result, "reason", "I did not understand the command"))
            self._emit("command", "interpreted", {"text": text, "ok": False, "reason": reason}, result)
        return result

    def compile(self, tasks: Iterable[TaskProtocol]) -> CompiledPlan:
        return self.compiler.compile(tasks)

    def execute_command(self, text: str, on_feedback: FeedbackCallback | None = None,
                        accept_unsure: bool = False) -> CommandSummary:
        """Interpret, compile and run one command; raises `BusyError` while another runs.

        With no dialogue to confirm it, a reading that is not sure (a reworded command, a
        word left over, the fallback's) runs only with ``accept_unsure``; otherwise the
        summary is NOT_UNDERSTOOD with the reading's question ("Did you mean: ...?"), its
        tasks and its confidence, and nothing moves."""
        self._claim(text)
        try:
            started = time.monotonic()
            self._emit("command", "started", {"text": text})
            result = self.interpret(text)
            if not getattr(result, "ok", False):
                reason = str(getattr(result, "reason", "I did not understand the command"))
                summary = CommandSummary(text, outcome=CommandOutcome.NOT_UNDERSTOOD, message=reason)
                return self._finish(summary, started)
            confidence = float(getattr(result, "confidence", 1.0))
            reworded = str(getattr(result, "reworded", ""))
            if not getattr(result, "sure", True) and not accept_unsure:
                summary = CommandSummary(text, [_task_dict(t) for t in result.tasks],
                                         outcome=CommandOutcome.NOT_UNDERSTOOD,
                                         message=f"{result.paraphrase} (confidence {confidence:.2f}; "
                                                 "send the goal with accept_unsure to run it)",
                                         confidence=confidence, reworded=reworded)
                return self._finish(summary, started)
            summary = self._execute(text, list(result.tasks), on_feedback, started)
            summary.confidence, summary.reworded = confidence, reworded
            return summary
        finally:
            self._release()

    def execute_tasks(self, tasks: Iterable[TaskProtocol], text: str = "",
                      on_feedback: FeedbackCallback | None = None) -> CommandSummary:
        """Compile and run a task list (already interpreted and confirmed)."""
        self._claim(text)
        try:
            started = time.monotonic()
            self._emit("command", "started", {"text": text})
            return self._execute(text, list(tasks), on_feedback, started)
        finally:
            self._release()

    def cancel(self) -> bool:
        """Cancel the running command (any thread); False when nothing runs."""
        plan = self._plan
        if plan is None and not self._busy:
            return False
        self._cancelled.set()
        if plan is not None:
            plan.machine.request_preempt()
        return True

    # ------------------------------------------------------------------ run

    def _claim(self, text: str) -> None:
        with self._lock:
            if self._busy:
                raise BusyError(f"I am busy with the command '{self.text}'")
            self._busy = True
            self.text = text
            self._cancelled.clear()

    def _release(self) -> None:
        with self._lock:
            self._busy, self._plan, self.text = False, None, ""
            self._active.clear()
            self.active_path = ""

    def _execute(self, text: str, tasks: list[Any], on_feedback: FeedbackCallback | None,
                 started: float) -> CommandSummary:
        task_dicts = [_task_dict(t) for t in tasks]
        self._attempts = []
        try:
            plan = self.compile(tasks)
        except CompileError as exc:
            summary = CommandSummary(text, task_dicts, outcome=CommandOutcome.FAILED, message=str(exc))
            return self._finish(summary, started)
        self._emit("command", "compiled", {"text": text, "explanation": plan.explanation,
                                           "labels": plan.labels})
        self._await_pose_belief()
        try:
            self.world.remember_command_position(self.ctx.belief_time())
        except WorldModelError as exc:
            log.warning("belief update remember_command_position refused: %s", exc)
        cleanups = [hook(plan) for hook in self.plan_hooks]
        inst = instrument(plan.machine, lambda ev: self._on_machine(ev, on_feedback), root_path=PLAN_LABEL)
        timer = threading.Timer(self.command_timeout, self._time_out)
        timer.daemon = True
        outcome: Any = None
        message = ""
        self._plan = plan
        try:
            if self._cancelled.is_set():
                plan.machine.request_preempt()
            timer.start()
            outcome = plan.execute(self.world.robot.command_pose)
        except Exception as exc:  # a bug in a state: the command fails, the executor does not
            log.exception("the plan failed")
            message = f"the plan failed inside: {exc}"
        finally:
            timer.cancel()
            inst.remove()
            for cleanup in cleanups:
                if cleanup is not None:
                    try:
                        cleanup()
                    except Exception:
                        log.exception("plan hook cleanup failed")
        cancelled = outcome == "preempted" or self._cancelled.is_set()
        outcomes = []
        for run in (plan.context.runs[int(t.step)] for t in tasks):
            row = run.to_dict()
            if not run.outcome:
                row.update(outcome=TaskOutcome.CANCELLED if cancelled else TaskOutcome.SKIPPED,
                           reason=Reason.CANCELLED if cancelled else Reason.PLAN_STOPPED,
                           message="the command was cancelled" if cancelled else "the plan stopped before it")
            outcomes.append(row)
        if cancelled:
            command_outcome = CommandOutcome.CANCELLED
        elif outcome == "succeeded" and all(o["outcome"] == TaskOutcome.SUCCEEDED for o in outcomes):
            command_outcome = CommandOutcome.SUCCEEDED
        else:
            command_outcome = CommandOutcome.FAILED
        done = sum(1 for o in outcomes if o["outcome"] == TaskOutcome.SUCCEEDED)
        message = message or f"{done} of {len(outcomes)} tasks succeeded" + (", cancelled" if cancelled else "")
        summary = CommandSummary(text, task_dicts, outcomes, command_outcome, message, plan.explanation,
                                 attempts=list(self._attempts))
        return self._finish(summary, started)

    def _await_pose_belief(self) -> None:
        """Wait (bounded) until localisation has said where the robot is.

        A fresh executor believes the arena's start pose (outside the entrance)
        until the first pose message; the command position ("bring it to me")
        must not be remembered from that guess.
        """
        deadline = time.monotonic() + POSE_BELIEF_WAIT_S
        while self.world.robot.time is None and time.monotonic() < deadline:
            time.sleep(POSE_POLL_S)
        if self.world.robot.time is None:
            log.warning("no robot pose heard within %.0f s: the command position is a guess",
                        POSE_BELIEF_WAIT_S)

    def _time_out(self) -> None:
        log.warning("the command took longer than %.0f s: cancelling it", self.command_timeout)
        self.cancel()

    def _finish(self, summary: CommandSummary, started: float) -> CommandSummary:
        summary.wall_seconds = time.monotonic() - started
        self._emit("command", "finished", summary.to_dict())
        return summary

    # ------------------------------------------------------------------ events

    def _emit(self, kind: str, name: str, data: dict[str, Any], source: Any = None) -> None:
        if not self.observers:
            return
        event = ExecutorEvent(kind, name, data, time.time(), self.ctx.sim_now(), source)
        for observer in list(self.observers):
            try:
                observer(event)
            except Exception:
                log.exception("executor observer %r failed on %s/%s", observer, kind, name)

    def _on_machine(self, event: Any, on_feedback: FeedbackCallback | None) -> None:
        path = event.container_path
        if isinstance(event, StartEvent):
            if event.initial_states:
                self._active[path] = event.initial_states[0]
            self._emit("machine", "start", {"path": path, "initial_states": list(event.initial_states)}, event)
        elif isinstance(event, TransitionEvent):
            if event.to_state is not None:
                self._active[path] = event.to_state
            self._emit("machine", "transition", {"path": path, "from": event.from_state,
                                                 "outcome": event.outcome, "to": event.to_state}, event)
        elif isinstance(event, TerminationEvent):
            self._active.pop(path, None)
            self._emit("machine", "termination", {"path": path, "outcome": event.outcome}, event)
        active = self._deepest()
        if active != self.active_path:
            self.active_path = active
            step, action_type = _step_of(active, self._plan)
            self._emit("active_path", active, {"path": active, "step": step, "action_type": action_type})
            if on_feedback is not None:
                try:
                    on_feedback(active, step, action_type)
                except Exception:
                    log.exception("feedback callback failed")

    def _deepest(self) -> str:
        path = PLAN_LABEL
        seen = 0
        while path in self._active and seen < MAX_ACTIVE_DEPTH:
            path = f"{path}/{self._active[path]}"
            seen += 1
        return path

    def _on_skill(self, event: SkillEvent) -> None:
        self._record_attempt(event)
        self._emit("skill", event.kind, {"skill": event.skill, "label": event.label, **dict(event.data)}, event)

    def _record_attempt(self, event: SkillEvent) -> None:
        """One entry of the summary's ``attempts`` per skill result (one result per attempt)."""
        if event.kind == "goal" and event.skill == "release":
            goal = dict(event.data).get("goal") or {}
            self._release_modes[event.label] = "handover" if goal.get("person") else "place"
        elif event.kind == "result":
            data = dict(event.data)
            entry = {"step": int(data.get("step") or _step_of(self.active_path, self._plan)[0]), "skill": event.skill,
                     "success": data.get("outcome") == ActionOutcome.SUCCEEDED, "reason": data.get("reason", "")}
            if event.skill == "release":
                entry["mode"] = self._release_modes.get(event.label, "")
            self._attempts.append(entry)

    def _on_belief(self, event: BeliefEvent) -> None:
        if self.observers:
            data: dict[str, Any] = {"item": event.item, "seq": event.seq, "time": event.time}
            if isinstance(event.after, RobotState) and event.after.pose is not None:
                # where the robot believes it is: harnesses that stage the world wait on it
                data["pose"] = pose_to_dict(event.after.pose)
            self._emit("belief", event.kind, data, event)


def _task_dict(task: Any) -> dict[str, Any]:
    if hasattr(task, "to_dict"):
        return dict(task.to_dict())
    return {"plan": getattr(task, "plan", "user_speech"), "action_type": task.action_type,
            "params": list(task.params), "step": int(task.step)}


def _step_of(path: str, plan: CompiledPlan | None) -> tuple[int, str]:
    """The step and action type of the task an active path is in (0, "" outside tasks)."""
    parts = path.split("/")
    if len(parts) < 2 or plan is None:
        return 0, ""
    step = plan.step_of(parts[1])
    run = plan.context.runs.get(step)
    return (step, run.action_type) if run else (0, "")
