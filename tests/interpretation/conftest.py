"""Shared fixtures: interpreters built once per arena (building compiles the matcher)."""

from __future__ import annotations

from pathlib import Path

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
