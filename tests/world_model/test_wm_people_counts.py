"""What the robot learns about people and counts: attributes with their own evidence (from
the front or behind), a stranger told their name becoming that person, counts from several
viewpoints merged without counting a thing twice, and the questions about all of it."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from world_model.arena import Arena, Pose2D
from world_model.beliefs import (
    COUNT,
    SEEN,
    TOLD,
    BeliefEvent,
    Counted,
    Counting,
    item_from_dict,
    item_to_dict,
)
from world_model.journal import Journal
from world_model.queries import (
    about_person,
    count_at,
    describe_what_you_see,
    extreme_at,
    uncertain,
    where_is,
)
from world_model.world import SAME_OBJECT_M, SAME_PERSON_M, WorldModel, WorldModelError

KITCHEN_SPOT = Pose2D(5.1, 4.95)
ROBOT_HERE = Pose2D(4.0, 4.0, 0.0)


@pytest.fixture
def world(leipzig: Arena) -> WorldModel:
    model = WorldModel(leipzig)
    model.set_robot_pose(ROBOT_HERE, 0.0)
    return model


# --------------------------------------------------------------------------- attributes


def test_each_attribute_judged_has_its_own_evidence(world: WorldModel) -> None:
    world.person_seen("person_1", KITCHEN_SPOT, 10.0, attributes={"posture": "sitting", "gesture": "raising left arm",
                                                                  "colour": "red", "garment": "jacket"},
                      from_front=True)
    item = world.person_seen("person_1", KITCHEN_SPOT, 20.0, by_skill="describe_person",
                             attributes={"posture": "standing", "colour": ""}, from_front=True)
    assert item.attributes["posture"] == "standing" and item.attributes["gesture"] == "raising_left_arm"
    assert item.attributes["colour"] == "red"  # "" is not judged: the belief stays
    posture, colour = item.evidence["posture"], item.evidence["colour"]
    assert (posture.provenance.source, posture.provenance.time, posture.provenance.by) == (SEEN, 20.0, "describe_person")
    assert posture.provenance.robot_pose == ROBOT_HERE and posture.from_front is True
    assert (colour.provenance.time, colour.provenance.by) == (10.0, "find_people")


def test_clothes_judged_from_behind_do_not_replace_clothes_seen_from_the_front(world: WorldModel) -> None:
    world.person_seen("person_1", KITCHEN_SPOT, 10.0, attributes={"colour": "red", "garment": "jacket"},
                      from_front=True)
    item = world.person_seen("person_1", KITCHEN_SPOT, 20.0, attributes={"colour": "red", "garment": "shirt"},
                             from_front=False)
    assert item.attributes["garment"] == "jacket" and item.evidence["garment"].provenance.time == 10.0
    # the same colour seen again from behind is still the colour seen from the front
    assert item.evidence["colour"].provenance.time == 20.0 and item.evidence["colour"].from_front is True
    # from behind only, the judgement is believed, flagged as from behind
    other = world.person_seen("person_2", KITCHEN_SPOT, 21.0, attributes={"garment": "coat"}, from_front=False)
    assert other.attributes["garment"] == "coat" and other.evidence["garment"].from_front is False
    # a later look from the front corrects it
    other = world.person_seen("person_2", KITCHEN_SPOT, 22.0, attributes={"garment": "blouse"}, from_front=True)
    assert other.attributes["garment"] == "blouse" and other.evidence["garment"].from_front is True


def test_attribute_evidence_survives_the_journal(world: WorldModel, tmp_path: Path) -> None:
    world.person_seen("anna", KITCHEN_SPOT, 5.0, attributes={"garment": "t_shirt", "colour": "blue"}, from_front=False)
    world.counted("bookcase", Counting.objects("drinks"), [Counted("coke", 1.0, 2.0)], 6.0)
    item = world.item("anna")
    assert item is not None and item_from_dict(json.loads(json.dumps(item_to_dict(item)))) == item
    # an item journaled before attributes had evidence reads back without any
    old = item_to_dict(item)
    del old["evidence"], old["members"]
    assert item_from_dict(old).evidence == {} and item_from_dict(old).members == ()
    with Journal(tmp_path / "wm.sqlite", world.arena.name) as journal:
        journal.attach(world)
        world.person_seen("anna", KITCHEN_SPOT, 7.0, attributes={"posture": "lying"}, from_front=True)
        world.counted("bookcase", Counting.objects("drinks"), [Counted("beer", 3.0, 2.0)], 8.0)
        restored = WorldModel(world.arena)
        assert journal.restore_into(restored)
    assert restored.item("anna") == world.item("anna")
    drinks = restored.count("bookcase", Counting.objects("drinks"))
    assert drinks is not None and drinks == world.count("bookcase", Counting.objects("drinks")) and drinks.num == 2


# --------------------------------------------------------------------------- the name learnt


def test_a_stranger_told_their_name_becomes_that_person(world: WorldModel) -> None:
    world.person_seen("person_1", KITCHEN_SPOT, 10.0, attributes={"posture": "sitting", "colour": "red",
                                                                  "garment": "jacket"}, from_front=True)
    world.taken("coke", 11.0)
    world.handed_to("coke", "person_1", 12.0)
    world.counted("kitchen", Counting.people(), [Counted("", 5.1, 4.95), Counted("", 2.0, 5.0)], 13.0,
                  by_skill="count_people")
    world.perceived("kitchen", 14.0, people=["person_1"], by_skill="find_people")
    events: list[BeliefEvent] = []
    world.subscribe(events.append)
    anna = world.person_named("person_1", "Anna", 15.0)
    assert world.item("person_1") is None and anna.name == "anna"
    assert anna.status == "seen" and anna.room == "kitchen" and anna.attributes["gender"] == "female"
    assert anna.attributes["posture"] == "sitting" and anna.evidence["garment"].provenance.time == 10.0
    name = anna.evidence["name"].provenance
    assert (name.source, name.time, name.by, name.note) == (TOLD, 15.0, "learn_person", "seen as person_1")
    assert "identified" not in anna.attributes and anna.attributes["name"] == "anna"
    # what referred to the track refers to the name
    coke = world.item("coke")
    assert coke is not None and coke.possession is not None and coke.possession.holder == "anna"
    last = world.last_perception
    assert last is not None and last.people == ("anna",)
    assert [e.item for e in events][:2] == ["anna", "person_1"] and events[1].after is None
    assert where_is(world, "anna", now=30.0).sentence == "I saw Anna in the kitchen 16 seconds ago."


def test_a_name_the_arena_does_not_know_is_learnt_too(world: WorldModel) -> None:
    world.person_seen("person_3", KITCHEN_SPOT, 10.0)
    world.person_named("person_3", "jack", 11.0)
    assert where_is(world, "Jack", now=11.0).sentence == "I saw Jack in the kitchen just now."
    assert about_person(world, "jack", now=11.0).sentence.startswith("I saw Jack")


def test_naming_refuses_what_makes_no_sense(world: WorldModel) -> None:
    world.person_seen("anna", KITCHEN_SPOT, 10.0)
    with pytest.raises(WorldModelError):
        world.person_named("anna", "noah", 11.0)  # anna is known by face: not a stranger
    with pytest.raises(WorldModelError):
        world.person_named("person_9", "noah", 11.0)  # nobody seen as that
    with pytest.raises(WorldModelError):
        world.person_named("person_1", "desk", 11.0)
    assert world.now == 10.0  # refused updates leave the clock
    # without a track the name alone is believed, as told
    noah = world.person_named("", "noah", 12.0)
    assert noah.evidence["name"].provenance.source == TOLD


# --------------------------------------------------------------------------- counting


def test_counts_from_several_viewpoints_count_each_thing_once(world: WorldModel) -> None:
    drinks = Counting.objects("drink")  # the category's singular names it too
    first = world.counted("bookcase", drinks, [Counted("coke", 1.0, 1.0), Counted("", 2.0, 1.0)], 10.0,
                          robot_pose=Pose2D(0.0, 0.0))
    assert first.type == COUNT and first.num == 2 and first.zone == "bookcase" and first.room == "kitchen"
    # the second look sees the coke and the unnamed one again (moved a little in the image),
    # and one more: an unnamed thing farther than the radius from the others
    second = world.counted("bookcase", drinks, [Counted("coke", 1.1, 1.0), Counted("", 2.0 + SAME_OBJECT_M * 0.9, 1.0),
                                                Counted("", 2.0 + SAME_OBJECT_M * 3, 1.0)], 20.0,
                           robot_pose=Pose2D(1.0, 0.0))
    assert second.num == 3 and second.attributes["views"] == "2"
    assert second.provenance.time == 20.0 and second.provenance.robot_pose == Pose2D(1.0, 0.0)
    # two things of different names are two, however near
    third = world.counted("bookcase", drinks, [Counted("beer", 1.05, 1.0)], 30.0)
    assert third.num == 4
    assert world.count("bookcase", Counting.objects("drinks")) == third
    assert world.count("bookcase", Counting.objects()) is None  # all objects is another count
    assert world.counts("bookcase") == [third]


def test_people_counted_from_two_places_merge_within_half_a_metre(world: WorldModel) -> None:
    waving = Counting.people(gesture="waving")
    world.counted("kitchen", waving, [Counted("", 5.0, 5.0), Counted("anna", 2.0, 5.0)], 10.0, by_skill="count_people")
    merged = world.counted("kitchen", waving, [Counted("", 5.0 + SAME_PERSON_M * 0.8, 5.0), Counted("", 2.1, 5.0)], 20.0,
                           by_skill="count_people")
    assert merged.num == 2 and {m.name for m in merged.members} == {"", "anna"}
    assert world.count("kitchen", Counting.people(gesture="waving")) == merged
    assert world.count("kitchen", Counting.people()) is None


def test_a_count_of_nothing_is_a_count(world: WorldModel) -> None:
    empty = world.counted("desk", Counting.objects("food"), [], 10.0)
    assert empty.num == 0 and count_at(world, "desk", "food", now=10.0).sentence == "I counted no food on the desk just now."
    with pytest.raises(WorldModelError):
        world.counted("desk", Counting.objects("furniture"), [], 11.0)
    with pytest.raises(WorldModelError):
        world.counted("garage", Counting.objects(), [], 11.0)


def test_forgetting_drops_the_counts(world: WorldModel) -> None:
    world.counted("desk", Counting.objects(), [Counted("coke", 1.0, 1.0)], 10.0)
    world.forget(11.0)
    assert world.counts() == []


# --------------------------------------------------------------------------- questions


def test_count_answers(world: WorldModel) -> None:
    world.counted("bookcase", Counting.objects("drinks"), [Counted("coke", 1.0, 1.0), Counted("beer", 2.0, 1.0)], 10.0)
    world.counted("bookcase", Counting.objects("drinks"), [Counted("coke", 1.0, 1.0), Counted("", 3.0, 1.0)], 20.0)
    answer = count_at(world, "bookcase", "drinks", now=20.0)
    assert answer.counted and answer.count == 3 and answer.looks == 2 and answer.names == ("coke", "beer")
    assert answer.sentence == "I counted 3 drinks on the bookcase just now."
    assert count_at(world, "bookcase", "snacks").sentence == "I have not counted the snacks on the bookcase yet."
    world.counted("living_room", Counting.people(posture="sitting", colour="red", garment="jacket"),
                  [Counted("", 1.0, 8.0)], 30.0, by_skill="count_people")
    people = count_at(world, "living_room", Counting.people(posture="sitting", colour="red", garment="jacket"), now=30.0)
    assert people.sentence == "I counted 1 person sitting wearing a red jacket in the living room just now."
    assert count_at(world, "garage").sentence == "I know no place called garage."


def test_where_is_and_describe_say_what_was_judged(world: WorldModel) -> None:
    world.perceived("kitchen", 10.0, by_skill="find_people")
    world.person_seen("person_1", KITCHEN_SPOT, 10.0, attributes={"posture": "sitting", "colour": "red",
                                                                  "garment": "jacket"}, from_front=True)
    answer = describe_what_you_see(world, now=10.0)
    assert answer.people == ("person_1",)
    assert answer.sentence == "When I looked in the kitchen just now I saw a person I don't know, sitting, wearing a red jacket."
    world.person_seen("anna", Pose2D(5.5, 4.9), 10.0, attributes={"posture": "standing", "gesture": "waving"})
    sentence = describe_what_you_see(world, now=10.0).sentence
    assert sentence == ("When I looked in the kitchen just now I saw a person I don't know, sitting, wearing a red "
                        "jacket; and Anna, standing and waving.")


def test_about_a_person_says_their_clothes(world: WorldModel) -> None:
    world.person_seen("anna", KITCHEN_SPOT, 10.0, attributes={"posture": "sitting", "colour": "orange",
                                                              "garment": "t_shirt"}, from_front=True)
    answer = about_person(world, "anna", now=10.0)
    assert "She was sitting." in answer.sentence and "She was wearing an orange t-shirt." in answer.sentence
    world.person_seen("noah", Pose2D(6.0, 5.0), 10.0, attributes={"colour": "black", "garment": "coat"},
                      from_front=False)
    assert "He was wearing a black coat, as far as I could tell from behind him." in about_person(world, "noah").sentence


def test_uncertain_flags_clothes_from_behind_and_old_attributes(world: WorldModel) -> None:
    world.person_seen("noah", Pose2D(6.0, 5.0), 10.0, attributes={"colour": "black", "garment": "coat"},
                      from_front=False)
    world.person_seen("anna", KITCHEN_SPOT, 10.0, attributes={"gesture": "waving"}, from_front=True)
    world.person_seen("anna", KITCHEN_SPOT, 400.0)  # seen again later, the gesture not judged again
    answer = uncertain(world, now=420.0, max_age=300.0)
    found = {(b.name, b.attribute): b.reason for b in answer.beliefs}
    assert found[("noah", "colour")] == "colour and garment judged only from behind"
    assert found[("anna", "gesture")].startswith("gesture judged")
    assert ("noah", None) in found  # noah's whole belief is old, so his attributes' age is not said again
    assert ("noah", "garment") not in found and ("anna", None) not in found
    assert "Noah (colour and garment judged only from behind)" in answer.sentence


def test_the_extreme_object_of_those_seen_on_a_placement(world: WorldModel) -> None:
    assert extreme_at(world, "biggest", "desk").sentence == "I have not looked at the desk yet."
    arena = world.arena
    on_desk = [n for n, o in arena.objects.items() if o.start == "desk"]
    world.perceived("desk", 10.0, objects=on_desk)
    answer = extreme_at(world, "heaviest", "desk")
    heaviest = max(on_desk, key=lambda n: arena.objects[n].mass)  # no two of the same mass there
    assert answer.looked and answer.winner == heaviest and set(answer.candidates) == set(on_desk)
    assert answer.sentence == f"The heaviest object I saw on the desk is the {arena.display(heaviest)}."
    snacks = [n for n in on_desk if arena.objects[n].category == "snacks"]
    thinnest = extreme_at(world, "thinnest", "desk", category="snack")
    assert len(snacks) > 1 and set(thinnest.candidates) == set(snacks)
    assert thinnest.sentence == f"The thinnest snack I saw on the desk is the {arena.display(str(thinnest.winner))}."
    # an object taken away is not on the desk any more
    world.taken(heaviest, 11.0)
    assert extreme_at(world, "heaviest", "desk").winner != heaviest
    # looked and saw nothing of it
    world.perceived("bar", 12.0)
    assert extreme_at(world, "biggest", "bar", category="food").sentence == "I saw no food on the bar."
    assert extreme_at(world, "tallest", "desk").sentence == "I cannot tell which is the tallest."


def test_a_thing_counted_unnamed_is_the_named_one_seen_there_later(world: WorldModel) -> None:
    world.counted("desk", Counting.objects(), [Counted("", 1.0, 1.0)], 10.0)
    later = world.counted("desk", Counting.objects(), [Counted("soup", 1.0 + SAME_OBJECT_M / 2, 1.0)], 20.0)
    assert later.num == 1 and later.members[0].name == "soup" and later.members[0].time == 20.0


def test_a_new_track_is_one_no_belief_has(world: WorldModel) -> None:
    assert world.new_track() == "person_1"
    world.person_seen("person_1", KITCHEN_SPOT, 1.0)
    world.person_seen("person_2", KITCHEN_SPOT, 1.0)
    assert world.new_track() == "person_3"
