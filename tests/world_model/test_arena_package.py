"""The seams of the `world_model.arena` package: the model stands alone, the validator checks
a model however it was made, the loader reports the validator's problems with its own, and
the package still offers every name it did as one module."""

from __future__ import annotations

import ast
import dataclasses
from pathlib import Path

import pytest
import yaml
from setuptools import find_packages

import world_model.arena as arena_pkg
from world_model.arena import loader, model, validate

PACKAGE_DIR = Path(arena_pkg.__file__).resolve().parent
ROOT = PACKAGE_DIR.parents[1]


def imported_modules(path: Path) -> set[str]:
    found: set[str] = set()
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.Import):
            found.update(alias.name for alias in node.names)
        elif isinstance(node, ast.ImportFrom) and node.module:
            found.add(node.module)
    return found


@pytest.mark.parametrize(("part", "never"), [
    ("model", {"world_model.arena", "world_model.arena.loader", "world_model.arena.validate",
               "world_model.arena.convert", "yaml"}),
    ("validate", {"world_model.arena", "world_model.arena.loader", "world_model.arena.convert", "yaml"}),
    ("convert", {"world_model.arena", "world_model.arena.loader", "world_model.arena.validate"}),
    ("loader", {"world_model.arena"}),
])
def test_parts_import_only_downwards(part: str, never: set[str]) -> None:
    assert not imported_modules(PACKAGE_DIR / f"{part}.py") & never


def test_the_package_reexports_its_parts_names() -> None:
    for name in arena_pkg.__all__:
        assert hasattr(arena_pkg, name), name
    assert arena_pkg.Arena is model.Arena
    assert arena_pkg.ArenaError is validate.ArenaError
    assert arena_pkg.load_arena is loader.load_arena


def test_shipped_files_are_found_beside_the_package() -> None:
    assert loader.ARENAS_DIR == ROOT / "world_model" / "arenas"
    assert (loader.ARENAS_DIR.parent / "ARENA_FORMAT.md").is_file()
    assert loader.arena_path(loader.DEFAULT_ARENA).is_file()
    assert loader.DEFAULT_ARENA in loader.shipped_arenas()


def test_the_subpackage_is_installed_with_world_model() -> None:
    packages = find_packages(str(ROOT), include=["world_model*"])
    assert "world_model.arena" in packages


def _moved_stand_pose(arena: model.Arena, name: str, pose: model.Pose2D) -> model.Arena:
    locations = dict(arena.locations)
    locations[name] = dataclasses.replace(locations[name], stand_pose=pose)
    return dataclasses.replace(arena, locations=locations, _index={})


def test_the_validator_checks_an_arena_made_in_code() -> None:
    arena = loader.load_arena()
    assert validate.arena_problems(arena) == []
    assert validate.validate_arena(arena) is arena
    desk = arena.locations["desk"]
    inside = model.Pose2D(desk.center[0], desk.center[1], 0.0)  # within the furniture itself
    broken = _moved_stand_pose(arena, "desk", inside)
    problems = validate.arena_problems(broken)
    assert problems and all(p.startswith("location 'desk', field 'stand_pose'") for p in problems)
    with pytest.raises(validate.ArenaError) as err:
        validate.validate_arena(broken)
    assert err.value.source == arena.source and err.value.problems == problems


def test_the_loader_validates_only_what_it_could_build() -> None:
    text = loader.arena_path(loader.DEFAULT_ARENA).read_text(encoding="utf-8")
    good = loader.parse_arena(text, "good.yaml")
    assert good.resolve("kitchen table") == "kitchen_table"
    # a person standing on the robot's waiting pose (the validator's problem) ...
    waiting = good.waiting_pose
    person = next(iter(good.people))
    data = yaml.safe_load(text)
    data["people"][person]["pose"] = [waiting.x, waiting.y]
    data["people"][person]["room"] = good.room_at(waiting.point)
    with pytest.raises(validate.ArenaError) as err:
        loader.parse_arena(yaml.safe_dump(data), "bad.yaml")
    assert any(p.startswith(f"person '{person}', field 'pose': blocks the robot's waiting pose")
               for p in err.value.problems)
    assert err.value.source == "bad.yaml"
    # ... is not looked for while a field cannot even be read (the loader's problem)
    data["locations"]["desk"]["height"] = "tall"
    with pytest.raises(validate.ArenaError) as err:
        loader.parse_arena(yaml.safe_dump(data), "bad.yaml")
    assert err.value.problems == ["location 'desk', field 'height': must be a number, not text ('tall')"]
