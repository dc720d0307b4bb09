"""The GPSR session: the thesis's general planning-and-execution loop (its figure 4-9) as a SMACH
machine, with the Open Challenge's questions, plan explanation and belief checks.

    WAIT_FOR_DOOR -> GO_TO_WAITING_POSE -> ANNOUNCE -> LISTEN -> UNDERSTAND
      UNDERSTAND: a question    -> ANSWER -> ANNOUNCE
                  a belief check -> CHECK_BELIEF -> RETURN -> ANNOUNCE
                  "that is all" -> FINISH
                  a command      -> CONFIRM (or EXECUTE when confirmation is off)
                  not understood -> ask to repeat -> LISTEN   (3 attempts, then ANNOUNCE)
      CONFIRM: "robot yes" -> EXECUTE -> RETURN -> REPORT -> ANNOUNCE
               "robot no"  -> ask for the command again -> LISTEN
               "explain the plan" -> say the plan -> CONFIRM

The machine talks to the robot through `SessionRobot` (say, listen, door, waiting pose, go and
look) and runs commands through `CommandRunner` (compile and execute a task list, giving the
command summary), so the same machine runs on ROS skills in the executor node and on fakes in
tests. After a command or a belief check the robot drives back to the waiting pose (RETURN),
where the operator is, so "bring it to me" means the operator and the next command is heard
there. Every wait is bounded (each listen by its timeout); the session ends after "that is
all", after `max_silences` silent listens in a row or `max_turns` listens in all (when set;
the node leaves both unset, so a robot on duty keeps waiting for the next command), or when
`Session.stop` is called (node shutdown: the turn in progress ends and nothing more is said).
"""

from __future__ import annotations

import datetime as dt
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Any, Protocol

import smach_compat as smach
from gpsr_smach import phrases
from gpsr_smach.dialogue import open_challenge
from gpsr_smach.dialogue.session_config import SessionConfig
from gpsr_smach.outcomes import CommandOutcome, TaskOutcome
from gpsr_smach.protocols import InterpreterProtocol
from interpretation.requests import VERIFY_KINDS, Request, RequestError, RequestInterpreter
from interpretation.results import InterpretationError, InterpretationResult
from world_model.reasons import Reason
from world_model.world import WorldModel

#: What a listen for a confirmation expects to hear.
CONFIRM_HINTS = ("robot yes", "robot no", "explain the plan")


@dataclass(frozen=True)
class Heard:
    """What a listen returned: the text ("" on silence) and whether anything was heard."""

    text: str
    ok: bool
    reason: str = Reason.OK
    speaker: str = "operator"


class SessionRobot(Protocol):
    """The robot as the dialogue uses it (ROS skills in the node, fakes in tests)."""

    def say(self, text: str) -> None: ...

    def listen(self, timeout: float, expected: Sequence[str]) -> Heard: ...

    def wait_for_door(self) -> bool: ...

    def go_to_waiting_pose(self) -> bool: ...

    def look_for(self, check: open_challenge.BeliefCheck) -> list[open_challenge.Sighting] | None:
        """Go where the check says and look (people and objects); None if the robot could not get there."""
        ...

    def sim_time(self) -> float: ...


class CommandRunner(Protocol):
    """Compiles and executes an understood command; returns the command summary (DESIGN.md)."""

    def run(self, text: str, result: InterpretationResult) -> dict[str, Any]: ...


#: What the dialogue interprets commands with.
CommandInterpreter = InterpreterProtocol


@dataclass(frozen=True)
class SessionEvent:
    """One thing the session did, for printing, tracing and tests.

    kinds: "say", "heard", "silence", "not_understood", "plan", "explain", "confirmed",
    "rejected", "executing", "summary", "answer", "check", "finished"."""

    kind: str
    sim_time: float
    text: str = ""
    data: dict[str, Any] = field(default_factory=dict)


SessionObserver = Callable[[SessionEvent], None]


@dataclass
class SessionReport:
    """How the session went: the command summaries, every event, and why it ended."""

    commands: list[dict[str, Any]] = field(default_factory=list)
    events: list[SessionEvent] = field(default_factory=list)
    ended_by: str = ""

    def summary(self) -> dict[str, Any]:
        """The demo summary of DESIGN.md."""
        return {"commands": list(self.commands)}


