"""Generated commands (2015 thesis grammar, its SRGS form, 2016 Category I), two arenas:
every one must give exactly the ground truth its derivation gives."""

from __future__ import annotations

import pytest

from interpretation.generate import generate
from interpretation.interpreter import Interpreter
from world_model.arena import Arena, load_arena

from .conftest import OTHER_ARENA, misread

SETS = [("thesis", 2000), ("2016-cat1", 2000), ("thesis-srgs", 300)]


@pytest.fixture(scope="module")
def lakeside() -> Arena:
    return load_arena(OTHER_ARENA)


@pytest.fixture(scope="module")
def lakeside_interpreter(lakeside: Arena) -> Interpreter:
    return Interpreter(lakeside)


def _check(interpreter: Interpreter, arena: Arena, grammar: str, count: int, seed: int) -> None:
    commands = generate(grammar, arena, count, seed)
    assert len(commands) == count
    wrong = misread(interpreter, commands)
    assert not wrong, f"{len(wrong)} of {count} wrong, e.g. {wrong[:3]}"


@pytest.mark.parametrize(("grammar", "count"), SETS)
def test_leipzig_vocabulary(interpreter: Interpreter, leipzig: Arena, grammar: str,
                            count: int) -> None:
    _check(interpreter, leipzig, grammar, count, seed=2016)


@pytest.mark.parametrize(("grammar", "count"), SETS)
def test_other_arena_vocabulary(lakeside_interpreter: Interpreter, lakeside: Arena,
                                grammar: str, count: int) -> None:
    _check(lakeside_interpreter, lakeside, grammar, count, seed=77)


def test_the_other_arena_shares_no_words_with_leipzig(leipzig: Arena, lakeside: Arena) -> None:
    for kind in ("rooms", "locations", "objects", "people"):
        assert not set(getattr(leipzig, kind)) & set(getattr(lakeside, kind)), kind


def test_vocabulary_comes_from_the_arena(interpreter: Interpreter,
                                         lakeside_interpreter: Interpreter) -> None:
    text = "take the teddy bear from the changing table and bring it to me"
    assert not interpreter.interpret(text).ok
    result = lakeside_interpreter.interpret(text)
    assert result.ok and result.tasks.compact()[0] == [
        "update_object_location", ["teddy_bear", "changing_table"]]
    # aliases mean the names they stand for
    alias = lakeside_interpreter.interpret("find maryann in the sunroom")
    assert alias.ok and alias.tasks.compact() == [["find_person_in_room", ["mary_ann", "sun_lounge"]]]
