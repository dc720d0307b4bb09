"""The demo's printing and its session file (no ROS)."""

from __future__ import annotations

from rich.console import Console

from gpsr_smach.demo import load_steps, outcome_table, plan_table, speech_line
from interpretation.interpreter import Interpreter
from interpretation.requests import RequestInterpreter
from world_model.arena import load_arena


def render(renderable) -> str:
    console = Console(width=100, record=True, color_system=None)
    console.print(renderable)
    return console.export_text()


def test_speech_line_has_sim_time_speaker_and_text():
    out = render(speech_line(12.34, "operator", "robot yes"))
    assert "[   12.3s]" in out and "operator: robot yes" in out


def test_plan_and_outcome_tables():
    tasks = [{"step": 1, "action_type": "get_object", "params": ["coke", "desk"]}]
    assert "get_object" in render(plan_table("take the coke", tasks))
    summary = {"outcome": "failed", "outcomes": [{"step": 1, "action_type": "get_object",
                                                  "outcome": "failed", "reason": "NOT_FOUND",
                                                  "message": "no coke"}]}
    out = render(outcome_table(summary))
    assert "outcome: failed" in out and "NOT_FOUND — no coke" in out


def test_every_demo_sentence_is_understood():
    arena = load_arena("leipzig_2016")
    commands, requests = Interpreter(arena), RequestInterpreter(arena)
    for step in load_steps():
        request = requests.interpret(step.say)
        assert (request is not None and request.ok) or commands.interpret(step.say).ok, step.say