class _Dialogue:
    """What the session's states share: the robot, interpreters, beliefs and the turn's state."""

    def __init__(self, robot: SessionRobot, runner: CommandRunner, interpreter: CommandInterpreter,
                 requests: RequestInterpreter, world: WorldModel, config: SessionConfig,
                 clock: Callable[[], dt.datetime], observers: list[SessionObserver]) -> None:
        self.robot, self.runner, self.interpreter = robot, runner, interpreter
        self.requests, self.world, self.config, self.clock = requests, world, config, clock
        self.observers = observers
        self.report = SessionReport()
        self.silences = 0
        self.turns = 0
        self.attempts = 0
        self.heard = ""
        self.request: Request | None = None
        self.pending: InterpretationResult | None = None
        self.last_summary: dict[str, Any] | None = None
        self.stopped = False

    def emit(self, kind: str, text: str = "", **data: Any) -> None:
        event = SessionEvent(kind, self._now(), text, dict(data))
        self.report.events.append(event)
        for observer in list(self.observers):
            try:
                observer(event)
            except Exception:  # noqa: BLE001 - a broken observer must not stop the dialogue
                pass

    def _now(self) -> float:
        try:
            return float(self.robot.sim_time())
        except Exception:  # noqa: BLE001
            return 0.0

    def say(self, text: str) -> None:
        if self.stopped:
            return
        self.emit("say", text)
        self.robot.say(text)

    def end(self, why: str) -> None:
        """Record why the session ends (the first reason wins)."""
        if not self.report.ended_by:
            self.report.ended_by = why

    def listen(self, expected: Sequence[str] = ()) -> Heard | None:
        """One bounded listen; None when the session's turn budget is spent or it was stopped."""
        if self.stopped:
            self.end("stopped")
            return None
        if self.config.max_turns and self.turns >= self.config.max_turns:
            self.end("max_turns")
            return None
        self.turns += 1
        heard = self.robot.listen(self.config.listen_timeout, expected)
        if self.stopped:
            self.end("stopped")
            return None
        if heard.ok and heard.text.strip():
            self.silences = 0
            self.emit("heard", heard.text, speaker=heard.speaker)
        else:
            self.silences += 1
            self.emit("silence", "", reason=heard.reason, in_a_row=self.silences)
        return heard


class _DialogueState(smach.State):
    def __init__(self, d: _Dialogue, outcomes: list[str]) -> None:
        super().__init__(outcomes=outcomes)
        self.d = d


class WaitForDoor(_DialogueState):
    """Wait for the entrance door to open (skipped unless configured)."""

    def __init__(self, d: _Dialogue) -> None:
        super().__init__(d, ["open", "closed"])

    def execute(self, ud: Any) -> str:
        if not self.d.config.wait_for_door:
            return "open"
        return "open" if self.d.robot.wait_for_door() else "closed"


class GoToWaitingPose(_DialogueState):
    """Drive to the arena's waiting pose, where the operator gives commands (at the start when
    `go_to_waiting_pose`, after each command or check when `returning` and `return_to_operator`)."""

    def __init__(self, d: _Dialogue, returning: bool = False) -> None:
        super().__init__(d, ["arrived"])
        self.returning = returning

    def execute(self, ud: Any) -> str:
        config = self.d.config
        wanted = config.return_to_operator if self.returning else config.go_to_waiting_pose
        if wanted and not self.d.stopped and not self.d.robot.go_to_waiting_pose():
            self.d.say(phrases.NOT_AT_WAITING_POSE)
        return "arrived"


class Announce(_DialogueState):
    """Say the robot is ready for a command; a new command starts with fresh attempts."""

    def __init__(self, d: _Dialogue) -> None:
        super().__init__(d, ["announced"])

    def execute(self, ud: Any) -> str:
        self.d.attempts = 0
        self.d.pending = None
        self.d.say(phrases.READY)
        return "announced"


class Listen(_DialogueState):
    """Listen for a command or a question; silence re-announces, too much silence ends."""

    def __init__(self, d: _Dialogue) -> None:
        super().__init__(d, ["heard", "silence", "end"])

    def execute(self, ud: Any) -> str:
        heard = self.d.listen()
        if heard is None:
            return "end"
        if not heard.ok or not heard.text.strip():
            if self.d.config.max_silences and self.d.silences >= self.d.config.max_silences:
                self.d.report.ended_by = "silence"
                return "end"
            return "silence"
        self.d.heard = heard.text
        return "heard"


class Understand(_DialogueState):
    """Read what was heard: a request (question, check, end) or a command, or say what was not understood."""

    def __init__(self, d: _Dialogue) -> None:
        super().__init__(d, ["question", "check", "command", "execute", "repeat", "give_up", "end", "stray"])

    def execute(self, ud: Any) -> str:
        d = self.d
        text = d.heard
        request = d.requests.interpret(text)
        if isinstance(request, Request):
            d.request = request
            if request.kind == "end_session":
                d.report.ended_by = "operator"
                return "end"
            if request.kind in VERIFY_KINDS:
                return "check"
            if request.is_question:
                return "question"
            d.say(phrases.NOTHING_TO_CONFIRM)
            return "stray"
        result = d.interpreter.interpret(text)
        if isinstance(result, InterpretationError):
            reason = request.reason if isinstance(request, RequestError) else result.reason
            d.attempts += 1
            d.emit("not_understood", text, reason=reason, attempt=d.attempts)
            attempts_left = d.attempts < d.config.attempts
            if not attempts_left:
                d.report.commands.append(_not_understood(text, reason))
            d.say(phrases.not_understood(reason, attempts_left))
            return "repeat" if attempts_left else "give_up"
        d.pending = result
        d.emit("plan", result.text, paraphrase=result.paraphrase, tasks=result.tasks.to_list(),
               sexpr=result.tasks.to_sexpr(),
               template=result.template, score=result.score, low_confidence=result.low_confidence,
               confidence=result.confidence, reworded=result.reworded)
        if d.config.confirm or not result.sure:
            return "command"
        return "execute"


