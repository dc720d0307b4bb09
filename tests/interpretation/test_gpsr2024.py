"""The 2024-2026 command set: generated commands understood exactly, in every arena; the
strict matcher reads them back to the same truth; every named word is kept."""

from __future__ import annotations

import dataclasses
import json
from pathlib import Path

import pytest

from interpretation.generate import GPSR2024, generate
from interpretation.generate.__main__ import main as generate_main
from interpretation.generate.gpsr2024 import CommandSet
from interpretation.generate.match2024 import Matcher, NoMatch
from interpretation.interpreter import Interpreter
from world_model.arena import Arena, load_arena

HERE = Path(__file__).parent
ARENAS = ["leipzig_2016", "harbour_flat", str(HERE / "arena_lakeside.yaml")]
PER_STRUCTURE = 50
COMMAND_SET = CommandSet.load()


@pytest.fixture(scope="module", params=ARENAS, ids=lambda a: Path(a).stem)
def arena(request: pytest.FixtureRequest) -> Arena:
    return load_arena(request.param)


@pytest.fixture(scope="module")
def reader(arena: Arena) -> Interpreter:
    return Interpreter(arena)


@pytest.fixture(scope="module")
def commands(arena: Arena) -> list:
    out = []
    for i, name in enumerate(COMMAND_SET.main):
        out.extend(generate(GPSR2024, arena, PER_STRUCTURE, seed=1000 + i, structure=name))
    return out


def test_the_command_set_has_its_structures() -> None:
    assert len(COMMAND_SET.main) == 23
    assert sum(len(parts) for parts in COMMAND_SET.follow_ups.values()) == 14


def test_every_structure_and_follow_up_is_generated(commands: list) -> None:
    said = {part["name"] for c in commands for part in c.derivation["parts"]}
    assert said == set(COMMAND_SET.names)


def test_generated_commands_are_understood_exactly(reader: Interpreter, commands: list) -> None:
    wrong = []
    for c in commands:
        result = reader.interpret(c.text)
        if not result.ok or result.tasks.compact() != c.tasks.compact() \
                or result.structure != c.derivation["structure"]:
            wrong.append((c.text, c.tasks.compact(), result.to_dict()))
    assert not wrong, wrong[:3]


def test_the_strict_matcher_gives_back_the_generators_truth(arena: Arena, commands: list) -> None:
    matcher = Matcher(arena)
    for c in commands:
        reading = matcher.read(c.text)
        assert reading.structure == c.derivation["structure"], c.text
        assert reading.tasks.compact() == c.tasks.compact(), c.text


def test_every_named_word_is_among_the_task_params(commands: list) -> None:
    for c in commands:
        params = {p for task in c.tasks.compact() for p in task[1]}
        for part in c.derivation["parts"]:
            for slot, filler in part["fillers"].items():
                if slot.startswith("verb:") or slot == "art":
                    continue
                assert set(filler["values"]) <= params, (c.text, slot, filler)


def test_described_people_keep_their_description(interpreter: Interpreter) -> None:
    result = interpreter.interpret("find a lying person in the office and follow them")
    assert result.ok, result.reason
    assert result.tasks.compact() == [["find_person_in_room", ["man", "office", "lying"]],
                                      ["follow_person", ["man"]]]
    result = interpreter.interpret("greet the person wearing a red shirt in the kitchen and "
                                   "answer a quiz")
    assert result.ok, result.reason
    assert result.tasks.compact()[0] == ["find_person_in_room", ["man", "kitchen", "red", "shirt"]]
    assert result.structure == "greetClothDscInRm+answerQuestion"


@pytest.mark.parametrize("text, tasks", [
    ("tell me how many drinks there are on the bookcase", [["count_objects", ["drinks", "bookcase"]]]),
    ("tell me what is the heaviest object on the kitchen table",
     [["tell_extreme_object", ["heaviest", "kitchen_table"]]]),
    ("guide anna from the desk to the bedroom",
     [["find_person_in_room", ["anna", "desk"]], ["guide_person", ["anna", "bedroom"]]]),
    # 2016's wording of a gesture is the same value as 2024's
    ("find a person rising left arm in the kitchen and follow them",
     [["find_person_in_room", ["man", "kitchen", "raising_left_arm"]], ["follow_person", ["man"]]]),
    # the generator's article slip
    ("take an coke from the bookcase and deliver it to me",
     [["update_object_location", ["coke", "bookcase"]], ["get_object", ["coke", "bookcase"]],
      ["save_position", ["current_loc"]], ["deliver_in_position", ["coke", "current_loc"]]]),
])
def test_the_issues_commands(interpreter: Interpreter, text: str, tasks: list) -> None:
    result = interpreter.interpret(text)
    assert result.ok, result.reason
    assert result.tasks.compact() == tasks


