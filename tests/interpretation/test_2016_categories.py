"""The 2016 Leipzig Categories II and III: every structure of both grammars, generated in three
arenas, read by the interpreter into exactly the ground truth of its derivation; the strict
reader (``--truth-of``) gives that same truth from the words alone; Category III's vaguer
words and notes."""

from __future__ import annotations

import collections
import json
import subprocess
import sys
from pathlib import Path
from typing import Any

import pytest

from interpretation.generate import generate, grammar_by_name
from interpretation.generate.read_grammar import GrammarReader, NoReading
from interpretation.generate.truth import walk
from interpretation.interpreter import Interpreter
from world_model.arena import Arena, load_arena

from .conftest import misread

HERE = Path(__file__).parent
ARENAS = ["leipzig_2016", "harbour_flat", str(HERE / "arena_lakeside.yaml")]
GRAMMARS = ["2016-cat2", "2016-cat3"]
PER_STRUCTURE = 50
NAMED_KINDS = ("object", "placement", "beacon", "room", "name", "gesture", "category")
COUNT = 3600  # enough that each of the 33 structures below is drawn at least 50 times


@pytest.fixture(scope="module", params=ARENAS, ids=["leipzig", "harbour", "lakeside"])
def arena(request: pytest.FixtureRequest) -> Arena:
    return load_arena(request.param)


@pytest.fixture(scope="module")
def arena_interpreter(arena: Arena) -> Interpreter:
    return Interpreter(arena)


def structure(derivation: dict[str, Any]) -> str:
    """A command's structure: the ``$complex`` alternative and the triple/double rule's
    alternative in it (``triple.2``, ``single+doubler.5``)."""
    complex_ = derivation["children"][1]
    parts = [f"{c['rule']}.{c['alt']}" for c in complex_["children"]
             if c.get("rule") in ("triple", "doubler", "doublel")]
    return f"complex.{complex_['alt']}:" + "+".join(parts)


@pytest.mark.parametrize("grammar", GRAMMARS)
def test_every_structure_is_understood_exactly(arena: Arena, arena_interpreter: Interpreter,
                                               grammar: str) -> None:
    commands = generate(grammar, arena, COUNT, seed=2016)
    seen = collections.Counter(structure(c.derivation) for c in commands)
    rules = grammar_by_name(grammar).rules
    expected = 1 + len(rules["triple"]) + len(rules["doubler"]) + len(rules["doublel"])
    assert len(seen) == expected, sorted(seen)
    assert min(seen.values()) >= PER_STRUCTURE, seen.most_common()[-3:]
    for cmd in commands:
        # every word the command names is among the task params ("a person" names no one)
        params = {p for t in cmd.tasks for p in t.params}
        named = {n["value"] for n in walk(cmd.derivation)
                 if n.get("wildcard") in NAMED_KINDS and n["value"] != "man"}
        assert named <= params, (cmd.text, named - params)
    wrong = misread(arena_interpreter, commands)
    assert not wrong, f"{len(wrong)} of {COUNT} wrong, e.g. {wrong[:3]}"


@pytest.mark.parametrize("grammar", GRAMMARS)
def test_the_strict_reader_gives_the_generators_truth(arena: Arena, grammar: str) -> None:
    reader = GrammarReader(grammar_by_name(grammar), arena)
    for cmd in generate(grammar, arena, 300, seed=7):
        assert reader.read(cmd.text).tasks.compact() == cmd.tasks.compact(), cmd.text


def test_category_3_says_things_vaguer(leipzig: Arena) -> None:
    commands = generate("2016-cat3", leipzig, 1500, seed=3)
    hidden = [n for c in commands for n in walk(c.derivation) if n.get("obfuscated")]
    kinds = {n["wildcard"] for n in hidden}
    assert kinds == {"object", "placement", "beacon", "room", "name"}
    for node in hidden:
        said, real = node["value"], node["hidden"]
        if node["wildcard"] == "object":
            assert said == leipzig.objects[real].category
        elif node["wildcard"] in ("placement", "beacon"):
            assert said == leipzig.locations[real].room
        elif node["wildcard"] == "room":
            assert said == "room" and real in leipzig.rooms
        else:
            assert said == "man" and real in leipzig.people
    # the world has what the command hides: a category's object is staged, not the category
    for cmd in commands:
        assert set(cmd.staging.objects) <= set(leipzig.objects), cmd.text


