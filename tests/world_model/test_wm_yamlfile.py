"""The project's YAML reader: words such as on, off, yes and no stay words; true and false are
booleans (YAML 1.2), so no data file loses a preposition or an answer."""

from __future__ import annotations

from pathlib import Path

import pytest

from world_model.yamlfile import safe_load

ROOT = Path(__file__).resolve().parents[2]
DATA_FILES = sorted([*(ROOT / "interpretation" / "data").glob("*.yaml"), *(ROOT / "world_model" / "arenas").glob("*.yaml")])


def test_words_stay_words_and_booleans_stay_booleans() -> None:
    assert safe_load("[on, off, yes, no, y, n, true, False, 3, 0.5, null]") == \
        ["on", "off", "yes", "no", "y", "n", True, False, 3, 0.5, None]


def _strings_and_bools(value: object, path: str = "") -> list[tuple[str, object]]:
    if isinstance(value, dict):
        return [x for k, v in value.items() for x in _strings_and_bools(v, f"{path}.{k}")]
    if isinstance(value, list):
        return [x for i, v in enumerate(value) for x in _strings_and_bools(v, f"{path}[{i}]")]
    return [(path, value)] if isinstance(value, bool) else []


@pytest.mark.parametrize("path", DATA_FILES, ids=[p.name for p in DATA_FILES])
def test_booleans_in_data_files_are_only_under_switch_keys(path: Path) -> None:
    """A boolean inside a list of words would be a word YAML 1.1 turned into true/false."""
    bools = _strings_and_bools(safe_load(path.read_text(encoding="utf-8")))
    in_lists = [p for p, _ in bools if p.endswith("]")]
    assert not in_lists, f"{path.name}: booleans where words belong: {in_lists[:5]}"


def test_the_lexicon_keeps_on_and_off() -> None:
    from interpretation.vocabulary import Lexicon

    prepositions = Lexicon.load().prepositions
    assert {"on", "off"} <= set(prepositions) and not {"true", "false"} & set(prepositions)
