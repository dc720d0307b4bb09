"""The action catalogue: one record per action_type, the docs and templates kept equal to it,
bad records named by their file, and no module but the loader naming an action type."""

from __future__ import annotations

import re
from collections.abc import Sequence
from pathlib import Path

import pytest
import yaml

from gpsr_smach.dialogue.open_challenge import explain_plan
from interpretation.actions import (
    ACTIONS_DIR,
    SHARED_ROLES,
    CatalogueError,
    Role,
    action_for,
    default_catalogue,
    load_catalogue,
)
from interpretation.actions.doc import DOC_PATH, with_table
from interpretation.interpreter import Interpreter
from interpretation.paraphrase import paraphrase
from interpretation.tasks import TaskList
from interpretation.templates import TEMPLATES_PATH, TemplateError, TemplateSet
from interpretation.vocabulary import DATA_DIR
from world_model import yamlfile
from world_model.arena import load_arena

ROOT = Path(__file__).resolve().parents[2]
#: Where Python modules live (tests excluded); the catalogue's own folder may name action types.
PACKAGES = ("smach_compat", "gpsr_smach", "states", "interpretation", "world_model", "sim_bridge", "scripts")


def test_every_record_loads_and_is_named_by_its_file() -> None:
    catalogue = load_catalogue()
    assert sorted(p.stem for p in ACTIONS_DIR.glob("*.yaml")) == sorted(catalogue.names)
    for record in catalogue:
        assert record.source.name == f"{record.name}.yaml"
        assert record.forms and record.variants
        assert record.origin in ("thesis", "new")


def test_action_types_page_is_generated_from_the_records() -> None:
    page = DOC_PATH.read_text(encoding="utf-8")
    assert with_table(page) == page, "run: python -m interpretation.actions"
    named = {line.split("`")[1] for line in page.splitlines() if line.startswith("| `")}
    assert named == set(default_catalogue().names)


def test_templates_and_ground_truth_name_only_catalogued_action_types() -> None:
    names = set(default_catalogue().names)
    assert TemplateSet.load().unknown_action_types(names) == []
    truth = yaml.safe_load((DATA_DIR / "ground_truth.yaml").read_text(encoding="utf-8"))
    produced = {task[0] for cases in truth["task_rules"].values() for case in cases for task in case["tasks"]}
    produced |= {task[0] for tasks in truth["first"].values() for task in tasks}
    assert produced <= names, produced - names
    # and every record is produced by some template (none is dead weight)
    templates = TemplateSet.load()
    templated = {a for t in templates.templates for a, _ in t.conceptual_dependency}
    templated |= {a for tasks in templates.first.values() for a, _ in tasks}
    assert templated == names


def test_an_interpreter_refuses_templates_naming_an_unknown_action_type(tmp_path: Path) -> None:
    data = yamlfile.safe_load(TEMPLATES_PATH.read_text(encoding="utf-8"))
    data["templates"][0]["conceptual_dependency"] = [["teleport", ["-Place-"]]]
    path = tmp_path / "templates.yaml"
    path.write_text(yaml.safe_dump(data), encoding="utf-8")
    with pytest.raises(TemplateError, match="teleport"):
        Interpreter(load_arena("leipzig_2016"), templates=path)


def test_roles_name_one_action_type_each() -> None:
    catalogue = default_catalogue()
    for role in Role:
        found = [r.name for r in catalogue if role in r.roles]
        if role in SHARED_ROLES:
            assert found, role
            continue
        assert len(found) == 1, (role, found)
        assert action_for(role) == found[0]


GOOD = """
name: {name}
forms:
  - {{params: "[place]", meaning: go there}}
decomposition:
  - when: {{count: 1}}
    subtasks:
      - [go_to_place, $1]
"""


