"""One wording for the robot's facts, whether asked as a question or told by a
wait_for_user_instruction task (no ROS)."""

from __future__ import annotations

import datetime as dt

import pytest

from gpsr_smach import phrases
from gpsr_smach.dialogue.open_challenge import answer
from gpsr_smach.subtasks import instruction_reply
from interpretation.requests import Request
from world_model.arena import load_arena
from world_model.reasons import Reason
from world_model.world import WorldModel

NOW = dt.datetime(2016, 7, 1, 10, 30)
FACTS = ("your_name", "the_name_of_your_team", "your_teams_name", "your_teams_country",
         "your_teams_affiliation", "the_time", "what_time_is_it", "the_date", "what_day_is_today",
         "what_day_is_tomorrow", "the_day_of_the_month", "the_day_of_the_week",
         "something_about_yourself", "a_joke")


@pytest.mark.parametrize("fact", FACTS)
def test_a_fact_asked_and_a_fact_told_are_one_sentence(fact: str) -> None:
    arena = load_arena("leipzig_2016")
    asked = answer(WorldModel(arena), Request(fact, "robot_fact", (fact,), "robot_fact"), NOW).sentence
    assert asked == instruction_reply(arena, fact, NOW) == phrases.robot_fact(arena.robot_facts, fact, NOW)


def test_the_facts_read_the_arena() -> None:
    facts = load_arena("leipzig_2016").robot_facts
    assert phrases.robot_fact(facts, "the_name_of_your_team", NOW) == "My team is called Pumas."
    assert phrases.robot_fact(facts, "the_day_of_the_month", NOW) == "Today is the 1st of July."
    assert phrases.robot_fact({}, "your_teams_country", NOW) == "I don't know which country my team is from."


def test_an_instruction_with_nothing_to_tell_is_the_ready_sentence() -> None:
    assert instruction_reply(load_arena("leipzig_2016"), "", NOW) == phrases.INSTRUCTION_READY


def test_frames_keep_their_words() -> None:
    assert phrases.report_sentence({"outcome": "succeeded", "outcomes": [
        {"step": 1, "action_type": "go_to_location", "outcome": "succeeded"}]}) == \
        "I finished the command. step 1, go to location, done."
    assert phrases.not_understood("I know no room called 'attic'.", attempts_left=True) == \
        "I know no room called 'attic'. Please repeat the command."
    assert phrases.sorry_phrase(Reason.NOT_UNDERSTOOD) == "Sorry, I did not understand."
    assert phrases.answered_then_confirm("It is 10:30.", "You want me to go.") == "It is 10:30. Now, you want me to go."
