"""A new action type as a contributor adds one: one record in a catalogue folder and one
template that produces it (the README's "Extending" example). Shared by the tests that
compile, explain and run it."""

from __future__ import annotations

import shutil
from pathlib import Path

import yaml

from interpretation.actions import ACTIONS_DIR, Catalogue, load_catalogue
from interpretation.templates import TEMPLATES_PATH
from world_model import yamlfile

NAME = "inspect_placement"

RECORD = """\
# inspect_placement: go to a placement and look at it closely (a test's new action type).
name: inspect_placement
from: new
forms:
  - params: "[placement]"
    meaning: go to the placement and align with it, to look at what is on it
decomposition:
  - when: {count: 1}
    subtasks:
      - [go_to_placement, $1]
      - [attend, $1]
confirm:
  - "inspect the {1}"
explain:
  - "go to the {1} and align with it"
announce:
  - "inspect the {1}"
staging:
  - when: {count: 1}
    put: coke
    at: $1
evaluation:
  skills: [navigate, attend]
"""

TEMPLATE = {
    "name": "inspect_placement",
    "description": "look closely at a placement",
    "params": [
        {"slot": "Action_find", "syntax": "vrb", "verbs": ["find"]},
        {"slot": "Placement", "syntax": "noun", "types": ["placement"], "says": "placement",
         "missing": "what to look at"},
    ],
    "conceptual_dependency": [["inspect_placement", ["-Placement-"]]],
}


def write_catalogue(folder: Path) -> tuple[Catalogue, Path]:
    """The shipped records plus the new one in ``folder/actions``, and a templates file with
    the new template; returns the catalogue and the templates file."""
    actions = folder / "actions"
    actions.mkdir()
    for record in ACTIONS_DIR.glob("*.yaml"):
        shutil.copy(record, actions / record.name)
    (actions / f"{NAME}.yaml").write_text(RECORD, encoding="utf-8")
    templates = yamlfile.safe_load(TEMPLATES_PATH.read_text(encoding="utf-8"))  # 'on' stays a word
    templates["templates"].append(TEMPLATE)
    path = folder / "templates.yaml"
    path.write_text(yaml.safe_dump(templates, sort_keys=False), encoding="utf-8")
    return load_catalogue(actions), path