@pytest.mark.parametrize(("body", "complaint"), [
    ("name: other\n" + GOOD.split("\n", 2)[2], "must be called other.yaml"),
    (GOOD + "colour: blue\n", "unknown keys ['colour']"),
    (GOOD.replace("{{count: 1}}", "{{count: one}}"), "`count` must be a number"),
    (GOOD.replace("{{count: 1}}", "{{size: 1}}"), "unknown keys ['size']"),
    (GOOD + "roles: [fly]\n", "unknown role 'fly'"),
    (GOOD + "confirm:\n  - 'go to the {{1:shouted}}'\n", "unknown style 'shouted'"),
    (GOOD + "explain:\n  - {{when: {{next: get_object}}, say: 'x {{next.1}}'}}\n", "only confirm phrases"),
    (GOOD + "confirm:\n  - 'go to the {{next.1}}'\n", "names the next task"),
    (GOOD.replace("    subtasks:", "    done_if: {{holding: $1}}\n    subtasks:"), "with a `message`"),
    (GOOD.replace("    subtasks:", "    requires: {{flying: true}}\n    subtasks:"), "`requires` is a mapping"),
    (GOOD.replace("    subtasks:", "    requires: {{skill: [count]}}\n    subtasks:"), "`requires.skill` is the name"),
    (GOOD.replace("{{count: 1}}", "{{count: 1, next: get_object}}"), "cannot name the next task"),
    (GOOD.split("decomposition:")[0], "`decomposition` must be a non-empty list"),
    (GOOD + "evaluation: {{release: throw}}\n", "`release` is one of"),
    ("name: [broken\n", "broken.yaml"),
])
def test_a_bad_record_is_named_by_its_file(tmp_path: Path, body: str, complaint: str) -> None:
    path = tmp_path / "broken.yaml"
    path.write_text(body.format(name="broken"), encoding="utf-8")
    with pytest.raises(CatalogueError) as err:
        load_catalogue(tmp_path)
    assert str(path) in str(err.value)
    assert complaint in str(err.value)


def test_an_empty_folder_is_an_error(tmp_path: Path) -> None:
    with pytest.raises(CatalogueError, match="no action type records"):
        load_catalogue(tmp_path)


#: The packages where a skill is named by its string (its leaf state, its server, the registry):
#: an action type spelled like a skill (follow_person, guide_person) is a skill's name there.
SKILL_SIDES = ("states", "sim_bridge", "world_model")


def test_no_module_but_the_catalogue_spells_an_action_type() -> None:
    from world_model.skills import SKILLS
    names = default_catalogue().names

    def pattern(words: Sequence[str]) -> re.Pattern[str]:
        return re.compile(rf"""["']({"|".join(re.escape(n) for n in words)})["']""")
    everywhere, off_skill_sides = pattern([n for n in names if n not in SKILLS]), pattern(names)
    found = []
    for package in PACKAGES:
        quoted = everywhere if package in SKILL_SIDES else off_skill_sides
        for path in sorted((ROOT / package).rglob("*.py")):
            if ACTIONS_DIR in path.resolve().parents:
                continue
            for n, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
                if quoted.search(line):
                    found.append(f"{path.relative_to(ROOT)}:{n}: {line.strip()}")
    assert not found, "\n".join(found)


# ---------------------------------------------------------------------------- the phrases


@pytest.fixture(scope="module")
def interpreter() -> Interpreter:
    return Interpreter(load_arena("leipzig_2016"))


@pytest.mark.parametrize(("command", "said"), [
    ("get the coke from the kitchen table and deliver it to anna in the kitchen",
     "get the coke from the kitchen table and hand it to anna in the kitchen"),
    ("go to the kitchen and look for the coke", "find the coke in the kitchen"),
    ("bring me the coke", "get the coke and bring it to you"),
    ("find a person in the kitchen and answer a question", "find a person in the kitchen and answer a question"),
    ("go to the bedroom, find a person and tell your name",
     "find a person in the bedroom and tell my name"),
    ("take the coke from the kitchen table and put it on the desk",
     "get the coke from the kitchen table and put it on the desk"),
])
def test_confirmations_come_from_the_records(interpreter: Interpreter, command: str, said: str) -> None:
    result = interpreter.interpret(command)
    assert result.ok, result
    assert result.paraphrase == f"You want me to {said}. Is that right?"


