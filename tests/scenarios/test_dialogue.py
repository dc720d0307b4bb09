"""Dialogue scenario tests: each ``dialogue_*.yaml`` here runs a whole spoken session through
ROS — a simulator node (the scenario's world half and its scripted operator) and the executor
node in session mode (``mode:=session``) as child processes — and checks what the robot and the
operator said (``/gpsr/speech/robot``, ``/gpsr/speech/operator``), the session events
(``/gpsr/executor/session``), the session's command summaries and the final ground truth.

Scenario keys besides the world half (README, "Scenario files"):

- ``session``: executor parameters for the session (``listen_timeout``, ``confirm``, ...);
- ``between``: ``[{after: {kind: KIND, n: N}, stage: {objects: ..., people: ...}}]`` — stage the
  world when the N-th session event of KIND arrives (the world changes behind the robot's back);
- ``expect``: ``ended_by``; ``commands`` (per command of the summary: ``text``, ``outcome``);
  ``events`` (kinds that occur in this order, others between); ``event_counts``; ``robot_says``
  and ``operator_says`` (phrases said in this order, case-insensitive); ``check_confirmed``
  (the belief checks' verdicts); ``truth`` (as in test_scenarios.py);
  ``goal_rejected_while_executing`` (a /gpsr/execute_command goal sent while a spoken command
  runs is rejected);
- ``known_issue``: the scenario is expected to fail for the reason given (xfail).
"""

from __future__ import annotations

import json
import time
from pathlib import Path
from typing import Any

import pytest
import yaml

pytest.importorskip("rclpy")
pytest.importorskip("pybullet")

from .nodes import running  # noqa: E402
from .rosclient import ExecutorClient  # noqa: E402
from .test_scenarios import check_truth, stage_request  # noqa: E402

HERE = Path(__file__).parent
DIALOGUES = sorted(HERE.glob("dialogue_*.yaml"))
SESSION_TOPIC = "/gpsr/executor/session"
SESSION_WAIT = 300.0  # wall seconds a whole session may take
SPEECH_WAIT_S = 30.0  # wall seconds the last speech messages may take to arrive (a bound)

pytestmark = pytest.mark.timeout(900)


class DialogueClient(ExecutorClient):
    """The scenario client plus both speech topics and the session events."""

    def __init__(self) -> None:
        super().__init__("dialogue_client")
        from std_msgs.msg import String

        from gpsr_smach.node.session_ros import session_qos
        from sim_bridge.topics import OPERATOR_SPEECH_TOPIC, ROBOT_SPEECH_TOPIC, speech_qos

        self.speech: list[tuple[str, str]] = []   # (speaker, text), in arrival order
        self.events: list[dict[str, Any]] = []
        self.node.create_subscription(String, ROBOT_SPEECH_TOPIC, self._on_said, speech_qos())
        self.node.create_subscription(String, OPERATOR_SPEECH_TOPIC, self._on_said, speech_qos())
        self.node.create_subscription(String, SESSION_TOPIC, self._on_event, session_qos())

    def _on_said(self, msg: Any) -> None:
        d = json.loads(msg.data)
        self.speech.append((str(d.get("speaker", "")), str(d.get("text", ""))))

    def _on_event(self, msg: Any) -> None:
        self.events.append(json.loads(msg.data))

    def said_by(self, robot: bool) -> list[str]:
        return [t for s, t in self.speech if (s == "robot") == robot]

    def kinds(self) -> list[str]:
        return [str(e.get("kind")) for e in self.events]


def in_order(said: list[str], phrases: list[str]) -> str | None:
    """The first phrase not found after the previous one (None when all are, in order); one
    sentence may hold several phrases, and a phrase said once counts once."""
    i, at = 0, 0  # sentence, and where in it the next phrase may start
    for phrase in phrases:
        want = phrase.lower()
        while i < len(said) and said[i].lower().find(want, at) < 0:
            i, at = i + 1, 0
        if i == len(said):
            return phrase
        at = said[i].lower().find(want, at) + len(want)  # a repeated phrase needs another place
    return None


def subsequence(kinds: list[str], wanted: list[str]) -> bool:
    it = iter(kinds)
    return all(any(k == w for k in it) for w in wanted)


