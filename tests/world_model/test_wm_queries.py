"""Questions: structured answers and the sentences the robot says, with provenance."""

from __future__ import annotations

import pytest

from world_model.arena import Arena, Pose2D, load_arena
from world_model.queries import (
    about_person,
    describe_age,
    describe_what_you_see,
    how_many_people,
    uncertain,
    what_is_at,
    where_is,
    who_has,
)
from world_model.world import WorldModel


@pytest.fixture
def world(leipzig: Arena) -> WorldModel:
    return WorldModel(leipzig)


def test_describe_age():
    assert describe_age(3) == "just now"
    assert describe_age(40) == "40 seconds ago"
    assert describe_age(125) == "2 minutes ago"
    assert describe_age(3700) == "an hour ago"
    assert describe_age(None) == "some time ago"


def test_where_is_seen_with_provenance(world: WorldModel):
    world.seen_at("coke", "desk", 10.0, by_skill="find_objects")
    answer = where_is(world, "coke", now=130.0)
    assert answer.known and answer.zone == "desk" and answer.room == "office" and answer.source == "seen"
    assert answer.age == 120.0 and answer.provenance.by == "find_objects"
    assert answer.sentence == "I saw the coke on the desk 2 minutes ago."


def test_where_is_unknown_and_missing(world: WorldModel):
    world.not_found_at("soup", "desk", 10.0)
    answer = where_is(world, "soup", now=70.0)
    assert not answer.known and answer.status == "missing"
    assert answer.sentence.startswith("I don't know where the soup is.")
    assert "not on the desk" in answer.sentence
    world.seen_at("soup", "bar", 80.0)
    world.not_found_at("soup", "bar", 100.0)
    assert "I last saw it on the bar" in where_is(world, "soup", now=200.0).sentence
    assert where_is(world, "unicorn").sentence == "I don't know anything called unicorn."
    assert "I don't know where Taylor is" in where_is(world, "taylor").sentence


def test_where_is_prior_told_held_given(world: WorldModel):
    assert where_is(world, "coke").sentence == "The coke is usually on the kitchen table, but I have not checked yet."
    world.told_by_operator("beer", "bar", 5.0)
    assert where_is(world, "beer", now=5.0).sentence.startswith("The operator told me just now that the beer is on the bar")
    world.taken("tea", 6.0)
    assert where_is(world, "tea", now=7.0).sentence == "I am holding the tea; I took it just now."
    world.handed_to("tea", "anna", 8.0)
    answer = where_is(world, "tea", now=68.0)
    assert answer.holder == "anna" and answer.sentence == "I gave the tea to Anna 60 seconds ago."
    world.person_seen("anna", Pose2D(5.1, 4.95), 9.0)
    assert where_is(world, "Anna", now=9.0).sentence == "I saw Anna in the kitchen just now."


def test_what_is_at(world: WorldModel):
    world.seen_at("coke", "desk", 1.0)
    answer = what_is_at(world, "desk")
    assert answer.place == "desk" and set(answer.objects) == {"chips", "pretzels", "soup", "coke"}
    assert answer.confirmed == ("coke",)
    assert answer.sentence.startswith("On the desk I believe there are")
    world.person_seen("anna", Pose2D(5.1, 4.95), 2.0)
    kitchen = what_is_at(world, "kitchen")
    assert "anna" in kitchen.people and "beer" in kitchen.objects
    world.not_found_at("sponge", "bedside", 3.0)
    assert "sponge" not in what_is_at(world, "bedside").objects
    assert what_is_at(world, "cabinet").sentence == "As far as I know there is nothing on the cabinet."
    assert what_is_at(world, "garage").sentence == "I know no place called garage."


