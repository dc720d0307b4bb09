"""The generator: seeded, with derivations, ground truth from the derivation, staging, CLI."""

from __future__ import annotations

import json
import subprocess
import sys

from interpretation.generate import generate
from interpretation.generate.grammar import parse_gpsr, parse_wildcard
from world_model.arena import Arena


def test_same_seed_same_commands(leipzig: Arena) -> None:
    a = [c.text for c in generate("2016-cat1", leipzig, 50, seed=3)]
    b = [c.text for c in generate("2016-cat1", leipzig, 50, seed=3)]
    c = [c.text for c in generate("2016-cat1", leipzig, 50, seed=4)]
    assert a == b and a != c


def test_every_2016_category_1_task_rule_is_generated(leipzig: Arena) -> None:
    seen: set[str] = set()

    def walk(node: dict) -> None:
        if "rule" in node:
            seen.add(node["rule"])
        for child in node.get("children", ()):
            walk(child)

    for cmd in generate("2016-cat1", leipzig, 400, seed=1):
        walk(cmd.derivation)
    assert {"goplace", "gobeacon", "take", "takefrom", "place", "delivme", "delivto",
            "delivat", "findp", "findpl", "answer", "speak", "triple", "doublel",
            "doubler", "single"} <= seen


def test_staging_facts(leipzig: Arena) -> None:
    for cmd in generate("thesis", leipzig, 200, seed=5):
        for obj, placement in cmd.objects.items():
            assert obj in leipzig.objects
            # a placement, or a room without any (the Leipzig bathroom): the floor
            assert placement in leipzig.placements or not any(
                loc.room == placement for loc in leipzig.placements.values())
        for person, place in cmd.people.items():
            assert person in leipzig.people or person in ("man", "man_call")
            assert place in leipzig.rooms or place in leipzig.locations


def test_same_wildcard_id_same_value() -> None:
    g = parse_gpsr("$Main = go to the {room 1} and back to the {room 1}")
    assert g.rules["Main"][0][3] == parse_wildcard("{room 1}")


def test_wildcard_forms() -> None:
    w = parse_wildcard("{room 1 meta: This room should have at least 3 people in it}")
    assert (w.kind, w.id) == ("room", "1")
    assert parse_wildcard("{kobject}").type == "known"
    assert parse_wildcard("{location beacon 2}").kind == "beacon"
    assert parse_wildcard("{category?}").obfuscated


def test_cli_writes_jsonl() -> None:
    out = subprocess.run(
        [sys.executable, "-m", "interpretation.generate", "--grammar", "thesis", "--count", "5",
         "--seed", "9"], capture_output=True, text=True, check=True)
    records = [json.loads(line) for line in out.stdout.splitlines()]
    assert len(records) == 5
    assert {"text", "derivation", "tasks", "objects", "people"} <= set(records[0])