@pytest.mark.parametrize("path", DIALOGUES, ids=[p.stem for p in DIALOGUES])
def test_dialogue(path: Path) -> None:
    scenario = yaml.safe_load(path.read_text())
    if scenario.get("known_issue"):
        pytest.xfail(str(scenario["known_issue"]))
    expect = scenario.get("expect") or {}
    sim_params = {"scenario": str(path), "use_sim_time": False}
    exe_params = {"use_sim_time": True, "arena": scenario.get("arena", "leipzig_2016"), "mode": "session",
                  # the node stays up after the session, so its latched session events still
                  # reach this client when discovery is slower than a short session
                  "exit_after_session": False, "listen_timeout": 8.0, "max_silences": 2,
                  "introspection": False, **(scenario.get("session") or {})}
    with running(("sim_bridge.simulator_node", sim_params)) as sims:
        client = DialogueClient()  # listening before the session starts
        try:
            deadline = time.monotonic() + 60
            while not (client.stage_srv.service_is_ready() and client.truth.service_is_ready()):
                assert time.monotonic() < deadline, "simulator not ready:\n" + sims[0].output()[-3000:]
                time.sleep(0.1)
            with running(("gpsr_smach.node.executor_node", exe_params)) as exes:
                problems = run_session(client, scenario, expect, exes[0])
                log = exes[0].output()
            problems += check_expectations(client, expect)
            assert not problems, "\n".join(problems) + "\n--- robot/operator ---\n" + "\n".join(
                f"{s}: {t}" for s, t in client.speech) + "\n--- executor log ---\n" + log[-6000:]
        finally:
            client.close()


def run_session(client: DialogueClient, scenario: dict[str, Any], expect: dict[str, Any], executor: Any) -> list[str]:
    """Wait (bounded) for the session to finish, staging `between` and sending a goal meanwhile."""
    problems: list[str] = []
    pending = list(scenario.get("between") or [])
    tried_goal = not expect.get("goal_rejected_while_executing")
    deadline = time.monotonic() + SESSION_WAIT
    while time.monotonic() < deadline:
        kinds = client.kinds()
        if "finished" in kinds:
            break
        if not executor.alive():
            problems.append(f"the executor ended before the session finished (events {kinds})")
            break
        for entry in list(pending):
            after = entry["after"]
            if kinds.count(after["kind"]) >= int(after.get("n", 1)):
                reply = client.stage(**stage_request({"reset": False, "clear_faults": False, **entry["stage"]}))
                if not reply.success:
                    problems.append(f"staging {entry['stage']} failed: {reply.message}")
                pending.remove(entry)
        if not tried_goal and kinds and kinds[-1] == "executing":
            _handle, run = client.send("go to the kitchen")
            if run.accepted:
                problems.append("a /gpsr/execute_command goal was accepted while a spoken command ran")
            tried_goal = True
        time.sleep(0.02)
    else:
        problems.append(f"the session did not finish within {SESSION_WAIT} s (events {client.kinds()})")
    if not tried_goal:
        problems.append("no spoken command ran, so no goal was tried meanwhile")
    if pending:
        problems.append(f"never staged: {pending}")
    return problems


def speech_missing(client: DialogueClient, expect: dict[str, Any]) -> list[str]:
    """The expected robot and operator phrases not (yet) heard in order."""
    problems = []
    for who, robot in (("robot_says", True), ("operator_says", False)):
        if who in expect:
            missing = in_order(client.said_by(robot), list(expect[who]))
            if missing is not None:
                problems.append(f"{who}: {missing!r} not said (in order {expect[who]})")
    return problems


def check_expectations(client: DialogueClient, expect: dict[str, Any]) -> list[str]:
    problems: list[str] = []
    # the last speech messages may still be on their way: wait (bounded) until what is
    # expected was heard, then judge
    deadline = time.monotonic() + SPEECH_WAIT_S
    while speech_missing(client, expect) and time.monotonic() < deadline:
        time.sleep(0.05)
    finished = [e for e in client.events if e.get("kind") == "finished"]
    if "ended_by" in expect and (not finished or finished[0].get("text") != expect["ended_by"]):
        problems.append(f"session ended by {finished[0].get('text') if finished else None!r}, "
                        f"expected {expect['ended_by']!r}")
    summaries = [e["data"]["summary"] for e in client.events if e.get("kind") == "summary"]
    not_understood = [e for e in client.events if e.get("kind") == "not_understood"
                      and int(e["data"].get("attempt", 0)) >= 3]
    commands = summaries if not not_understood else [{"text": e["text"], "outcome": "not_understood"}
                                                     for e in not_understood] + summaries
    if "commands" in expect:
        want = expect["commands"]
        if len(commands) != len(want):
            problems.append(f"{len(commands)} command(s) ran, expected {len(want)}: {commands}")
        for got, w in zip(commands, want, strict=False):
            for key, value in w.items():
                if got.get(key) != value:
                    problems.append(f"command {got.get('text')!r}: {key} {got.get(key)!r}, expected {value!r}")
    kinds = client.kinds()
    if "events" in expect and not subsequence(kinds, list(expect["events"])):
        problems.append(f"events {kinds} do not contain {expect['events']} in order")
    for kind, n in (expect.get("event_counts") or {}).items():
        if kinds.count(kind) != n:
            problems.append(f"{kinds.count(kind)} '{kind}' event(s), expected {n}")
    problems += speech_missing(client, expect)
    if "check_confirmed" in expect:
        got = [e["data"].get("confirmed") for e in client.events if e.get("kind") == "check"]
        if got != list(expect["check_confirmed"]):
            problems.append(f"belief checks {got}, expected {expect['check_confirmed']}")
    if "truth" in expect:
        problems += check_truth(client.ground_truth(), expect["truth"])
    return problems
