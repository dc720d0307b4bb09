"""Both shipped arenas load, follow the arena API, and are laid out so a robot can drive them."""

from __future__ import annotations

import math

import pytest

from world_model.arena import ARENAS_DIR, Arena, arena_path, load_arena, shipped_arenas
from world_model.floorplan import OccupancyGrid, wall_segments
from world_model.geometry import convex_overlap, distance_to_polygon


def test_shipped_arenas_load():
    assert {"leipzig_2016", "harbour_flat"} <= set(shipped_arenas())
    for name in shipped_arenas():
        arena = load_arena(name)
        assert arena.name == name
        assert arena.source == str(ARENAS_DIR / f"{name}.yaml")


def test_load_by_path_and_default(leipzig):
    assert load_arena().name == "leipzig_2016"
    assert load_arena(arena_path("harbour_flat")).name == "harbour_flat"


def test_leipzig_contents(leipzig: Arena):
    assert set(leipzig.rooms) == {"office", "bathroom", "bedroom", "corridor", "kitchen", "living_room"}
    assert leipzig.locations["desk"].room == "office"
    assert leipzig.locations["desk"].category == "snacks"
    assert leipzig.locations["bed"].manipulable is False
    assert "bed" in leipzig.beacons and "bed" not in leipzig.placements
    assert "desk" in leipzig.beacons and "desk" in leipzig.placements
    assert leipzig.objects["coke"].category == "drinks"
    assert "coke" in leipzig.categories["drinks"].objects
    assert leipzig.categories["drinks"].default_location == "bookcase"
    assert leipzig.people["anna"].gender == "female"
    assert leipzig.entrance_door == "entrance"
    door = leipzig.doors["entrance"]
    assert door.is_entrance and "outside" in door.rooms and door.opens_at is not None
    assert leipzig.robot_facts["name"] == "Justina"
    assert leipzig.room_at(leipzig.robot_start.point) is None  # starts outside
    assert leipzig.room_at(leipzig.waiting_pose.point) is not None


def test_figure_5_3_locations(leipzig: Arena, shared):
    """Every location of thesis figure 5-3 is in its room, with its category and manipulability."""
    figures = shared("data", "seed", "thesis_figures.yaml")
    for row in figures["arena_leipzig_2016"]:
        name = leipzig.resolve(row["location"])
        assert name in leipzig.locations, row
        loc = leipzig.locations[name]
        assert loc.room == leipzig.resolve(row["room"]), row
        assert loc.category == row["category"], row
        assert loc.manipulable == row["manipulable"], row


def test_resolve_aliases_and_kinds(leipzig: Arena):
    assert leipzig.resolve("Dinning Table") == "dining_table"
    assert leipzig.resolve("bedsides") == "bedside"
    assert leipzig.resolve("spponge") == "sponge"
    assert leipzig.resolve("TV stand") == "tv_stand"
    assert leipzig.resolve("living_room") == leipzig.resolve("Living  Room") == "living_room"
    assert leipzig.resolve("garage") is None
    assert leipzig.kind_of("kitchen") == "room"
    assert leipzig.kind_of("desk") == "placement"
    assert leipzig.kind_of("bed") == "beacon"
    assert leipzig.kind_of("coke") == "object"
    assert leipzig.kind_of("drinks") == "category"
    assert leipzig.kind_of("Anna") == "person"
    assert leipzig.kind_of("entrance") == "door"
    assert leipzig.kind_of("waving") is None   # a gesture is a fixed value, not an arena name
    assert leipzig.kind_of("nothing here") is None
    assert leipzig.room_of("coke") == "kitchen"
    assert leipzig.room_of("desk") == "office"
    assert leipzig.room_of("alfred") == "office"
    assert leipzig.room_of("kitchen") == "kitchen"
    assert leipzig.room_of("drinks") is None
    assert Arena.display("kitchen_table") == "kitchen table"


@pytest.mark.parametrize("name", ["leipzig_2016", "harbour_flat"])
def test_layout_is_driveable(name: str):
    """Furniture apart, stand poses in free space facing their furniture, and every stand pose,
    room pose and the waiting pose reachable from the start on a 0.1 m grid with the people
    present in the scene and the operator standing where they stand."""
    arena = load_arena(name)
    locs = list(arena.locations.values())
    for i, a in enumerate(locs):
        for b in locs[i + 1:]:
            assert not convex_overlap(a.footprint, b.footprint), (a.name, b.name)
    for loc in locs:
        assert arena.room_at(loc.stand_pose.point) == loc.room, loc.name
        for other in locs:
            assert distance_to_polygon(other.footprint, loc.stand_pose.point) >= arena.robot_radius
        bearing = math.atan2(loc.center[1] - loc.stand_pose.y, loc.center[0] - loc.stand_pose.x)
        assert math.cos(bearing - loc.stand_pose.yaw) > math.cos(math.radians(31)), loc.name
    people = [p.pose for p in arena.people.values() if p.present] + [arena.operator_pose]
    grid = OccupancyGrid.from_arena(arena, resolution=0.1, people=people)
    reachable = grid.reachable_from(arena.robot_start.point)
    targets = {f"location {n}": loc.stand_pose for n, loc in arena.locations.items()}
    targets.update({f"room {n}": room.stand_pose for n, room in arena.rooms.items()})
    targets["waiting pose"] = arena.waiting_pose
    unreachable = [what for what, pose in targets.items() if grid.cell_of(pose.point) not in reachable]
    assert unreachable == []
    # with the entrance closed the robot cannot get in
    closed = OccupancyGrid.from_arena(arena, people=people, closed_doors=[arena.entrance_door])
    assert closed.cell_of(arena.waiting_pose.point) not in closed.reachable_from(arena.robot_start.point)


def test_people_spots_in_free_space(leipzig: Arena):
    for person in leipzig.people.values():
        assert leipzig.room_at(person.pose.point) == person.room, person.name
        for loc in leipzig.locations.values():
            assert distance_to_polygon(loc.footprint, person.pose.point) >= 0.25, (person.name, loc.name)


def test_apartment_size_and_walls(leipzig: Arena):
    xs = [p[0] for r in leipzig.rooms.values() for p in r.outline]
    ys = [p[1] for r in leipzig.rooms.values() for p in r.outline]
    assert 9.0 <= max(xs) - min(xs) <= 11.0 and 7.0 <= max(ys) - min(ys) <= 9.0
    def length(segments):
        return sum(math.dist(s.start, s.end) for s in segments)

    # every door cuts its width out of the wall of each room it joins
    cut = sum(d.width * sum(1 for r in d.rooms if r in leipzig.rooms) for d in leipzig.doors.values())
    assert length(wall_segments(leipzig, closed_doors=leipzig.doors)) - length(wall_segments(leipzig)) == pytest.approx(cut)


FUNCTION_WORDS = {"the", "a", "an", "of", "in", "on", "and", "to"}


def _words(arena: Arena) -> set[str]:
    names = set(arena.all_names()) | set(arena.aliases) | {w for c in arena.categories.values() for w in c.words}
    return {w for n in names for w in n.replace("_", " ").split()} - FUNCTION_WORDS


def test_second_arena_shares_no_word(leipzig: Arena, harbour: Arena):
    assert _words(leipzig) & _words(harbour) == set()
    assert harbour.resolve("kitchen") is None and leipzig.resolve("galley") is None
    assert harbour.kind_of("navigation console") == "placement"
    assert harbour.room_of("pillowcase") is None  # no start placement
