"""The session machine against a fake robot whose operator follows the simulator's rules."""

from __future__ import annotations

import datetime as dt

import pytest

from gpsr_smach.dialogue.open_challenge import Sighting
from gpsr_smach.dialogue.session import Session
from gpsr_smach.dialogue.session_config import SessionConfig
from gpsr_smach.phrases import READY
from interpretation.interpreter import Interpreter
from interpretation.requests import RequestInterpreter
from tests.gpsr_smach.session_fakes import FakeRobot, FakeRunner
from world_model.arena import Arena, load_arena
from world_model.world import WorldModel

CLOCK = dt.datetime(2016, 7, 1, 10, 30)


@pytest.fixture(scope="module")
def leipzig() -> Arena:
    return load_arena("leipzig_2016")


@pytest.fixture(scope="module")
def interpreter(leipzig: Arena) -> Interpreter:
    return Interpreter(leipzig)


@pytest.fixture(scope="module")
def requests(leipzig: Arena) -> RequestInterpreter:
    return RequestInterpreter(leipzig)


def run(leipzig, interpreter, requests, script: str, runner: FakeRunner | None = None,
        config: SessionConfig | None = None, sightings: list[Sighting] | None = None,
        world: WorldModel | None = None):
    robot = FakeRobot.from_yaml(script, sightings)
    runner = runner or FakeRunner()
    world = world or WorldModel(leipzig)
    session = Session(robot, runner, interpreter, requests, world,
                      config or SessionConfig(listen_timeout=5.0), clock=lambda: CLOCK)
    report = session.run()
    return robot, runner, report


def test_one_command_confirmed_executed_and_reported(leipzig, interpreter, requests):
    robot, runner, report = run(leipzig, interpreter, requests, """
operator:
  commands: [get the coke from the desk and deliver it to anna in the kitchen]
""")
    assert runner.ran == ["get the coke from the desk and deliver it to anna in the kitchen"]
    assert robot.said[0] == READY
    assert any("Is that right?" in s for s in robot.said)
    assert "robot yes" in robot.heard
    assert any(s.startswith("I finished the command.") for s in robot.said)
    assert [c["outcome"] for c in report.commands] == ["succeeded"]
    assert report.ended_by == "silence"
    assert robot.said[-1] == "Goodbye."


def test_robot_no_then_a_new_command(leipzig, interpreter, requests):
    robot, runner, report = run(leipzig, interpreter, requests, """
operator:
  commands: [go to the kitchen, go to the bedroom]
  rules:
    - {when_robot_says: "go to the kitchen.*is that right", reply: robot no, times: 1}
""")
    assert runner.ran == ["go to the bedroom"]
    assert "robot no" in robot.heard
    assert any("command again" in s for s in robot.said)


def test_unintelligible_then_a_repeat(leipzig, interpreter, requests):
    robot, runner, report = run(leipzig, interpreter, requests, """
operator:
  commands: [go to the garage]
  rules:
    - {when_robot_says: "please repeat", reply: go to the kitchen, times: 1}
""")
    assert runner.ran == ["go to the kitchen"]
    assert any("garage" in s and "Please repeat" in s for s in robot.said)


def test_three_failures_to_understand(leipzig, interpreter, requests):
    robot, runner, report = run(leipzig, interpreter, requests, """
operator:
  commands: [go to the garage, go to the kitchen]
""")
    # the operator repeats the same sentence twice; the third failure drops it
    assert robot.heard[:3] == ["go to the garage"] * 3
    assert sum("Please repeat" in s for s in robot.said) == 2
    assert any("three times" in s for s in robot.said)
    assert report.commands[0]["outcome"] == "not_understood"
    assert runner.ran == ["go to the kitchen"]


def test_a_question_in_the_middle_of_a_session(leipzig, interpreter, requests):
    world = WorldModel(leipzig)
    world.seen_at("coke", "desk", time=1.0)
    robot, runner, report = run(leipzig, interpreter, requests, """
operator:
  commands: [go to the kitchen, where is the coke, what time is it, go to the bedroom]
""", world=world)
    assert runner.ran == ["go to the kitchen", "go to the bedroom"]
    assert any("coke on the desk" in s for s in robot.said)
    assert "It is 10:30." in robot.said


def test_explain_the_plan_before_confirming(leipzig, interpreter, requests):
    robot, runner, report = run(leipzig, interpreter, requests, """
operator:
  commands: [take the coke from the desk and bring it to me]
  rules:
    - {when_robot_says: "you want me to", reply: explain the plan, times: 1}
""")
    explained = [s for s in robot.said if s.startswith("My plan has")]
    assert explained and "step 1, I will go to the desk" in explained[0]
    assert runner.ran == ["take the coke from the desk and bring it to me"]


def test_no_confirmation_in_batch_runs(leipzig, interpreter, requests):
    robot, runner, report = run(leipzig, interpreter, requests, """
operator:
  commands: [go to the kitchen]
""", config=SessionConfig(confirm=False, listen_timeout=1.0))
    assert runner.ran == ["go to the kitchen"]
    assert not any("Is that right?" in s for s in robot.said)