@pytest.mark.parametrize(("tasks", "said"), [
    ([("count_objects", ["drinks", "bookcase"])], "count the drinks on the bookcase"),
    ([("find_person_in_room", ["man", "office", "lying"])], "find a lying person in the office"),
    ([("find_person_in_room", ["man", "kitchen", "red", "jacket"])],
     "find a person wearing a red jacket in the kitchen"),
    ([("find_person_in_room", ["man", "kitchen", "waving"]), ("guide_person", ["man", "bedroom"])],
     "find a person waving in the kitchen and guide them to the bedroom"),
    ([("guide_person", ["anna", "bedroom"])], "guide Anna to the bedroom"),
    ([("find_person_in_room", ["anna", "kitchen"]), ("greet_person", ["anna"])],
     "find anna in the kitchen and greet Anna"),
    ([("meet_person", ["anna", "kitchen"])], "meet Anna in the kitchen"),
    ([("find_person_in_room", ["man", "bar", "sitting"]), ("follow_person", ["man", "kitchen"])],
     "find a sitting person at the bar and follow them to the kitchen"),
    ([("count_people", ["kitchen", "red", "t_shirt"])], "count the people wearing red t shirts in the kitchen"),
    ([("count_people", ["kitchen", "sitting"])], "count the sitting people in the kitchen"),
    ([("tell_person_info", ["name", "desk"])], "tell you the name of the person at the desk"),
    ([("tell_person_info", ["gesture", "desk", "bar"])],
     "tell the gesture of the person at the desk to the person at the bar"),
    ([("tell_extreme_object", ["heaviest", "bookcase", "drinks"])],
     "tell you which is the heaviest of the drinks on the bookcase"),
    ([("update_object_location", ["drinks", "bookcase"]), ("get_object", ["drinks", "bookcase"]),
      ("save_position", ["current_loc"]), ("deliver_in_position", ["drinks", "current_loc"])],
     "get one of the drinks from the bookcase and bring it to you"),
    ([("find_person_in_room", ["man", "kitchen", "waving"]), ("wait_for_user_instruction", ["quiz"])],
     "find a person waving in the kitchen and answer a quiz"),
])
def test_the_2024_action_types_are_confirmed(interpreter: Interpreter, tasks: list[tuple[str, list[str]]],
                                             said: str) -> None:
    vocab = interpreter.vocabulary
    assert paraphrase(TaskList.of(tasks), vocab) == f"You want me to {said}. Is that right?"


def test_pairs_and_singles_without_a_vocabulary() -> None:
    follow = TaskList.of([("update_object_location", ["man", "kitchen"]), ("get_object", ["man", "bedroom"])])
    assert paraphrase(follow) == "You want me to find a person at the kitchen and follow them to the bedroom. " \
                                 "Is that right?"
    odd = TaskList.of([("fly", ["to", "the_moon"])])
    assert paraphrase(odd) == "You want me to fly to the moon. Is that right?"


def test_plan_explanations_come_from_the_records() -> None:
    tasks = TaskList.of([("update_object_location", ["coke", "kitchen_table"]),
                         ("get_object", ["coke", "kitchen_table"]),
                         ("find_person_in_room", ["anna", "kitchen"]), ("handover_object", ["coke"])])
    assert explain_plan(tasks) == (
        "My plan has 4 steps: step 1, I will go to the kitchen table, where I expect the coke; "
        "step 2, I will find the coke on the kitchen table, align with it and grasp it; "
        "step 3, I will look for Anna in the kitchen and approach; step 4, I will hand the coke over.")
    assert explain_plan(TaskList.of([("wait_for_user_instruction", [])])) == \
        "My plan has 1 step: step 1, I will tell what I was asked."