class Confirm(_DialogueState):
    """Say the paraphrase back and wait for robot yes / robot no; explain the plan on request."""

    def __init__(self, d: _Dialogue) -> None:
        super().__init__(d, ["yes", "no", "dropped", "end"])

    def execute(self, ud: Any) -> str:
        d = self.d
        assert d.pending is not None
        d.say(d.pending.paraphrase)
        unclear = 0
        while True:
            heard = d.listen(CONFIRM_HINTS)
            if heard is None:
                return "end"
            reply = d.requests.interpret(heard.text) if heard.ok else None
            if isinstance(reply, Request) and reply.kind == "confirm":
                if reply.params and reply.params[0] == "yes":
                    d.emit("confirmed", d.pending.text)
                    return "yes"
                d.emit("rejected", d.pending.text)
                d.say(phrases.ASK_AGAIN)
                d.attempts = 0
                return "no"
            if isinstance(reply, Request) and reply.kind == "explain_plan":
                explanation = open_challenge.explain_plan(d.pending.tasks, arena=d.world.arena)
                d.emit("explain", explanation)
                d.say(phrases.explained(explanation))
                continue
            if isinstance(reply, Request) and reply.is_question:
                answer = open_challenge.answer(d.world, reply, d.clock()).sentence
                d.say(phrases.answered_then_confirm(answer, d.pending.paraphrase))
                continue
            unclear += 1
            if not heard.ok and d.config.max_silences and d.silences >= d.config.max_silences:
                d.report.ended_by = "silence"
                return "end"
            if unclear >= d.config.confirm_tries:
                d.say(phrases.NOT_CONFIRMED)
                d.report.commands.append(_dropped(d.pending))
                return "dropped"
            d.say(phrases.CONFIRM_ASK)


class Execute(_DialogueState):
    """Compile and execute the confirmed command (the executor core); keep its summary."""

    def __init__(self, d: _Dialogue) -> None:
        super().__init__(d, ["done"])

    def execute(self, ud: Any) -> str:
        d = self.d
        assert d.pending is not None
        d.say(phrases.WILL_DO)
        d.emit("executing", d.pending.text, tasks=d.pending.tasks.to_list())
        try:
            summary = d.runner.run(d.pending.text, d.pending)
        except Exception as exc:  # noqa: BLE001 - a broken plan must not end the session
            summary = {"text": d.pending.text, "tasks": d.pending.tasks.to_list(), "outcomes": [],
                       "outcome": CommandOutcome.FAILED, "message": f"internal error: {exc}"}
        d.last_summary = summary
        d.report.commands.append(summary)
        d.emit("summary", d.pending.text, summary=summary)
        return "done"


class Report(_DialogueState):
    """Say how each task went, then how the command went."""

    def __init__(self, d: _Dialogue) -> None:
        super().__init__(d, ["reported"])

    def execute(self, ud: Any) -> str:
        d = self.d
        summary = d.last_summary or {}
        d.say(phrases.report_sentence(summary))
        return "reported"


class AnswerQuestion(_DialogueState):
    """Answer a question about the world, the robot or one of the arena's questions."""

    def __init__(self, d: _Dialogue) -> None:
        super().__init__(d, ["answered"])

    def execute(self, ud: Any) -> str:
        d = self.d
        assert d.request is not None
        a = open_challenge.answer(d.world, d.request, d.clock())
        d.emit("answer", a.sentence, request_kind=a.kind, question=d.request.text)
        d.say(a.sentence)
        return "answered"


class CheckBelief(_DialogueState):
    """Go and look whether a belief still holds; update it; explain a contradiction."""

    def __init__(self, d: _Dialogue) -> None:
        super().__init__(d, ["checked"])

    def execute(self, ud: Any) -> str:
        d = self.d
        assert d.request is not None
        check = open_challenge.plan_check(d.world, d.request)
        d.say(phrases.going_to_check(check.believed))
        sightings = d.robot.look_for(check)
        if d.stopped:
            return "checked"
        if sightings is None:
            sentence = phrases.CHECK_UNREACHABLE
            confirmed = None
        else:
            outcome = open_challenge.conclude_check(d.world, check, sightings, d._now())
            sentence, confirmed = outcome.sentence, outcome.confirmed
        d.emit("check", sentence, request=d.request.to_dict(), confirmed=confirmed)
        d.say(sentence)
        return "checked"