def test_low_confidence_is_confirmed_even_in_batch_runs(leipzig, interpreter, requests):
    """A task list from the trained-parser fallback is marked low_confidence: confirmed always."""
    import dataclasses

    class Unsure:
        def interpret(self, text):  # type: ignore[no-untyped-def]
            result = interpreter.interpret(text)
            return dataclasses.replace(result, low_confidence=True) if result.ok else result

    robot, runner, report = run(leipzig, Unsure(), requests, """
operator:
  commands: [go to the kitchen]
""", config=SessionConfig(confirm=False, listen_timeout=1.0))
    assert any("Did you mean: go to the kitchen?" in s for s in robot.said)
    assert runner.ran == ["go to the kitchen"]


def test_a_reworded_command_is_asked_about_even_in_batch_runs(leipzig, interpreter, requests):
    """Read in the grammars' wording after a rewording that moved words: below full
    confidence, so the robot asks "Did you mean ...?" before it runs, confirmation off or on."""
    robot, runner, report = run(leipzig, interpreter, requests, """
operator:
  commands: ["In the kitchen, find Anna"]
""", config=SessionConfig(confirm=False, listen_timeout=1.0))
    assert any("did you mean: find anna in the kitchen?" in s.lower() for s in robot.said)
    assert "robot yes" in robot.heard
    assert runner.ran == ["In the kitchen, find Anna"]


def test_that_is_all_ends_the_session(leipzig, interpreter, requests):
    robot, runner, report = run(leipzig, interpreter, requests, """
operator:
  commands: [go to the kitchen, that is all]
""")
    assert report.ended_by == "operator"
    assert robot.said[-1] == "Goodbye."


def test_silent_operator_ends_bounded(leipzig, interpreter, requests):
    robot, runner, report = run(leipzig, interpreter, requests, """
operator:
  defaults: false
""", config=SessionConfig(max_silences=2, listen_timeout=1.0))
    assert report.ended_by == "silence"
    assert robot.said.count(READY) == 2


def test_unset_bounds_keep_the_robot_waiting_for_a_command(leipzig, interpreter, requests):
    script = """
operator:
  rules:
    - {when_robot_says: "ready", silent: true, times: 4}
  commands: [that is all]
"""
    _robot, _runner, report = run(leipzig, interpreter, requests, script,
                                  config=SessionConfig(max_silences=0, max_turns=0, listen_timeout=1.0))
    assert report.ended_by == "operator"  # four silences did not end it
    _robot, _runner, report = run(leipzig, interpreter, requests, script,
                                  config=SessionConfig(max_silences=3, listen_timeout=1.0))
    assert report.ended_by == "silence"


def test_max_turns_bounds_a_chatty_operator(leipzig, interpreter, requests):
    robot, runner, report = run(leipzig, interpreter, requests, """
operator:
  rules:
    - {when_robot_says: ".", reply: blah blah}
""", config=SessionConfig(max_turns=7, listen_timeout=1.0))
    assert report.ended_by == "max_turns"


def test_failed_task_is_reported(leipzig, interpreter, requests):
    robot, runner, report = run(leipzig, interpreter, requests, """
operator:
  commands: [take the coke from the desk and bring it to me]
""", runner=FakeRunner(fail={"get_object"}))
    assert any(s.startswith("I could not finish the command.") and "not there" in s for s in robot.said)


def test_belief_check_confirmed(leipzig, interpreter, requests):
    world = WorldModel(leipzig)
    world.taken("coke", time=1.0)
    world.handed_to("coke", "anna", time=2.0)
    seen = [Sighting("anna", "person", 5.1, 4.95, room="kitchen"),
            Sighting("coke", "object", 5.3, 5.0, room="kitchen")]
    robot, runner, report = run(leipzig, interpreter, requests, """
operator:
  commands: [is the coke with anna]
""", sightings=seen, world=world)
    assert robot.looked and robot.looked[0].person == "anna"
    assert any(s.startswith("Yes, Anna has the coke") for s in robot.said)


def test_belief_check_contradicted(leipzig, interpreter, requests):
    world = WorldModel(leipzig)
    world.taken("coke", time=1.0)
    world.handed_to("coke", "anna", time=2.0)
    seen = [Sighting("anna", "person", 5.1, 4.95, room="kitchen"),
            Sighting("coke", "object", 3.5, 4.0, location="kitchen_table", room="kitchen")]
    robot, runner, report = run(leipzig, interpreter, requests, """
operator:
  commands: [verify that anna has the coke]
""", sightings=seen, world=world)
    assert any("I gave the coke to Anna, but she does not have it now. I see it on the kitchen table."
               in s for s in robot.said)
    coke = world.item("coke")
    assert coke is not None and coke.zone == "kitchen_table"


def test_session_is_a_smach_machine(leipzig, interpreter, requests):
    robot = FakeRobot.from_yaml("operator: {}")
    session = Session(robot, FakeRunner(), interpreter, requests, WorldModel(leipzig))
    children = set(session.machine.get_children())
    assert {"ANNOUNCE", "LISTEN", "UNDERSTAND", "CONFIRM", "EXECUTE", "REPORT", "ANSWER",
            "CHECK_BELIEF", "FINISH"} <= children
