"""Spoken-command variation, implicit arguments, error reasons, and fuzzing of the error paths."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from interpretation.interpreter import Interpreter
from interpretation.results import InterpretationError, InterpretationResult

COKE_TO_ANNA = [["update_object_location", ["coke", "kitchen_table"]],
                ["get_object", ["coke", "kitchen_table"]],
                ["find_person_in_room", ["anna", "kitchen"]],
                ["handover_object", ["coke"]]]


@pytest.mark.parametrize("text", [
    "get the coke from the kitchen table and deliver it to anna in the kitchen",
    "GET THE COKE FROM THE KITCHEN TABLE AND DELIVER IT TO ANNA IN THE KITCHEN",
    "Get the coke from the kitchen table, and deliver it to Anna in the kitchen.",
    "get coke from kitchen table and deliver it to anna in kitchen",
    "get the coke form the kitchen table and deliver it to anna in the kitchen",
    "get the coke from the kitchen table deliver it to anna in the kitchen",
    "robot, please get the coke from the kitchen table and then deliver it to anna in the kitchen",
    "get the coca cola from the kitchen table and deliver it to anna in the kitchen",
])
def test_variations_of_one_command(interpreter: Interpreter, text: str) -> None:
    result = interpreter.interpret(text)
    assert result.ok, getattr(result, "reason", "")
    assert result.tasks.compact() == COKE_TO_ANNA


@pytest.mark.parametrize(("text", "expected"), [
    ("bring me the soup", [["get_object", ["soup"]], ["save_position", ["current_loc"]],
                           ["deliver_in_position", ["soup", "current_loc"]]]),
    ("give me the coke from the kitchen table",
     [["update_object_location", ["coke", "kitchen_table"]], ["get_object", ["coke", "kitchen_table"]],
      ["save_position", ["current_loc"]], ["deliver_in_position", ["coke", "current_loc"]]]),
    ("bring the coke to anna in the kitchen",
     [["get_object", ["coke"]], ["find_person_in_room", ["anna", "kitchen"]],
      ["handover_object", ["coke"]]]),
    ("go to the bedroom, find emma, and tell her your name",
     [["find_person_in_room", ["emma", "bedroom"]], ["wait_for_user_instruction", ["your_name"]]]),
])
def test_everyday_phrasings_outside_the_grammars(interpreter: Interpreter, text: str,
                                                 expected: list[list[object]]) -> None:
    result = interpreter.interpret(text)
    assert result.ok, getattr(result, "reason", "")
    assert result.tasks.compact() == expected


def test_implicit_place_from_context(interpreter: Interpreter) -> None:
    result = interpreter.interpret("take the coke from the desk, go to the bar, and hand it to emma")
    assert result.ok
    assert result.tasks.compact() == [
        ["update_object_location", ["coke", "desk"]], ["get_object", ["coke", "desk"]],
        ["find_person_in_room", ["emma", "bar"]], ["handover_object", ["coke"]]]


def test_paraphrase(interpreter: Interpreter) -> None:
    result = interpreter.interpret(
        "get the coke from the kitchen table and deliver it to anna in the kitchen")
    assert isinstance(result, InterpretationResult)
    assert result.paraphrase == ("You want me to get the coke from the kitchen table and hand it "
                                 "to anna in the kitchen. Is that right?")


def test_multi_word_keywords(interpreter: Interpreter) -> None:
    result = interpreter.interpret("look for the coconut milk in the living room")
    assert result.ok
    assert result.words[:2] == ["look_for", "coconut_milk"]


@pytest.mark.parametrize(("text", "reason"), [
    ("", "I did not hear a command"),
    ("   ", "I did not hear a command"),
    ("go to the garage", "I don't know the place 'garage'"),
    ("find a person in the garage and answer a question", "I don't know the room 'garage'"),
    ("the coke", "I understood the object 'coke' but not what to do with it"),
    ("a person in the kitchen", "I understood 'a person' but not what to do with them"),
    ("find emma", "not where to look for emma"),
    ("bring it to me", "I don't know what 'it' stands for"),
    ("x" * 10_000, "too long"),
    ("¿dónde está la cocina?", "I don't know the words"),
    ("<b>go</b>", "I don't know"),
    ("rm -rf / ; $(reboot)", "I don't know the words"),
])
def test_errors_say_why(interpreter: Interpreter, text: str, reason: str) -> None:
    result = interpreter.interpret(text)
    assert isinstance(result, InterpretationError)
    assert reason in result.reason
    json.dumps(result.to_dict())


def test_non_text_input_is_an_error_not_an_exception(interpreter: Interpreter) -> None:
    for bad in (None, 42, b"go to the bar", ["go"]):
        assert isinstance(interpreter.interpret(bad), InterpretationError)


@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(st.text(max_size=300))
def test_fuzz_never_raises(interpreter: Interpreter, text: str) -> None:
    result = interpreter.interpret(text)
    assert isinstance(result, InterpretationResult | InterpretationError)
    json.dumps(result.to_dict())
    if not result.ok:
        assert result.reason


WORDS = ["go", "to", "the", "kitchen", "take", "coke", "from", "desk", "it", "me", "and", ",",
         "find", "emma", "her", "follow", "answer", "a", "question", "bring", "put", "on", "in",
         "bar", "garage", "<", ">", "'", "é", "$", ";", "look", "for", "person"]


@settings(max_examples=400, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(st.lists(st.sampled_from(WORDS), max_size=25))
def test_fuzz_word_salad(interpreter: Interpreter, words: list[str]) -> None:
    result = interpreter.interpret(" ".join(words))
    if isinstance(result, InterpretationResult):
        assert result.score >= interpreter.templates.threshold
        assert [t.step for t in result.tasks] == list(range(1, len(result.tasks) + 1))
    else:
        assert result.reason


def test_cli_json_and_batch(tmp_path) -> None:  # type: ignore[no-untyped-def]
    out = subprocess.run([sys.executable, "-m", "interpretation",
                          "find a person in the kitchen and answer a question", "--json"],
                         capture_output=True, text=True, check=True)
    data = json.loads(out.stdout)
    assert data["ok"] and data["tasks"][0]["action_type"] == "find_person_in_room"
    batch = tmp_path / "cmds.txt"
    batch.write_text('go to the bar\n{"text": "go to the garage"}\n\n')
    out = subprocess.run([sys.executable, "-m", "interpretation", "--batch", str(batch)],
                         capture_output=True, text=True, check=True)
    lines = [json.loads(line) for line in out.stdout.splitlines()]
    assert [r["ok"] for r in lines] == [True, False, False]


def test_cli_batch_file_missing_or_undecodable(tmp_path, capsys) -> None:  # type: ignore[no-untyped-def]
    from interpretation.cli import main

    assert main(["--batch", str(tmp_path / "missing.txt")]) == 2
    assert "cannot read the batch file" in capsys.readouterr().err
    batch = tmp_path / "batch.txt"
    batch.write_bytes(b"go to the kitchen\n\xff\xfe bad bytes\n")
    assert main(["--batch", str(batch)]) == 0
    lines = capsys.readouterr().out.splitlines()
    assert len(lines) == 2 and '"ok": true' in lines[0] and '"ok": false' in lines[1]


@pytest.mark.parametrize("command, reason", [
    ("find bob in the kitchen", "I don't know who or what 'bob' is."),   # an object? a person?
    ("look for mary jane", "I don't know who or what 'mary jane' is."),  # the whole name
    ("bring me the unicorn from the kitchen table", "I don't know the object 'unicorn'."),
    ("find the ham in the kitchen", "I don't know who or what 'ham' is."),  # not "him" misheard
])
def test_unknown_names_are_reported_whole_and_kinds_only_when_sure(command: str, reason: str) -> None:
    from interpretation.interpreter import Interpreter
    from world_model.arena import load_arena

    result = Interpreter(load_arena("leipzig_2016")).interpret(command)
    assert not result.ok and result.reason == reason
