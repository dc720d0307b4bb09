"""The demo's printing and its session file (no ROS)."""

from __future__ import annotations

from rich.console import Console

from gpsr_smach.demo.printing import outcome_table, plan_table, speech_line
from gpsr_smach.demo.steps import load_steps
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


def test_demo_session_gives_every_appendix_d_command():
    from pathlib import Path

    import yaml

    seed = Path(__file__).parents[1] / "interpretation" / "commands_appendix_d.yaml"
    wanted = [c["text"] for c in yaml.safe_load(seed.read_text())["commands"]]
    said = [s.say for s in load_steps()]
    assert [w for w in wanted if w not in said] == []


def test_demo_forgets_after_staging_but_not_before_the_belief_check():
    steps = load_steps()
    checks = [s for s in steps if s.say.startswith("is the")]
    assert len(checks) == 1 and checks[0].stages and not checks[0].forget
    assert all(s.forget for s in steps if s.stages and s not in checks)


def test_printer_orders_lines_by_sim_time_across_topics():
    from gpsr_smach.demo.printing import Printer

    console = Console(width=100, record=True, color_system=None)
    printer = Printer(console)
    printer.titles.put("a title")
    printer.add("second", 2.0)
    printer.add("first", 1.0)           # arrived late from another topic
    printer.ready(3.0)
    printer.add("ready", 3.0)
    printer.add("no stamp")             # takes the latest stamp: after "ready"
    printer.close()
    lines = [line.strip() for line in console.export_text().splitlines() if line.strip()]
    assert lines[:2] == ["first", "second"] and "a title" in lines[2] and lines[3:] == ["ready", "no stamp"]


def test_demo_session_goes_on_with_commands_of_the_2024_set():
    """After the thesis's commands the session gives 2024-2026 commands in the official
    generator's wording (its strict reader reads them): counting, a comparison, people by
    gesture, pose and clothes, guiding, the trash."""
    from interpretation.generate.match2024 import Matcher, NoMatch

    matcher = Matcher(load_arena("leipzig_2016"))
    structures = []
    for step in load_steps():
        try:
            structures.append(matcher.read(step.say).structure)
        except NoMatch:
            continue
    wanted = {"countObjOnPlcmt", "tellCatPropOnPlcmt", "findPrsInRoom+talkInfo", "tellPrsInfoInLoc",
              "guideClothPrsFromBeacToBeac", "countPrsInRoom", "takeObjFromPlcmt+putObjInTrash"}
    assert wanted <= set(structures), structures
