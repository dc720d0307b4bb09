"""A bad arena file is an ArenaError naming the file, the entry and the field; never a traceback."""

from __future__ import annotations

import pytest

from world_model.arena import ArenaError, load_arena, parse_arena

SOURCE = "broken_arena.yaml"


def error_for(text: str) -> ArenaError:
    with pytest.raises(ArenaError) as info:
        parse_arena(text, SOURCE)
    message = str(info.value)
    assert message.startswith(SOURCE)
    assert "Traceback" not in message
    return info.value


def edit(text: str, old: str, new: str) -> str:
    assert old in text, old
    return text.replace(old, new, 1)


def test_shipped_text_is_valid(leipzig_text):
    assert parse_arena(leipzig_text, SOURCE).name == "leipzig_2016"


def test_unknown_room_of_a_location(leipzig_text):
    err = error_for(edit(leipzig_text, "desk:         {room: office", "desk:         {room: offce"))
    assert "location 'desk'" in str(err) and "field 'room'" in str(err) and "'offce'" in str(err)
    assert "does not define" in str(err)


@pytest.mark.parametrize(("old", "new", "entry", "fieldname"), [
    # missing field
    ("desk:         {room: office, center: [1.2, 0.4], ", "desk:         {room: office, ", "location 'desk'", "center"),
    # wrong types
    ("size: [1.4, 0.7], height: 0.75", "size: [1.4, wide], height: 0.75", "location 'desk'", "size"),
    ("height: 0.75, stand_pose: [1.2, 1.3", "height: tall, stand_pose: [1.2, 1.3", "location 'desk'", "height"),
    ("anna:      {gender: female", "anna:      {gender: 3", "person 'anna'", "gender"),
    ("kind: known, shape: cylinder, size: [0.066, 0.066, 0.12]", "kind: famous, shape: cylinder, size: [0.066, 0.066, 0.12]",
     "object 'coke'", "kind"),
    ("entrance:      {between: [corridor, outside], center: [10.0, 3.8], width: 1.0, opens_at: 2.0",
     "entrance:      {between: [corridor, outside], center: [10.0, 3.8], width: 1.0, opens_at: soon",
     "door 'entrance'", "opens_at"),
    ("placement: true, beacon: true, category: snacks}", "placement: yes please, beacon: true, category: snacks}",
     "location 'desk'", "placement"),
    # references
    ("coke:         {category: drinks", "coke:         {category: fizzy", "object 'coke'", "category"),
    ("start: kitchen_table, mass: 0.35", "start: garage_shelf, mass: 0.35", "object 'coke'", "start"),
    ("start: kitchen_table, mass: 0.35", "start: bed, mass: 0.35", "object 'coke'", "start"),
    ("drinks:     {default_location: bookcase", "drinks:     {default_location: attic", "category 'drinks'",
     "default_location"),
    ("noah:      {gender: male, room: living_room", "noah:      {gender: male, room: lounge_bar", "person 'noah'", "room"),
    ("gesture: waving, clothes", "gesture: juggling, clothes", "person 'noah'", "gesture"),
    ("kitchen_door:  {between: [corridor, kitchen]", "kitchen_door:  {between: [corridor, pantry]", "door 'kitchen_door'",
     "between"),
    ("entrance_door: entrance\n", "entrance_door: back_door\n", "robot", "entrance_door"),
    ("dinning table: dining_table", "dinning table: dinner_table", "alias 'dinning table'", "target"),
    # geometry
    ("desk:         {room: office, center: [1.2, 0.4]", "desk:         {room: office, center: [1.2, -0.2]",
     "location 'desk'", "center"),
    ("drawer:       {room: office, center: [0.3, 2.2]", "drawer:       {room: office, center: [0.6, 0.6]",
     "location 'drawer'", "center"),
    ("stand_pose: [1.2, 1.3, -1.5708]", "stand_pose: [1.2, 0.9, -1.5708]", "location 'desk'", "stand_pose"),
    ("stand_pose: [1.2, 1.3, -1.5708]", "stand_pose: [1.2, 1.3, 1.5708]", "location 'desk'", "stand_pose"),
    ("stand_pose: [1.2, 1.3, -1.5708]", "stand_pose: [5.0, 1.3, -1.5708]", "location 'desk'", "stand_pose"),
    ("anna:      {gender: female, room: kitchen, pose: [5.1, 4.95", "anna:      {gender: female, room: kitchen, pose: [4.4, 5.6",
     "person 'anna'", "pose"),
    ("anna:      {gender: female, room: kitchen, pose: [5.1, 4.95", "anna:      {gender: female, room: kitchen, pose: [4.4, 6.5",
     "person 'anna'", "pose"),
    ("center: [2.5, 3.0], width: 0.9}", "center: [2.5, 2.0], width: 0.9}", "door 'office_door'", "center"),
    ("center: [2.5, 3.0], width: 0.9}", "center: [2.5, 3.0], width: 0.5}", "door 'office_door'", "width"),
    ("waiting_pose: [8.5, 5.4, 1.5708]", "waiting_pose: [7.0, 5.8, 1.5708]", "robot", "waiting_pose"),
    ("  pose: [8.5, 6.5, -1.5708]", "  pose: [30.0, 6.5, -1.5708]", "operator", "pose"),
    # unknown fields are typos, not silently ignored
    ("height: 0.6, stand_pose: [1.0, 2.2", "hieght: 0.6, height: 0.6, stand_pose: [1.0, 2.2", "location 'drawer'", "hieght"),
])
def test_field_errors_name_entry_and_field(leipzig_text, old, new, entry, fieldname):
    err = error_for(edit(leipzig_text, old, new))
    message = str(err)
    assert entry in message, message
    assert f"field '{fieldname}'" in message, message
    assert any(entry in p and fieldname in p for p in err.problems), err.problems


