"""Questions and requests (Open Challenge): the request templates, their errors, and that no
command of the thesis is mistaken for a request."""

from __future__ import annotations

from pathlib import Path

import pytest
import yaml

from interpretation.requests import (
    Request,
    RequestError,
    RequestInterpreter,
    load_request_templates,
)
from world_model.arena import Arena, load_arena

HERE = Path(__file__).parent


@pytest.fixture(scope="module")
def requests() -> RequestInterpreter:
    return RequestInterpreter(load_arena("leipzig_2016"))


@pytest.mark.parametrize("text, kind, params", [
    ("Robot, where is the coke?", "where_is", ("coke",)),
    ("where is anna", "where_is", ("anna",)),
    ("what is on the kitchen table", "what_is_at", ("kitchen_table",)),
    ("what is in the kitchen?", "what_is_at", ("kitchen",)),
    ("how many people do you see", "how_many_people", ()),
    ("how many people are there in the kitchen", "how_many_people", ("kitchen",)),
    ("describe what you see", "describe_what_you_see", ()),
    ("what do you know about anna", "about_person", ("anna",)),
    ("who has the coke", "who_has", ("coke",)),
    ("is the coke with anna?", "verify_holder", ("coke", "anna")),
    ("verify that anna has the coke", "verify_holder", ("coke", "anna")),
    ("does anna have the coke", "verify_holder", ("coke", "anna")),
    ("is the coke on the desk", "verify_location", ("coke", "desk")),
    ("what time is it", "robot_fact", ("the_time",)),
    ("what day is today", "robot_fact", ("the_date",)),
    ("what day is tomorrow", "robot_fact", ("what_day_is_tomorrow",)),
    ("what is your name", "robot_fact", ("your_name",)),
    ("what is the name of your team", "robot_fact", ("the_name_of_your_team",)),
    ("robot yes", "confirm", ("yes",)),
    ("robot no", "confirm", ("no",)),
    ("explain the plan", "explain_plan", ()),
    ("what will you do?", "explain_plan", ()),
    ("that is all", "end_session", ()),
    ("Who are the inventors of the C programming language?", "arena_question", ("0",)),
])
def test_requests_are_understood(requests, text, kind, params):
    got = requests.interpret(text)
    assert isinstance(got, Request), got
    assert (got.kind, got.params) == (kind, params)


@pytest.mark.parametrize("text, says", [
    ("where is the sushi", "I know no object or person called 'sushi'."),
    ("who is the president", "I know no person called 'president'."),
    ("is the coke with the kitchen", "'kitchen' is a room, not a person."),
])
def test_unknown_names_are_request_errors(requests, text, says):
    got = requests.interpret(text)
    assert isinstance(got, RequestError)
    assert got.reason == says


@pytest.mark.parametrize("text", ["", "   ", "bring the coke to anna", "go to the kitchen", 42, None,
                                  "x" * 5000, "where", "???"])
def test_non_requests_are_none_and_never_raise(requests, text):
    assert requests.interpret(text) is None


def test_no_appendix_d_command_is_read_as_a_request(requests):
    data = yaml.safe_load((HERE / "commands_appendix_d.yaml").read_text())
    for command in data["commands"]:
        assert requests.interpret(command["text"]) is None, command["text"]


def test_requests_use_the_arenas_names():
    other: Arena = load_arena(HERE / "arena_lakeside.yaml")
    reader = RequestInterpreter(other)
    known = next(iter(other.objects))
    got = reader.interpret(f"where is the {other.display(known)}")
    assert isinstance(got, Request) and got.params == (known,)


def test_every_template_loads_and_declares_its_slots():
    templates = load_request_templates()
    assert len({t.name for t in templates}) == len(templates)


def test_the_robot_is_called_by_its_arenas_name() -> None:
    from interpretation.requests import RequestInterpreter
    from world_model.arena import load_arena

    harbour = RequestInterpreter(load_arena("harbour_flat"))
    asked = harbour.interpret("Skipper, where is the cider?")
    assert asked is not None and getattr(asked, "kind", "") == "where_is"
    # another arena's robot name is no filler here
    assert harbour.interpret("justina, where is the cider?") is None


def test_the_table_asks_which_and_a_single_one_is_taken() -> None:
    from interpretation.requests import RequestError, RequestInterpreter
    from world_model.arena import load_arena

    leipzig = RequestInterpreter(load_arena("leipzig_2016"))
    which = leipzig.interpret("what is on the table")
    assert isinstance(which, RequestError)
    assert which.reason == "Which table do you mean: the dining table, the kitchen table or the living table?"
    # one placement of its kind: that one is meant
    names = load_arena("leipzig_2016").locations
    ends = {}
    for n in names:
        ends.setdefault(n.split("_")[-1], []).append(n)
    single = next(w for w, ns in sorted(ends.items()) if len(ns) == 1 and "_" in ns[0])
    asked = leipzig.interpret(f"what is on the {single}")
    assert asked is not None and getattr(asked, "params", ()) == (ends[single][0],)
