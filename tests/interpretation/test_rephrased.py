"""Reworded commands (the 2026 rule): the rewording sets read right, and never wrongly.

The sets in ``rephrased/`` are hand-written rewordings of generated commands with the task
list of the command each rewords (their headers say how each was written). A rewording may
be refused (an error, or a question in a session); it may never give a task list other than
its command's. The sets were written apart from the rules; each one's floor is below what it
reads today, so a change that loses readings fails here.
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass
from functools import cache
from pathlib import Path

import pytest
import yaml
from hypothesis import given, settings
from hypothesis import strategies as st

from interpretation.generate import GPSR2024, generate
from interpretation.interpreter import Interpreter
from interpretation.results import InterpretationResult
from interpretation.rewording import LOST, Rewriter, restore
from interpretation.vocabulary import Lexicon
from world_model.arena import load_arena

HERE = Path(__file__).parent
SETS = HERE / "rephrased"
ROOT = HERE.parent.parent

#: set file -> the share of its rewordings that must give exactly their command's task list
FLOORS = {"dev_leipzig.yaml": 0.97, "holdout_lakeside.yaml": 0.97, "holdout_harbour.yaml": 0.97,
          "holdout_birchwood.yaml": 0.97, "final_leipzig.yaml": 0.97, "final_lakeside.yaml": 0.97,
          "final_harbour.yaml": 0.97, "final_birchwood.yaml": 0.97}


#: Rewordings read as another task list that does the same, each with why it is left so.
SAME_PLAN = {
    "go to the bar, grab the egg there and hand it to jacob at the desk":
        "'there' is the bar said before, so going there is part of taking the egg (one task "
        "fewer, the same driving); the command it rewords names the bar twice",
    "Go to the writing desk and find Omar. Then follow him to the living room.":
        "read as the thesis grammar's 'find omar ... and follow him to the living room', whose "
        "task list writes following as get_object of the person (the 2024 set writes "
        "follow_person): the same find and follow, in the older notation",
}


@dataclass(frozen=True)
class Rewording:
    set_name: str
    arena: str
    grammar: str
    level: int
    styles: tuple[str, ...]
    text: str
    tasks: list[list[object]]


def rewordings(name: str) -> Iterator[Rewording]:
    data = yaml.safe_load((SETS / name).read_text(encoding="utf-8"))
    for item in data["items"]:
        arena = str(item.get("arena", data.get("arena")))
        for rw in item["rewordings"]:
            yield Rewording(name, arena, item["grammar"], int(rw["level"]), tuple(rw["styles"]),
                            rw["text"], item["tasks"])


@cache
def reader(arena: str) -> Interpreter:
    path = ROOT / arena
    return Interpreter(load_arena(str(path) if path.suffix == ".yaml" else arena))


@pytest.mark.parametrize("name", sorted(FLOORS))
def test_a_rewording_set_reads_right_and_never_wrong(name: str) -> None:
    exact, wrong, total = 0, [], 0
    for rw in rewordings(name):
        total += 1
        result = reader(rw.arena).interpret(rw.text)
        if result.ok and result.tasks.compact() == rw.tasks:
            exact += 1
        elif result.ok and rw.text not in SAME_PLAN:
            wrong.append(f"{rw.text!r}: {result.tasks.compact()} (wanted {rw.tasks})")
    assert total >= 230
    assert not wrong, "a rewording read as another plan:\n" + "\n".join(wrong)
    assert exact / total >= FLOORS[name], f"{exact}/{total} exact"


def test_every_style_and_level_is_in_the_development_set() -> None:
    items = list(rewordings("dev_leipzig.yaml"))
    styles = {s for rw in items for s in rw.styles}
    assert styles >= {"polite", "filler", "contraction", "casual_verb", "relative", "reorder",
                      "question", "ellipsis", "described", "pronoun", "split", "punctuation"}
    assert {rw.level for rw in items if rw.grammar == "gpsr2024"} == {1, 2, 3}
    assert {rw.grammar for rw in items} == {"thesis", "2016-cat1", "2016-cat2", "2016-cat3", "gpsr2024"}
    assert len(items) >= 300


@pytest.mark.parametrize(("text", "expected"), [
    ("From the desk, take the chips and bring them to me",
     [["update_object_location", ["chips", "desk"]], ["get_object", ["chips", "desk"]],
      ["save_position", ["current_loc"]], ["deliver_in_position", ["chips", "current_loc"]]]),
    ("find anna at the kitchen table, then james at the bar",
     [["find_person_in_room", ["anna", "kitchen_table"]], ["find_person_in_room", ["james", "bar"]]]),
    ("take the chips from the desk and take them to alfred in the office",
     [["update_object_location", ["chips", "desk"]], ["get_object", ["chips", "desk"]],
      ["find_person_in_room", ["alfred", "office"]], ["handover_object", ["chips"]]]),
    ("carry the soup from the desk to alfred in the office",
     [["update_object_location", ["soup", "desk"]], ["get_object", ["soup", "desk"]],
      ["find_person_in_room", ["alfred", "office"]], ["handover_object", ["soup"]]]),
    ("How many drinks are on the bookcase?", [["count_objects", ["drinks", "bookcase"]]]),
    ("Which object on the kitchen table is the heaviest?",
     [["tell_extreme_object", ["heaviest", "kitchen_table"]]]),
    ("Would you mind bringing me the coke that is on the desk?",
     [["update_object_location", ["coke", "desk"]], ["get_object", ["coke", "desk"]],
      ["save_position", ["current_loc"]], ["deliver_in_position", ["coke", "current_loc"]]]),
    ("Anna, who's in the corridor... tell her the time!",
     [["find_person_in_room", ["anna", "corridor"]], ["wait_for_user_instruction", ["the_time"]]]),
    ("Could you, um, grab the coke off the kitchen table for me?",
     [["update_object_location", ["coke", "kitchen_table"]], ["get_object", ["coke", "kitchen_table"]],
      ["save_position", ["current_loc"]], ["deliver_in_position", ["coke", "current_loc"]]]),
    ("Bring me the coke after you take it from the desk",
     [["update_object_location", ["coke", "desk"]], ["get_object", ["coke", "desk"]],
      ["save_position", ["current_loc"]], ["deliver_in_position", ["coke", "current_loc"]]]),
])
def test_the_rewordings_an_operator_tried(interpreter: Interpreter, text: str,
                                          expected: list[list[object]]) -> None:
    result = interpreter.interpret(text)
    assert result.ok, result.reason
    assert result.tasks.compact() == expected
    assert result.reworded and 0 < result.confidence <= 1


def test_a_reworded_reading_says_how_sure_it_is(interpreter: Interpreter) -> None:
    result = interpreter.interpret("In the kitchen, find Anna and tell her the time")
    assert isinstance(result, InterpretationResult)
    assert result.paraphrase.lower().startswith("i am not sure i understood. did you mean: find anna in the kitchen")
    assert not result.sure
    data = result.to_dict()
    assert data["confidence"] < 1 and data["reworded"] and "fronted_place" in data["rewording"]


def test_politeness_and_fillers_change_nothing(interpreter: Interpreter) -> None:
    plain = interpreter.interpret("bring me the coke from the kitchen table")
    for said in ("Um, could you please bring me the coke from the kitchen table?",
                 "okay so, I'd like you to bring me the coke from the kitchen table, thanks"):
        result = interpreter.interpret(said)
        assert result.ok and result.tasks == plain.tasks
        assert result.sure, result.to_dict()  # nothing but noise was taken out


def test_a_negation_is_refused_not_dropped(interpreter: Interpreter) -> None:
    result = interpreter.interpret("don't go to the kitchen")
    assert not result.ok
    assert "not what it says not to do" in result.reason


def test_generated_commands_stay_exact_and_sure(interpreter: Interpreter, leipzig: object) -> None:
    unsure = total = 0
    for grammar in ("thesis", "2016-cat1", "2016-cat2", "2016-cat3", GPSR2024):
        for command in generate(grammar, leipzig, 150, seed=31):
            result = interpreter.interpret(command.text)
            assert result.ok and result.tasks.compact() == command.tasks.compact(), command.text
            total += 1
            unsure += not result.sure
    assert unsure <= 0.05 * total


# -------------------------------------------------------------------- the rewriter itself

def test_a_rule_never_sees_an_arena_name(interpreter: Interpreter) -> None:
    tokens = interpreter.tokenize("grab the coca cola off the kitchen table for me")
    anonymous, nouns = interpreter.rewriter.anonymise(tokens)
    assert "coca" not in anonymous and "kitchen" not in anonymous
    assert [n.word for n in nouns] == ["coke", "kitchen_table"]


def test_a_rewriting_that_loses_a_name_is_not_read(interpreter: Interpreter) -> None:
    tokens = interpreter.tokenize("take the coke from the desk")
    _, nouns = interpreter.rewriter.anonymise(tokens)
    assert restore("take Q0O from Q1L", nouns) == "take coke from desk"
    assert restore("take Q0O", nouns) is None  # the desk lost
    assert LOST


NAMES = st.sampled_from(["coke", "kitchen table", "Anna", "desk", "bar", "chips", "living room"])


@settings(max_examples=60, deadline=None)
@given(st.lists(st.one_of(NAMES, st.sampled_from(["please", "the", "and", "then", "it", ",", "who's",
                                                  "grab", "from", "to", "um", "that", "is", "on"])),
                min_size=1, max_size=14))
def test_rewording_keeps_every_name_or_gives_up(words: list[str]) -> None:
    interpreter = reader("leipzig_2016")
    tokens = interpreter.tokenize(" ".join(words))
    rewording, nouns = interpreter.rewriter.reword(tokens, interpreter.tokenize)
    if rewording.refusal or not rewording.changed:
        return
    restored = restore(rewording.text, nouns)
    if restored is None:
        return
    said = {t.word for t in tokens if t.tag == "noun"}
    again = {t.word for t in interpreter.tokenize(restored) if t.tag == "noun"}
    assert said - {"man"} <= again


def test_a_rules_file_with_an_unknown_macro_is_an_error(tmp_path: Path) -> None:
    path = tmp_path / "rules.yaml"
    path.write_text('rules:\n  - {name: bad, style: noise, match: "{nowhere}", to: ""}\n', encoding="utf-8")
    with pytest.raises(ValueError, match="unknown macro"):
        Rewriter(Lexicon.load(), path)


def test_the_needs_shortcut_changes_no_rewriting() -> None:
    """A rule is skipped when the words its pattern needs are not in the command (read from
    the pattern); every set's rewritings must be the same with every rule tried."""
    interpreter = Interpreter(load_arena("leipzig_2016"))
    shortcut = interpreter.rewriter
    every = Rewriter(Lexicon.load())
    for rules in (every.word_rules, every.structure_rules):
        for rule in rules:
            object.__setattr__(rule, "needs", ())
            rule.__dict__.pop("_needed", None)
    every._index_rules()
    texts = [rw.text for name in ("dev_leipzig.yaml", "final_leipzig.yaml") for rw in rewordings(name)]
    for text in texts:
        anonymous, _ = shortcut.anonymise(interpreter.tokenize(text))
        for fast, slow in ((shortcut.word_rules, every.word_rules),
                           (shortcut.structure_rules, every.structure_rules)):
            assert shortcut._rewrite(anonymous, fast) == every._rewrite(anonymous, slow), text


def test_a_slip_is_taken_for_the_same_word_in_every_process(interpreter: Interpreter) -> None:
    """"form" is one edit from "from" and from "for": the swap wins, whatever order the
    lexicon's word sets iterate in (it once depended on the hash seed)."""
    token = next(t for t in interpreter.tokenize("take the soup form the desk") if t.corrected)
    assert token.word == "from"
    assert interpreter.interpret("take the soup form the desk and bring it to the desk").sure