def test_an_arena_name_wins_over_a_word_list_word(leipzig: Arena) -> None:
    # the official object list has an "orange", the colour list one too
    home = dataclasses.replace(leipzig, objects={**leipzig.objects, "orange": dataclasses.replace(
        leipzig.objects["coke"], name="orange")})
    reader = Interpreter(home)
    result = reader.interpret("take an orange from the bookcase and deliver it to me")
    assert result.ok, result.reason
    assert result.tasks.compact()[1] == ["get_object", ["orange", "bookcase"]]
    result = reader.interpret("tell me how many people in the kitchen are wearing orange shirts")
    assert result.ok, result.reason
    assert result.tasks.compact() == [["count_people", ["kitchen", "orange", "shirt"]]]


def test_a_named_word_left_unused_is_an_error(interpreter: Interpreter) -> None:
    result = interpreter.interpret("bring me a coke and a beer from the bookcase")
    assert not result.ok
    assert "'beer'" in result.reason


def test_an_unresolvable_reference_is_named(interpreter: Interpreter) -> None:
    result = interpreter.interpret("follow them to the kitchen")
    assert not result.ok
    assert "'them'" in result.reason


def test_her_and_him_follow_the_arenas_gender(interpreter: Interpreter, leipzig: Arena) -> None:
    man = next(n for n, p in leipzig.people.items() if p.gender == "male")
    result = interpreter.interpret(f"meet {man} in the kitchen and follow her")
    assert not result.ok
    assert "'her'" in result.reason
    result = interpreter.interpret(f"meet {man} in the kitchen and follow him")
    assert result.ok, result.reason
    assert result.tasks.compact()[-1] == ["follow_person", [man]]


def test_unknown_words_are_quoted_as_said(interpreter: Interpreter) -> None:
    result = interpreter.interpret("tell me how many Gizmos there are on the bookcase")
    assert not result.ok
    assert "'Gizmos'" in result.reason


def test_the_matcher_says_when_a_line_matches_nothing(leipzig: Arena) -> None:
    matcher = Matcher(leipzig)
    with pytest.raises(NoMatch, match="matches no structure"):
        matcher.read("please find the coke for me")
    # the official generator's capitals and a final stop are read as the words they are
    reading = matcher.read("Meet Anna in the kitchen and follow them.")
    assert reading.structure == "meetPrsAtBeac+followPrs"


def test_truth_of_reads_a_file(tmp_path: Path, leipzig: Arena, capsys: pytest.CaptureFixture[str]) -> None:
    lines = [c.text for c in generate(GPSR2024, leipzig, 20, seed=5)]
    source = tmp_path / "commands.txt"
    source.write_text("\n".join(lines + ["go somewhere nice"]) + "\n", encoding="utf-8")
    assert generate_main(["--truth-of", str(source), "--arena", "leipzig_2016"]) == 1
    records = [json.loads(line) for line in capsys.readouterr().out.splitlines()]
    assert [r["ok"] for r in records] == [True] * 20 + [False]
    assert all(r["structure"] and r["tasks"] for r in records[:20])
    assert "matches no structure" in records[-1]["reason"]


def test_the_official_generators_data_files_list_the_arenas_words(tmp_path: Path, leipzig: Arena) -> None:
    from interpretation.generate.cmdgen_data import write_cmdgen_data

    write_cmdgen_data(leipzig, tmp_path)
    rows = {name: [line.strip("| ").split(" | ") for line in
                   (tmp_path / name).read_text(encoding="utf-8").splitlines()[2:] if line.startswith("|")]
            for name in ("names/names.md", "maps/room_names.md", "maps/location_names.md")}
    assert {r[0].lower() for r in rows["names/names.md"]} == set(leipzig.people)
    assert {r[0].replace(" ", "_") for r in rows["maps/room_names.md"]} == set(leipzig.rooms)
    marked = {r[1].removesuffix(" (p)").replace(" ", "_") for r in rows["maps/location_names.md"]
              if r[1].endswith("(p)")}
    assert marked == set(leipzig.placements)
    objects = (tmp_path / "objects/objects.md").read_text(encoding="utf-8")
    assert objects.count("# Class ") == len(leipzig.categories)
    assert all(f"| {o} |" in objects for o in leipzig.objects)


def test_the_lexicons_values_are_the_worlds() -> None:
    from interpretation.vocabulary import Lexicon
    from world_model.attributes import Colour, Comparison, Garment, Gesture, Posture

    lex = Lexicon.load()
    for table, values in ((lex.gestures, Gesture), (lex.postures, Posture), (lex.colours, Colour),
                          (lex.garments, Garment), (lex.comparisons, Comparison)):
        assert set(table) == {v.value for v in values}