class Finish(_DialogueState):
    def __init__(self, d: _Dialogue) -> None:
        super().__init__(d, ["finished"])

    def execute(self, ud: Any) -> str:
        self.d.say(phrases.GOODBYE)
        return "finished"


def _not_understood(text: str, reason: str) -> dict[str, Any]:
    return {"text": text, "tasks": [], "outcomes": [], "outcome": CommandOutcome.NOT_UNDERSTOOD,
            "message": reason}


def _dropped(result: InterpretationResult) -> dict[str, Any]:
    return {"text": result.text, "tasks": result.tasks.to_list(),
            "outcomes": [{"step": t.step, "action_type": t.action_type, "outcome": TaskOutcome.SKIPPED,
                          "reason": "NOT_CONFIRMED", "message": "not confirmed"} for t in result.tasks],
            "outcome": CommandOutcome.CANCELLED, "message": "the operator did not confirm the command"}


class Session:
    """One GPSR session over a robot: build the machine once, `run` it until the operator is done."""

    def __init__(self, robot: SessionRobot, runner: CommandRunner, interpreter: CommandInterpreter,
                 requests: RequestInterpreter, world: WorldModel, config: SessionConfig | None = None,
                 clock: Callable[[], dt.datetime] = dt.datetime.now,
                 observers: Sequence[SessionObserver] = ()) -> None:
        self.dialogue = _Dialogue(robot, runner, interpreter, requests, world, config or SessionConfig(),
                                  clock, list(observers))
        self.machine = self.build()

    def build(self) -> smach.StateMachine:
        """The session machine (figure 4-9's loop), with the Open Challenge branches."""
        d = self.dialogue
        sm = smach.StateMachine(outcomes=["finished"])
        with sm:
            smach.StateMachine.add("WAIT_FOR_DOOR", WaitForDoor(d),
                                   transitions={"open": "GO_TO_WAITING_POSE", "closed": "ANNOUNCE"})
            smach.StateMachine.add("GO_TO_WAITING_POSE", GoToWaitingPose(d), transitions={"arrived": "ANNOUNCE"})
            smach.StateMachine.add("ANNOUNCE", Announce(d), transitions={"announced": "LISTEN"})
            smach.StateMachine.add("LISTEN", Listen(d),
                                   transitions={"heard": "UNDERSTAND", "silence": "ANNOUNCE", "end": "FINISH"})
            smach.StateMachine.add("UNDERSTAND", Understand(d),
                                   transitions={"question": "ANSWER", "check": "CHECK_BELIEF",
                                                "command": "CONFIRM", "execute": "EXECUTE", "repeat": "LISTEN",
                                                "give_up": "ANNOUNCE", "end": "FINISH", "stray": "ANNOUNCE"})
            smach.StateMachine.add("CONFIRM", Confirm(d),
                                   transitions={"yes": "EXECUTE", "no": "LISTEN", "dropped": "ANNOUNCE",
                                                "end": "FINISH"})
            smach.StateMachine.add("EXECUTE", Execute(d), transitions={"done": "RETURN"})
            smach.StateMachine.add("RETURN", GoToWaitingPose(d, returning=True), transitions={"arrived": "REPORT"})
            smach.StateMachine.add("REPORT", Report(d), transitions={"reported": "ANNOUNCE"})
            smach.StateMachine.add("ANSWER", AnswerQuestion(d), transitions={"answered": "ANNOUNCE"})
            smach.StateMachine.add("CHECK_BELIEF", CheckBelief(d), transitions={"checked": "RETURN_AFTER_CHECK"})
            smach.StateMachine.add("RETURN_AFTER_CHECK", GoToWaitingPose(d, returning=True),
                                   transitions={"arrived": "ANNOUNCE"})
            smach.StateMachine.add("FINISH", Finish(d), transitions={"finished": "finished"})
        return sm

    @property
    def report(self) -> SessionReport:
        return self.dialogue.report

    def stop(self) -> None:
        """End the session from any thread: the turn in progress ends, nothing more is said."""
        self.dialogue.stopped = True
        stop = getattr(self.dialogue.robot, "stop", None)
        if stop is not None:
            stop()

    def run(self) -> SessionReport:
        """Run the session to its end (bounded by `SessionConfig`) and return the report."""
        started = time.monotonic()
        self.machine.execute()
        self.dialogue.end("finished")
        self.dialogue.emit("finished", self.report.ended_by, wall_seconds=round(time.monotonic() - started, 3))
        return self.report