def test_how_many_people(world: WorldModel):
    assert how_many_people(world).count == 0
    assert how_many_people(world, "kitchen").sentence == "I have not seen anybody in the kitchen."
    world.person_seen("anna", Pose2D(5.1, 4.95), 1.0)
    world.person_seen("person_1", Pose2D(3.5, 4.95), 1.0)
    world.person_seen("noah", Pose2D(6.0, 5.0), 2.0)
    kitchen = how_many_people(world, "kitchen")
    assert kitchen.count == 2 and set(kitchen.names) == {"anna", "person_1"}
    assert kitchen.sentence == "I saw 2 people in the kitchen."
    world.person_lost("noah", 3.0)
    assert how_many_people(world).count == 3
    assert how_many_people(world, "living room").count == 0
    assert how_many_people(world, "garage").sentence == "I know no room called garage."


def test_who_has(world: WorldModel):
    assert who_has(world, "coke").sentence == "Nobody has the coke; it is on the kitchen table."
    world.taken("coke", 1.0)
    answer = who_has(world, "coke")
    assert answer.holder == "robot" and answer.sentence == "I have the coke."
    world.handed_to("coke", "alfred", 2.0)
    answer = who_has(world, "coke", now=2.0)
    assert answer.holder == "alfred" and answer.sentence == "Alfred has the coke; I gave it to him just now."
    world.not_found_at("soup", "desk", 3.0)
    assert who_has(world, "soup").holder is None
    assert who_has(world, "kitchen").holder is None


def test_describe_what_you_see(world: WorldModel):
    assert describe_what_you_see(world).sentence == "I have not looked at anything yet."
    world.perceived("kitchen_table", 5.0, objects=["coke", "beer"], by_skill="find_objects")
    answer = describe_what_you_see(world, now=6.0)
    assert answer.objects == ("coke", "beer")
    assert answer.sentence == "When I looked on the kitchen table just now I saw the coke and the beer."
    world.perceived("kitchen", 10.0, people=["anna", "person_2"], by_skill="find_people")
    answer = describe_what_you_see(world, now=10.0)
    assert answer.people == ("anna", "person_2") and "Anna and a person I don't know" in answer.sentence
    world.perceived("desk", 20.0)
    assert "saw nothing I know" in describe_what_you_see(world, now=20.0).sentence
    world.not_found_at("soup", "desk", 20.0, by_skill="find_objects")
    assert "I did not see the soup" in describe_what_you_see(world, now=20.0).sentence


def test_about_person(world: WorldModel):
    world.person_seen("anna", Pose2D(5.1, 4.95), 1.0, attributes={"gesture": "waving"})
    world.taken("coke", 2.0)
    world.handed_to("coke", "anna", 3.0)
    answer = about_person(world, "anna", now=3.0)
    assert answer.known and answer.gender == "female" and answer.room == "kitchen" and answer.has == ("coke",)
    assert "Anna is a woman." in answer.sentence and "She has the coke." in answer.sentence
    assert "waving" in answer.sentence
    assert about_person(world, "coke").sentence == "I know nobody called coke."


def test_uncertain(world: WorldModel):
    world.seen_at("coke", "desk", 0.0)
    world.seen_at("soup", "desk", 0.0)
    world.not_found_at("soup", "desk", 500.0)
    world.seen_at("beer", "bar", 490.0)
    world.told_by_operator("beer", "sink", 495.0)
    world.person_seen("anna", Pose2D(5.1, 4.95), 495.0)
    world.person_lost("anna", 499.0)
    answer = uncertain(world, now=500.0, max_age=300.0)
    reasons = {b.name: b.reason for b in answer.beliefs}
    assert reasons["coke"].startswith("evidence is old")
    assert reasons["soup"].startswith("contradicted") and reasons["beer"].startswith("contradicted")
    assert reasons["anna"] == "lost sight of"
    assert "chips" not in reasons and "chips" in {b.name for b in uncertain(world, include_priors=True).beliefs}
    assert answer.sentence.startswith("I am unsure about")


def test_queries_work_on_the_other_arena():
    harbour = load_arena("harbour_flat")
    world = WorldModel(harbour)
    world.seen_at("compass", "sofa", 10.0)
    assert where_is(world, "compass", now=10.0).sentence == "I saw the compass on the sofa just now."
    assert "lemonade" in what_is_at(world, "galley").objects
    world.person_seen("marta", Pose2D(3.0, 3.9), 11.0)
    assert how_many_people(world, "galley").count == 1
