"""The thesis's interpreted commands (Appendix D): exactly their expected task lists."""

from __future__ import annotations

from pathlib import Path

import pytest
import yaml

from interpretation.interpreter import Interpreter

GOLDEN = yaml.safe_load((Path(__file__).parent / "commands_appendix_d.yaml").read_text())


@pytest.mark.parametrize("command", GOLDEN["commands"], ids=lambda c: c["text"])
def test_appendix_d_command(interpreter: Interpreter, command: dict) -> None:
    result = interpreter.interpret(command["text"])
    assert result.ok, getattr(result, "reason", "")
    assert result.tasks.compact() == command["expected"]
    assert all(t.plan == "user_speech" for t in result.tasks)
    assert [t.step for t in result.tasks] == list(range(1, len(result.tasks) + 1))


def test_the_arena_has_the_vocabulary_appendix_d_needs(interpreter: Interpreter) -> None:
    kinds = interpreter.vocabulary.kinds
    needed = GOLDEN["vocabulary_needed"]
    for kind, key in (("room", "rooms"), ("placement", "placements"), ("object", "objects"),
                      ("person", "names")):
        for word in needed[key]:
            assert kind in kinds.get(word.replace(" ", "_"), ()), (kind, word)


def test_chapter_3_worked_example(interpreter: Interpreter) -> None:
    result = interpreter.interpret("find a person in the kitchen and answer a question")
    assert result.ok
    assert result.words == ["find", "man", "in", "kitchen", "and", "answer", "a_question"]
    assert list(result.syntax) == ["vrb", "noun", "prep", "noun", "seq", "vrb", "noun"]
    assert result.tasks.to_sexpr() == (
        "(task (plan user_speech) (action_type find_person_in_room) (params kitchen) (step 1))\n"
        "(task (plan user_speech) (action_type wait_for_user_instruction) (params a_question)"
        " (step 2))"
    )


def test_every_action_type_is_documented() -> None:
    from interpretation.templates import TemplateSet

    doc = (Path(__file__).parents[2] / "interpretation" / "ACTION_TYPES.md").read_text()
    produced = {a for t in TemplateSet.load().templates for a, _ in t.conceptual_dependency}
    for action_type in produced:
        assert f"`{action_type}`" in doc, action_type
