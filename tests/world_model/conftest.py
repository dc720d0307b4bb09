"""Shared fixtures of the world model tests: the repository root, the shipped arenas, the seed data."""

from __future__ import annotations

from pathlib import Path

import pytest
import yaml

from world_model.arena import Arena, load_arena

REPO_ROOT = Path(__file__).resolve().parents[2]
SHARED = REPO_ROOT.parent / "shared"


def shared_yaml(*parts: str) -> dict:
    """A YAML file of the shared read-only material next to the checkout, or skip the test."""
    path = SHARED.joinpath(*parts)
    if not path.exists():
        pytest.skip(f"shared data file {Path(*parts)} is not next to the repository (looked in ../shared)")
    return yaml.safe_load(path.read_text(encoding="utf-8"))


@pytest.fixture(scope="session")
def leipzig() -> Arena:
    return load_arena("leipzig_2016")


@pytest.fixture(scope="session")
def harbour() -> Arena:
    return load_arena("harbour_flat")


@pytest.fixture(scope="session")
def leipzig_text() -> str:
    return (REPO_ROOT / "world_model" / "arenas" / "leipzig_2016.yaml").read_text(encoding="utf-8")


@pytest.fixture(scope="session")
def shared():
    """`shared(*parts)`: read a shared YAML file next to the repository, or skip."""
    return shared_yaml
