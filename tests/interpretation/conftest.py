"""Shared fixtures: interpreters built once per arena (building compiles the matcher)."""

from __future__ import annotations

from collections.abc import Iterable
from pathlib import Path
from typing import Any

import pytest

from interpretation.interpreter import Interpreter
from world_model.arena import Arena, load_arena

HERE = Path(__file__).parent
OTHER_ARENA = HERE / "arena_lakeside.yaml"


@pytest.fixture(scope="session")
def leipzig() -> Arena:
    return load_arena("leipzig_2016")


@pytest.fixture(scope="session")
def interpreter(leipzig: Arena) -> Interpreter:
    return Interpreter(leipzig)


def misread(interpreter: Interpreter, commands: Iterable[Any]) -> list[tuple[str, Any, Any]]:
    """The generated commands the interpreter does not read as their ground truth: (text,
    what it read or why not, the truth)."""
    wrong = []
    for cmd in commands:
        result = interpreter.interpret(cmd.text)
        got = result.tasks.compact() if result.ok else result.reason
        if got != cmd.tasks.compact():
            wrong.append((cmd.text, got, cmd.tasks.compact()))
    return wrong