def test_an_unsaid_room_is_asked_for_first(interpreter: Interpreter) -> None:
    result = interpreter.interpret("Could you find Noah in the bed, and guide him to the room.")
    assert result.ok, result.reason
    assert result.tasks.compact() == [["ask_operator", ["room"]],
                                      ["find_person_in_room", ["noah", "bed"]],
                                      ["guide_person", ["noah", "room"]]]


def test_vaguer_words_become_the_task_params(interpreter: Interpreter) -> None:
    cases = {
        "find a snacks in the kitchen, and place it on the bookcase":
            [["update_object_location", ["snacks", "kitchen"]], ["get_object", ["snacks", "kitchen"]],
             ["put_object_in_location", ["bookcase", "snacks"]]],
        "place a coke on the kitchen, find Emma in the bedroom, and answer a question":
            [["get_object", ["coke"]], ["put_object_in_location", ["kitchen", "coke"]],
             ["find_person_in_room", ["emma", "bedroom"]], ["wait_for_user_instruction", ["a_question"]]],
        "find a person in the bed, and answer a question":
            [["find_person_in_room", ["bed"]], ["wait_for_user_instruction", ["a_question"]]],
        "take the coke from the desk, give it to Emma in the bedroom, and follow her":
            [["update_object_location", ["coke", "desk"]], ["get_object", ["coke", "desk"]],
             ["find_person_in_room", ["emma", "bedroom"]], ["handover_object", ["coke"]],
             ["follow_person", ["emma"]]],
        "locate Noah in the sink, and escort him to the exit":
            [["find_person_in_room", ["noah", "sink"]], ["guide_person", ["noah", "exit"]]],
    }
    for text, tasks in cases.items():
        result = interpreter.interpret(text)
        assert result.ok, (text, result.reason)
        assert result.tasks.compact() == tasks, text


def test_a_line_outside_the_grammar_is_said_so(leipzig: Arena) -> None:
    reader = GrammarReader(grammar_by_name("2016-cat2"), leipzig)
    with pytest.raises(NoReading, match="matches no command"):
        reader.read("follow james who is at the desk")   # one task: the grammar chains two or three
    with pytest.raises(NoReading, match="empty"):
        reader.read(" . ")


def test_meta_notes_and_the_object_that_is_not_there(leipzig: Arena) -> None:
    commands = generate("2016-cat3", leipzig, 600, seed=5)
    notes = {n for c in commands for n in c.notes}
    assert "The object is not there" in notes and "All paths are blocked" in notes
    assert any(n.startswith("Replace with ") and "{" not in n for n in notes)
    gone = [c for c in commands if "The object is not there" in c.notes]
    assert gone
    for cmd in gone:
        rules = [n for n in walk(cmd.derivation)
                 if any(c.get("meta") == "The object is not there" for c in n.get("children", ()))]
        absent = {c["value"] for rule in rules for c in walk(rule) if c.get("wildcard") == "object"}
        assert absent and not absent & set(cmd.objects), cmd.text


def test_truth_of_reads_a_file_of_2016_lines(tmp_path: Path, leipzig: Arena) -> None:
    lines = [c.text for c in generate("2016-cat3", leipzig, 5, seed=9)]
    lines.append("dance a tango with me")
    path = tmp_path / "lines.txt"
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")
    run = subprocess.run([sys.executable, "-m", "interpretation.generate", "--truth-of", str(path),
                          "--grammar", "2016-cat3"], capture_output=True, text=True, timeout=120)
    records = [json.loads(line) for line in run.stdout.splitlines()]
    assert run.returncode == 1  # one line matched nothing
    assert [r["ok"] for r in records] == [True] * 5 + [False]
    assert "matches no command" in records[-1]["reason"]