def test_name_used_twice(leipzig_text):
    err = error_for(edit(leipzig_text, "  cabinet:      {room: corridor", "  kitchen:      {room: corridor"))
    assert "location 'kitchen'" in str(err) and "already used by room 'kitchen'" in str(err)


def test_location_neither_placement_nor_beacon(leipzig_text):
    err = error_for(edit(leipzig_text, "stand_pose: [1.0, 2.2, 3.1416], placement: true}",
                         "stand_pose: [1.0, 2.2, 3.1416]}"))
    assert "location 'drawer'" in str(err) and "placement, a beacon or both" in str(err)


def test_malformed_yaml_is_an_arena_error(leipzig_text):
    err = error_for(leipzig_text.replace("rooms:\n", "rooms:\n  office: [\n", 1))
    assert "malformed YAML" in str(err) and "line" in str(err)
    assert "malformed YAML" in str(error_for("rooms: {office: [1, 2}\n"))


def test_file_that_is_not_a_mapping():
    assert "mapping of sections" in str(error_for("- just\n- a list\n"))
    assert "mapping of sections" in str(error_for(""))


def test_missing_sections():
    err = error_for("name: empty\n")
    message = str(err)
    for section in ("section 'rooms'", "section 'locations'", "section 'objects'", "section 'doors'"):
        assert section in message
    assert "field 'robot'" in message and "field 'operator'" in message


def test_several_problems_reported_together(leipzig_text):
    text = edit(leipzig_text, "desk:         {room: office", "desk:         {room: offce")
    text = edit(text, "coke:         {category: drinks", "coke:         {category: fizzy")
    err = error_for(text)
    assert len(err.problems) >= 2


def test_unreadable_file(tmp_path):
    with pytest.raises(ArenaError) as info:
        load_arena(tmp_path / "nowhere.yaml")
    assert "nowhere.yaml" in str(info.value) and "cannot read" in str(info.value)


def test_bad_file_on_disk_names_the_file(tmp_path, leipzig_text):
    path = tmp_path / "my_flat.yaml"
    path.write_text(edit(leipzig_text, "desk:         {room: office", "desk:         {room: offce"))
    with pytest.raises(ArenaError) as info:
        load_arena(path)
    assert str(path) in str(info.value) and "location 'desk'" in str(info.value)


def test_arena_error_is_a_value_error():
    assert issubclass(ArenaError, ValueError)
