"""The task list contract: thesis s-expressions and JSON, both ways."""

from __future__ import annotations

import json

import pytest

from interpretation.tasks import Task, TaskFormatError, TaskList

EXAMPLE = TaskList.of([("update_object_location", ["coke", "kitchen_table"]),
                       ("get_object", ["coke", "kitchen_table"])])


def test_sexpr_form_is_the_thesis_form() -> None:
    assert EXAMPLE[1].to_sexpr() == (
        "(task (plan user_speech) (action_type get_object) (params coke kitchen_table) (step 2))"
    )


def test_json_form_is_the_contract() -> None:
    assert json.loads(EXAMPLE.to_json())[1] == {
        "plan": "user_speech", "action_type": "get_object",
        "params": ["coke", "kitchen_table"], "step": 2,
    }


def test_round_trips() -> None:
    assert TaskList.parse_sexpr(EXAMPLE.to_sexpr()) == EXAMPLE
    assert TaskList.from_json(EXAMPLE.to_json()) == EXAMPLE
    empty = TaskList.of([("save_position", [])])
    assert TaskList.parse_sexpr(empty.to_sexpr()) == empty


def test_compact_notation_of_the_seed_files() -> None:
    assert TaskList.from_compact(EXAMPLE.compact()) == EXAMPLE


@pytest.mark.parametrize("bad", ["(task (action_type a)", "(nottask)", "(task (step x))",
                                 "(task (action_type a b))"])
def test_bad_sexpr_is_a_format_error(bad: str) -> None:
    with pytest.raises(TaskFormatError):
        TaskList.parse_sexpr(bad)


@pytest.mark.parametrize("bad", ["{", "{}", "[1]", '[{"action_type": "a", "step": 0}]',
                                 '[{"action_type": "a", "params": [1]}]'])
def test_bad_json_is_a_format_error(bad: str) -> None:
    with pytest.raises(TaskFormatError):
        TaskList.from_json(bad)


def test_task_defaults() -> None:
    assert Task("save_position", ("current_loc",)).to_dict()["plan"] == "user_speech"
