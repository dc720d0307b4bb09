"""People described by posture, gesture and clothes, categories named one and many, the trash
bin, and the comparisons of objects (`world_model.attributes`, `ARENA_FORMAT.md`)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import pytest

from tests.world_model import two_rooms
from world_model.arena import Arena
from world_model.attributes import (
    Clothes,
    Colour,
    Comparison,
    Garment,
    Gesture,
    Posture,
    comparison_key,
    extreme_object,
    horizontal_width,
    parse_value,
    volume,
)
from world_model.world import WorldModel

#: `TWO_ROOMS` with a bin by the west wall, drinks for things and a person.
BASE: dict[str, Any] = two_rooms.home(
    locations={**two_rooms.TWO_ROOMS["locations"],
               "bin": {"room": "west", "center": [3.7, 2.7], "size": [0.35, 0.35], "height": 0.5,
                       "stand_pose": [3.0, 2.3, 0.5], "placement": True}},
    categories={"drinks": {"default_location": "shelf"}},
    objects={"cup": {"category": "drinks", "size": [0.08, 0.08, 0.1], "start": "shelf"}},
    people={"ada": {"gender": "female", "room": "east", "pose": [5.5, 2.3]}},
)


def home(**changes: Any) -> dict[str, Any]:
    return two_rooms.home(BASE, **changes)


def load(data: dict[str, Any]) -> Arena:
    return two_rooms.load(data, "attributes.yaml")


problems = two_rooms.problems


def with_ada(**fields: Any) -> dict[str, Any]:
    data = home()
    data["people"]["ada"].update(fields)
    return data


# -- the fixed values


def test_the_fixed_values_are_the_command_sets() -> None:
    assert list(Posture) == ["standing", "sitting", "lying"]
    assert list(Gesture) == ["waving", "raising_left_arm", "raising_right_arm", "pointing_left", "pointing_right"]
    assert list(Colour) == ["blue", "yellow", "black", "white", "red", "orange", "gray"]
    assert list(Garment) == ["t_shirt", "shirt", "blouse", "sweater", "coat", "jacket"]
    assert list(Comparison) == ["biggest", "largest", "smallest", "heaviest", "lightest", "thinnest"]


@pytest.mark.parametrize(("kind", "written", "value"), [
    (Gesture, "raising left arm", Gesture.RAISING_LEFT_ARM), (Gesture, "Raising_Left_Arm", Gesture.RAISING_LEFT_ARM),
    (Garment, "t-shirt", Garment.T_SHIRT), (Garment, "T shirt", Garment.T_SHIRT), (Posture, " lying ", Posture.LYING),
    (Gesture, "pointing to the left", None), (Colour, "grey", None), (Garment, "jackets", None),
])
def test_a_value_is_written_either_way_but_only_its_own_words(kind: Any, written: str, value: Any) -> None:
    assert parse_value(kind, written) == value


# -- people


@pytest.mark.parametrize("written", ["raising left arm", "raising_left_arm", "Raising Left Arm"])
def test_a_persons_gesture_is_a_gesture_value(written: str) -> None:
    ada = load(with_ada(gesture=written)).people["ada"]
    assert ada.gesture is Gesture.RAISING_LEFT_ARM and ada.gesture == "raising_left_arm"


def test_a_person_without_posture_gesture_or_clothes_stands_without_them() -> None:
    ada = load(home()).people["ada"]
    assert (ada.posture, ada.gesture, ada.clothes) == (Posture.STANDING, None, None)


def test_posture_and_clothes_load_as_values() -> None:
    ada = load(with_ada(posture="sitting", clothes={"colour": "Red", "garment": "T shirt"})).people["ada"]
    assert ada.posture is Posture.SITTING
    assert ada.clothes == Clothes(Colour.RED, Garment.T_SHIRT)


@pytest.mark.parametrize(("fields", "field", "words"), [
    ({"gesture": "juggling"}, "gesture", ["waving", "raising_left_arm", "pointing_right", "'juggling'"]),
    ({"gesture": "rising left arm"}, "gesture", ["raising_left_arm"]),
    ({"posture": "kneeling"}, "posture", ["standing, sitting, lying", "'kneeling'"]),
    ({"clothes": {"colour": "purple", "garment": "coat"}}, "clothes", ["colour", "gray", "'purple'"]),
    ({"clothes": {"colour": "red", "garment": "scarf"}}, "clothes", ["garment", "t_shirt", "'scarf'"]),
    ({"clothes": {"colour": "red"}}, "clothes", ["garment is missing"]),
    ({"clothes": {"colour": "red", "garment": "coat", "size": "L"}}, "clothes", ["unknown field 'size'"]),
    ({"clothes": "red coat"}, "clothes", ["must be a mapping"]),
])
def test_an_unknown_value_names_the_person_the_field_and_the_values(fields: dict, field: str, words: list) -> None:
    found = problems(with_ada(**fields))
    assert len(found) == 1, found
    assert found[0].startswith(f"person 'ada', field '{field}'"), found
    assert all(w in found[0] for w in words), found


def test_a_gestures_section_is_refused_with_the_values_to_use() -> None:
    found = problems(home(gestures=["waving", "clapping"]))
    assert len(found) == 1, found
    assert found[0].startswith("section 'gestures'")
    assert "fixed values (waving, raising_left_arm, raising_right_arm, pointing_left, pointing_right)" in found[0]
    assert "person's 'gesture' field" in found[0]


def test_the_world_model_believes_no_scene_default_before_seeing_it() -> None:
    arena = load(with_ada(posture="sitting", gesture="waving", clothes={"colour": "red", "garment": "coat"}))
    world = WorldModel(arena)
    prior = world.item("ada")
    assert prior is not None and prior.attributes == {"gender": "female"}
    seen = world.person_seen("ada", arena.people["ada"].pose, 1.0, attributes={"gesture": "waving"})
    assert seen.attributes["gesture"] == "waving" and "posture" not in seen.attributes


# -- categories: one of it and many of it


def test_singular_and_plural_default_to_the_name() -> None:
    drinks = load(home()).categories["drinks"]
    assert (drinks.singular, drinks.plural, drinks.words) == ("drinks", "drinks", ("drinks",))


def test_singular_and_plural_are_canonical_and_resolve_to_the_category() -> None:
    data = home(categories={"drinks": {"default_location": "shelf", "singular": "Soft Drink", "plural": "soft drinks"}})
    arena = load(data)
    drinks = arena.categories["drinks"]
    assert (drinks.singular, drinks.plural) == ("soft_drink", "soft_drinks")
    assert arena.resolve("soft drink") == arena.resolve("Soft_Drinks") == "drinks"
    assert arena.kind_of("soft drink") == "category"
    assert "soft_drink" not in set(arena.all_names())   # a word for the category, not a name of its own


@pytest.mark.parametrize(("categories", "entry", "field", "words"), [
    ({"drinks": {"singular": "east"}}, "category 'drinks'", "singular", ["room 'east'"]),
    ({"drinks": {"plural": "cup"}}, "category 'drinks'", "plural", ["object 'cup'"]),
    ({"drinks": {"singular": "outside"}}, "category 'drinks'", "singular", ["reserved"]),
    ({"drinks": {"singular": "drink"}, "snacks": {"plural": "drink"}}, "category 'snacks'", "plural",
     ["category 'drinks'"]),
    ({"drinks": {"singular": ""}}, "category 'drinks'", "singular", ["word or phrase"]),
    ({"drinks": {"plural": 3}}, "category 'drinks'", "plural", ["word or phrase"]),
])
def test_a_singular_or_plural_must_be_text_and_name_nothing_else(categories: dict, entry: str, field: str,
                                                                  words: list) -> None:
    found = problems(home(categories=categories))
    assert any(p.startswith(f"{entry}, field '{field}'") and all(w in p for w in words) for p in found), found


def test_an_alias_may_not_say_a_singular_of_something_else() -> None:
    data = home(categories={"drinks": {"singular": "drink"}}, aliases={"drink": "cup"})
    assert any(p.startswith("alias 'drink'") and "category 'drinks'" in p for p in problems(data))
    data["aliases"] = {"drink": "drinks"}   # the same category: no harm
    assert load(data).resolve("drink") == "drinks"


# -- the trash bin


def test_an_arena_without_a_trash_bin_has_none() -> None:
    arena = load(home())
    assert arena.trash_bin is None and not arena.locations["bin"].trash_bin


def test_the_trash_bin_is_a_location_field() -> None:
    data = home()
    data["locations"]["bin"]["trash_bin"] = True
    arena = load(data)
    assert arena.trash_bin == "bin" and arena.locations["bin"].trash_bin


def test_a_second_trash_bin_is_refused() -> None:
    data = home()
    data["locations"]["bin"]["trash_bin"] = True
    data["locations"]["shelf"]["trash_bin"] = True
    found = problems(data)
    assert any(p.startswith("location 'shelf', field 'trash_bin'") and "location 'bin' is already" in p
               and "at most one" in p for p in found), found


@pytest.mark.parametrize("change", [{"placement": False, "beacon": True}, {"manipulable": False}])
def test_the_trash_bin_must_take_objects(change: dict) -> None:
    data = home()
    data["locations"]["bin"].update(trash_bin=True, **change)
    assert any(p.startswith("location 'bin', field 'trash_bin'") and "placement" in p for p in problems(data))


def test_trash_bin_must_be_true_or_false() -> None:
    data = home()
    data["locations"]["bin"]["trash_bin"] = "yes"
    assert any(p.startswith("location 'bin', field 'trash_bin'") for p in problems(data))


# -- the shipped arenas


def test_the_shipped_arenas_have_a_trash_bin_words_for_categories_and_described_people(
        leipzig: Arena, harbour: Arena) -> None:
    assert leipzig.trash_bin == "trash_bin" and harbour.trash_bin == "slop_pail"
    assert leipzig.resolve("trash can") == "trash_bin"
    assert leipzig.categories["drinks"].singular == "drink" and leipzig.categories["drinks"].plural == "drinks"
    assert leipzig.categories["food"].singular == "food"
    assert leipzig.resolve("candy") == "candies"
    assert harbour.resolve("grooming item") == "grooming"
    for arena in (leipzig, harbour):
        postures = {p.posture for p in arena.people.values()}
        assert {Posture.SITTING, Posture.LYING} <= postures
        assert any(p.clothes is not None for p in arena.people.values())
        assert any(p.gesture is not None for p in arena.people.values())
        assert all(o.start != arena.trash_bin for o in arena.objects.values())
    assert leipzig.people["robin"].gesture is Gesture.RAISING_LEFT_ARM
    assert leipzig.people["noah"].clothes == Clothes(Colour.BLACK, Garment.JACKET)


# -- comparisons


@dataclass(frozen=True)
class Thing:
    name: str
    shape: str
    size: tuple[float, float, float]
    mass: float = 0.3


def test_volume_and_width_by_shape() -> None:
    assert volume(Thing("box", "box", (0.1, 0.2, 0.3))) == pytest.approx(0.006)
    assert volume(Thing("can", "cylinder", (0.1, 0.5, 0.2))) == pytest.approx(3.14159 * 0.05 ** 2 * 0.2, rel=1e-4)
    assert volume(Thing("ball", "sphere", (0.1, 0.1, 0.2))) == pytest.approx(3.14159 / 6 * 0.2 ** 3, rel=1e-4)
    assert horizontal_width(Thing("book", "box", (0.15, 0.03, 0.2))) == 0.03   # its narrow side
    assert horizontal_width(Thing("plate", "cylinder", (0.22, 0.22, 0.02))) == 0.22   # flat is not thin
    assert horizontal_width(Thing("ball", "sphere", (0.1, 0.1, 0.12))) == 0.12


def test_the_sinks_objects_compared(leipzig: Arena) -> None:
    """bowl: cylinder 0.16 across, 0.07 high, 0.3 kg; tray: box 0.3 x 0.22 x 0.03, 0.4 kg;
    plate: cylinder 0.22 across, 0.02 high, 0.3 kg."""
    on_sink = [leipzig.objects[n] for n in ("plate", "tray", "bowl")]
    winners = {c: getattr(extreme_object(c, on_sink), "name", None) for c in Comparison}
    assert winners == {"biggest": "tray", "largest": "tray", "smallest": "plate", "heaviest": "tray",
                       "lightest": "bowl",   # bowl and plate weigh the same: the first name wins
                       "thinnest": "bowl"}
    assert extreme_object("lightest", list(reversed(on_sink))).name == "bowl"   # whatever the order
    assert comparison_key(Comparison.HEAVIEST, leipzig.objects["tray"]) == 0.4
    assert comparison_key("smallest", leipzig.objects["tray"]) == pytest.approx(-0.3 * 0.22 * 0.03)


def test_no_objects_no_winner_and_no_such_comparison() -> None:
    assert extreme_object(Comparison.BIGGEST, []) is None
    with pytest.raises(ValueError):
        comparison_key("tallest", Thing("cup", "box", (0.1, 0.1, 0.1)))
