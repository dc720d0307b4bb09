"""Every name the thesis's Appendix D commands and the 2016 generator's vocabulary use resolves in
leipzig_2016 (the shared seed data is read from ../shared next to the repository)."""

from __future__ import annotations

from world_model.arena import Arena
from world_model.attributes import Gesture, parse_value

#: Params of the expected task lists that are not names of things in the arena: the person
#: placeholders of the thesis's plans ("man", "man_call"), the remembered command position, and
#: what the robot is to say (answered from robot facts and the clock, not the arena's names).
NOT_THING_PARAMS = {"man", "man_call", "current_loc"}
SPOKEN_PARAM_TASKS = {"wait_for_user_instruction"}


def test_vocabulary_needed_resolves(leipzig: Arena, shared):
    commands = shared("data", "seed", "commands_appendix_d.yaml")
    needed = commands["vocabulary_needed"]
    expected_kind = {"rooms": {"room"}, "placements": {"placement"}, "objects": {"object"}, "names": {"person"}}
    for group, words in needed.items():
        for word in words:
            assert leipzig.kind_of(word) in expected_kind[group], f"{group}: {word!r} -> {leipzig.kind_of(word)}"


def test_expected_task_params_resolve(leipzig: Arena, shared):
    commands = shared("data", "seed", "commands_appendix_d.yaml")["commands"]
    checked = 0
    for command in commands:
        for action, params in command["expected"]:
            if action in SPOKEN_PARAM_TASKS:
                continue
            for param in params:
                if param in NOT_THING_PARAMS:
                    continue
                # the params are already canonical: they must be names, not only aliases
                assert leipzig.resolve(param) == param, f"{command['text']!r}: {param!r}"
                checked += 1
    assert checked > 20


def test_every_command_object_and_place_in_one_arena(leipzig: Arena, shared):
    """The place params of get_object / find_person_in_room are places; first params objects or people."""
    commands = shared("data", "seed", "commands_appendix_d.yaml")["commands"]
    for command in commands:
        for action, params in command["expected"]:
            if action == "find_person_in_room":
                assert leipzig.kind_of(params[-1]) == "room", command["text"]
                if len(params) == 2:
                    assert leipzig.kind_of(params[0]) == "person"
                    assert leipzig.room_of(params[0]) == params[1], "the named person is in that room"
            if action in ("get_object", "update_object_location") and params[0] not in NOT_THING_PARAMS:
                assert leipzig.kind_of(params[0]) == "object", command["text"]
                assert leipzig.kind_of(params[1]) in ("room", "placement"), command["text"]


def test_2016_vocabulary_resolves(leipzig: Arena, shared):
    vocab = shared("data", "gpsrcmdgen", "vocabulary_leipzig_2016.yaml")
    for room, content in vocab["rooms"].items():
        assert leipzig.kind_of(room) == "room", room
        for placement in content.get("placements", []):
            name = leipzig.resolve(placement)
            assert name in leipzig.placements, placement
            assert leipzig.locations[name].room == leipzig.resolve(room), placement
        for beacon in content.get("beacons", []):
            name = leipzig.resolve(beacon)
            assert name in leipzig.beacons, beacon
    assert len(vocab["names"]) == 20
    for person in vocab["names"]:
        name = leipzig.resolve(person["name"])
        assert leipzig.kind_of(person["name"]) == "person", person
        assert leipzig.people[name].gender == person["gender"], person
    for category in vocab["categories"]:
        cname = leipzig.resolve(category["category"])
        assert leipzig.kind_of(category["category"]) == "category"
        assert leipzig.categories[cname].default_location == leipzig.resolve(category["default_location"])
        assert leipzig.kind_of(category["room_given_by_generator"]) == "room"
        for obj in category["objects"]:
            oname = leipzig.resolve(obj["name"])
            assert leipzig.kind_of(obj["name"]) == "object", obj
            assert leipzig.objects[oname].kind == obj["type"], obj
            assert leipzig.objects[oname].category == cname, obj
    for gesture in vocab["gestures"]:
        # gestures are fixed values now, not arena names; the 2016 wording "rising" is "raising"
        assert parse_value(Gesture, gesture.replace("rising", "raising")) is not None, gesture
        assert leipzig.kind_of(gesture) is None, gesture
    texts = {q.text for q in leipzig.questions}
    for question in vocab["questions"]:
        assert question["q"] in texts, question["q"]
    assert all(q.answer and q.answer != "..." for q in leipzig.questions)
