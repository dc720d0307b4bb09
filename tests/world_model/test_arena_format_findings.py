"""The rules of `world_model/ARENA_FORMAT.md` that a judge writing an arena from it alone
relies on: door widths the loader, the reach check and the simulator's planner agree on,
the reach check's own rules, categories without a default location, the entrance, door
opening times, and the smaller rules (wall line, people apart, gestures, spheres, poses,
aliases)."""

from __future__ import annotations

import dataclasses
import math
from pathlib import Path
from typing import Any

import pytest
import yaml

from tests.world_model import two_rooms
from world_model.arena import Arena, arena_problems, load_arena

REPO = Path(__file__).resolve().parents[2]
LAKEVIEW = REPO / "docs" / "arenas" / "lakeview_house.yaml"
FORMAT = REPO / "world_model" / "ARENA_FORMAT.md"

BASE = two_rooms.TWO_ROOMS


def home(**sections: Any) -> dict[str, Any]:
    """A copy of `BASE` with whole sections replaced."""
    return two_rooms.home(BASE, **sections)


def load(data: dict[str, Any]) -> Arena:
    return two_rooms.load(data, "findings.yaml")


problems = two_rooms.problems


def with_inner_door(wall_x: float, door_y: float, width: float) -> dict[str, Any]:
    """`BASE` with the wall between the rooms at `wall_x` and the inner door anywhere along it."""
    data = home()
    data["rooms"]["west"]["outline"] = [[0.0, 0.0], [wall_x, 0.0], [wall_x, 3.0], [0.0, 3.0]]
    data["rooms"]["east"]["outline"] = [[wall_x, 0.0], [8.0, 0.0], [8.0, 3.0], [wall_x, 3.0]]
    data["doors"]["inner"].update(center=[wall_x, door_y], width=width)
    return data


def examine_problems(arena: Arena, margin: float | None = None) -> list[str]:
    from world_model.generate.reach import examine

    return (examine(arena) if margin is None else examine(arena, margin)).problems


def simulator_reaches(arena: Arena, goal: tuple[float, float]) -> bool:
    """Whether the simulator's planner finds a path from the start to `goal`: its static grid
    (`sim_bridge.occupancy.static_grid`) with the present people and the operator, at its plan
    radius."""
    from sim_bridge.occupancy import PLAN_MARGIN, static_grid
    from sim_bridge.planner import Obstacle
    from sim_bridge.scene import PERSON_RADIUS

    people = [p.pose.point for p in arena.people.values() if p.present] + [arena.operator_pose.point]
    grid = static_grid(arena).with_obstacles([Obstacle.disc(str(i), spot, PERSON_RADIUS)
                                              for i, spot in enumerate(people)])
    return grid.astar(arena.robot_start.point, goal, arena.robot_radius + PLAN_MARGIN) is not None


# -- 1. door width: one rule for the loader, the reach check and the simulator


def test_the_base_home_loads_and_passes_the_reach_check() -> None:
    assert examine_problems(load(home())) == []


@pytest.mark.parametrize(("width", "radius"), [(0.76, 0.3), (0.79, 0.3), (0.69, 0.25)])
def test_a_door_narrower_than_the_diameter_plus_0_2_m_is_refused(width: float, radius: float) -> None:
    data = with_inner_door(4.0, 1.5, width)
    data["robot"]["radius"] = radius
    found = problems(data)
    assert any(p.startswith("door 'inner', field 'width'") and "too narrow" in p
               and f"{2 * radius + 0.2:.2f} m" in p for p in found), found


@pytest.mark.parametrize(("width", "radius"), [(0.8, 0.3), (0.7, 0.25)])
def test_a_door_as_wide_as_the_diameter_plus_0_2_m_loads(width: float, radius: float) -> None:
    data = with_inner_door(4.0, 1.5, width)
    data["robot"]["radius"] = radius
    assert load(data).doors["inner"].width == width


@pytest.mark.parametrize("wall_x", [4.0, 4.03, 4.05])
@pytest.mark.parametrize("offset", [k / 100 for k in range(10)])
def test_the_narrowest_door_passes_the_reach_check_wherever_it_lies(wall_x: float, offset: float) -> None:
    arena = load(with_inner_door(wall_x, 1.5 + offset, 0.8))
    assert examine_problems(arena) == []


@pytest.mark.parametrize("wall_x", [4.0, 4.03, 4.05])
@pytest.mark.parametrize("offset", [k / 100 for k in range(10)])
def test_the_narrowest_door_passes_the_simulators_planner_wherever_it_lies(wall_x: float, offset: float) -> None:
    arena = load(with_inner_door(wall_x, 1.5 + offset, 0.8))
    for pose in (arena.rooms["east"].stand_pose, arena.locations["shelf"].stand_pose):
        assert simulator_reaches(arena, pose.point)


def test_a_place_behind_a_door_too_narrow_names_the_door() -> None:
    arena = load(home())
    narrow = dataclasses.replace(arena.doors["inner"], width=0.7)   # made in code: the loader would refuse it
    arena = dataclasses.replace(arena, doors={**arena.doors, "inner": narrow}, _index={})
    found = examine_problems(arena)
    behind = [p for p in found if p.startswith("the stand pose of room 'east'")]
    assert behind and "door 'inner'" in behind[0] and "too narrow" in behind[0] and "0.76 m" in behind[0], found
    assert all("door 'inner'" in p for p in found), found


def test_a_larger_margin_than_the_door_allows_names_the_door() -> None:
    # the door is checked with the margin less the grid's slack: 2 * (0.3 + 0.10 + 0.05) m
    found = examine_problems(load(with_inner_door(4.0, 1.5, 0.8)), margin=0.15)
    assert found and all("door 'inner'" in p and "too narrow" in p and "needs 0.90 m" in p for p in found), found


# -- 2. the reach check: how to run it, what it inflates, absent people's spots


def test_the_documented_numbers_are_the_codes() -> None:
    from sim_bridge import occupancy, planner
    from world_model.arena import validate
    from world_model.floorplan import WALL_HALF_THICKNESS
    from world_model.generate import reach

    text = FORMAT.read_text(encoding="utf-8")
    assert reach.PLAN_MARGIN == 0.08 and "radius + 0.08 m (`PLAN_MARGIN`)" in text
    assert validate.DOOR_SLACK == 0.2 and "diameter + 0.2 m" in text
    assert reach.GRID_SLACK == 0.05 and "2 × (radius + 0.08 m)" in text
    assert WALL_HALF_THICKNESS == validate.WALL_MARGIN == 0.05
    assert reach.PERSON_RADIUS == validate.PERSON_RADIUS == 0.25 and reach.PERSON_REACH == 1.0
    assert reach.DOORWAY_REACH == 1.0 and "up to 1 m beyond" in text
    assert occupancy.PLAN_MARGIN == 0.03 and planner.RESOLUTION == 0.1 and "+ 0.03 m" in text
    assert "python -m world_model.arena" in text


def test_an_absent_persons_spot_that_cuts_a_way_off_is_reported() -> None:
    data = yaml.safe_load(LAKEVIEW.read_text(encoding="utf-8"))
    data["people"]["hamid"]["pose"] = [6.0, 2.6, 0.0]   # the middle of the hall, absent at the start
    from world_model.generate.reach import examine

    found = examine(load(data))
    assert found.missing == [] and "hamid" in found.blocking
    assert any(p.endswith("with person 'hamid' at their spot") for p in found.problems)


def test_the_reach_check_runs_from_the_command_line(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    from world_model.arena.__main__ import main

    assert main([str(LAKEVIEW)]) == 0
    assert capsys.readouterr().out.strip() == f"{LAKEVIEW}: ok"
    bad = tmp_path / "no_way_in.yaml"
    data = home()
    data["doors"]["back"] = {"between": ["east", "outside"], "center": [6.0, 3.0], "width": 1.0}
    bad.write_text(yaml.safe_dump(data), encoding="utf-8")
    assert main([str(bad)]) == 1
    assert "another way in" in capsys.readouterr().out


def test_lakeview_house_loads_and_passes_the_reach_check() -> None:
    from world_model.generate.reach import examine

    arena = load_arena(LAKEVIEW)
    found = examine(arena)
    assert (found.missing, found.blocking) == ([], {})


# -- 3. furniture near doors: hand-written arenas need only pass the reach check


def test_furniture_near_a_door_need_not_keep_the_generators_clearance() -> None:
    data = home()
    # inside the generator's keep-clear zone of the inner door (0.2 m beyond a jamb, 1.1 m deep)
    data["locations"]["stool"] = {"room": "west", "center": [3.55, 2.5], "size": [0.5, 0.8], "height": 0.45,
                                  "stand_pose": [2.5, 2.5, 0.0], "placement": True}
    assert examine_problems(load(data)) == []


def test_furniture_in_a_doorway_is_named_with_the_door() -> None:
    data = home()
    data["locations"]["table"] = {"room": "west", "center": [3.4, 1.5], "size": [0.4, 0.8], "height": 0.7,
                                  "stand_pose": [2.5, 1.5, 0.0], "placement": True}
    found = examine_problems(load(data))   # the loader accepts it
    behind = [p for p in found if p.startswith("the stand pose of room 'east'")]
    assert behind and "door 'inner'" in behind[0] and "location 'table' is in the way" in behind[0], found


# -- 4. a category without a default location


@pytest.mark.parametrize("body", [{}, {"default_location": None}])
def test_a_category_without_a_default_location_is_a_category(body: dict[str, Any]) -> None:
    data = home()
    data["categories"]["keepsakes"] = body
    data["objects"]["locket"] = {"category": "keepsakes", "size": [0.04, 0.04, 0.01]}
    data["locations"]["shelf"]["category"] = "keepsakes"
    arena = load(data)
    assert arena.categories["keepsakes"].default_location is None
    assert arena.categories["keepsakes"].objects == ("locket",)
    assert arena.categories["things"].objects == ("cup",)
    assert arena.locations["shelf"].category == "keepsakes"


def test_an_undefined_category_is_still_refused() -> None:
    data = home()
    data["objects"]["locket"] = {"category": "trinkets", "size": [0.04, 0.04, 0.01]}
    assert any(p.startswith("object 'locket', field 'category'") and "does not define" in p for p in problems(data))


# -- 5. kind, 6. a location's category, 7. manipulable


def test_kind_defaults_to_known_and_splits_the_command_generators_objects() -> None:
    from interpretation.generate.expand import ArenaWords

    data = home()
    data["objects"]["mug"] = {"category": "things", "kind": "alike", "size": [0.08, 0.08, 0.1], "start": "shelf"}
    arena = load(data)
    assert arena.objects["cup"].kind == "known"
    words = ArenaWords(arena)
    assert (words.objects["known"], words.objects["alike"]) == (["cup"], ["mug"])


def test_a_locations_category_must_be_defined_but_need_not_match_default_locations() -> None:
    data = home()
    data["locations"]["shelf"]["category"] = "snacks"
    assert any(p.startswith("location 'shelf', field 'category'") for p in problems(data))
    data["categories"]["snacks"] = {}
    arena = load(data)   # the shelf holds snacks; it is still the default location of things
    assert arena.locations["shelf"].category == "snacks" and arena.categories["things"].default_location == "shelf"


def test_manipulable_defaults_to_placement_and_needs_one() -> None:
    data = home()
    data["locations"]["bench"] = {"room": "west", "center": [2.0, 2.75], "size": [1.0, 0.4], "height": 0.45,
                                  "stand_pose": [2.0, 1.9, 1.5708], "beacon": True}
    arena = load(data)
    assert arena.locations["shelf"].manipulable and not arena.locations["bench"].manipulable
    data["locations"]["shelf"]["manipulable"] = False   # objects stand on it, the robot leaves them
    assert not load(data).locations["shelf"].manipulable
    data["locations"]["bench"]["manipulable"] = True
    assert any(p.startswith("location 'bench', field 'manipulable'") and "only a placement" in p
               for p in problems(data))


# -- 8. the entrance is the door robot.entrance_door names


def test_robot_entrance_door_makes_the_entrance() -> None:
    data = home()
    del data["doors"]["front"]["entrance"]
    arena = load(data)
    assert arena.doors["front"].is_entrance and not arena.doors["inner"].is_entrance


def test_entrance_true_on_another_door_is_refused() -> None:
    data = home()
    data["doors"]["back"] = {"between": ["east", "outside"], "center": [6.0, 3.0], "width": 1.0, "entrance": True}
    found = problems(data)
    assert any(p.startswith("door 'back', field 'entrance'") and "robot.entrance_door" in p and "'front'" in p
               for p in found), found


def test_an_arena_made_in_code_must_mark_its_entrance() -> None:
    arena = load(home())
    unmarked = dataclasses.replace(arena.doors["front"], is_entrance=False)
    arena = dataclasses.replace(arena, doors={**arena.doors, "front": unmarked}, _index={})
    assert any(p.startswith("door 'front', field 'entrance'") for p in arena_problems(arena))


def test_the_entrance_must_be_the_only_way_in() -> None:
    data = home()
    data["doors"]["back"] = {"between": ["east", "outside"], "center": [6.0, 3.0], "width": 1.0}
    arena = load(data)   # the loader accepts a second door to outside ...
    assert "the waiting pose, with the entrance closed (another way in)" in examine_problems(arena)


# -- 9. door opening times in the simulator


def test_door_opening_times_in_the_simulator() -> None:
    from sim_bridge.scenario import Staging
    from sim_bridge.simulation import Simulation

    data = home()
    del data["doors"]["front"]["entrance"]   # the entrance, without opens_at
    data["doors"]["inner"].update(center=[4.0, 2.2], width=0.9, opens_at=3.0)
    data["doors"]["side"] = {"between": ["west", "east"], "center": [4.0, 0.8], "width": 0.9}
    arena = load(data)
    assert examine_problems(arena) == []   # the reach check counts every door open
    sim = Simulation(arena)
    try:
        doors = sim.scene.doors
        assert doors["side"].body is None and doors["front"].body is not None
        assert doors["front"].is_open(sim.now) and doors["side"].is_open(sim.now)
        assert not doors["inner"].is_open(sim.now)
        sim.step(3.1)
        assert doors["inner"].is_open(sim.now)
        # a scenario can close the entrance for a while, but not a door without a panel
        sim.stage(Staging(reset=True), faults={"door_opens_at": {"front": 10.0, "side": 10.0}})
        assert not doors["front"].is_open(sim.now) and doors["side"].is_open(sim.now)
        assert not doors["inner"].is_open(sim.now)   # closed again after the reset
    finally:
        sim.close()


# -- 10. the smaller rules


def test_footprint_near_the_wall_line_says_so() -> None:
    data = home()
    data["locations"]["shelf"]["center"] = [7.77, 1.5]   # its east side 0.03 m from the wall line
    found = problems(data)
    assert any(p.startswith("location 'shelf', field 'center'") and "closer than 0.05 m to the wall line" in p
               for p in found), found


def test_a_room_corner_jutting_into_a_footprint_is_refused() -> None:
    data = home()
    # an L-shaped west room: its corner (2, 1.5) juts into a plant turned by 45 degrees whose own
    # corners all lie inside the room, 0.1 m from its walls
    data["rooms"]["west"] = {"outline": [[0.0, 0.0], [4.0, 0.0], [4.0, 3.0], [2.0, 3.0], [2.0, 1.5], [0.0, 1.5]],
                             "stand_pose": [3.3, 1.2, 0.0]}
    data["doors"]["front"]["center"] = [0.0, 0.75]
    data["robot"].update(start=[-1.0, 0.75, 0.0], waiting_pose=[3.0, 2.2])
    data["operator"]["pose"] = [3.2, 0.5]
    data["locations"]["plant"] = {"room": "west", "center": [2.1, 1.4], "size": [0.5657, 0.5657], "yaw": 0.7854,
                                  "height": 0.5, "stand_pose": [2.1, 0.6, 1.5708], "beacon": True}
    found = problems(data)
    assert any(p.startswith("location 'plant', field 'center'") and "corner (2.00, 1.50)" in p for p in found), found
    data["locations"]["plant"].update(center=[2.1, 1.0], stand_pose=[1.2, 1.0, 0.0])   # away from the corner it fits
    assert "plant" in load(data).locations


def test_people_in_the_scene_stand_at_least_half_a_metre_apart() -> None:
    data = home()
    data["people"] = {"ada": {"gender": "female", "room": "east", "pose": [5.5, 2.3]},
                      "ben": {"gender": "male", "room": "east", "pose": [5.95, 2.3]}}
    assert any(p.startswith("person 'ben', field 'pose'") and "at least 0.5 m apart" in p for p in problems(data))
    data["people"]["ben"]["pose"] = [6.0, 2.3]
    assert set(load(data).people) == {"ada", "ben"}


@pytest.mark.parametrize("written", ["raising right arm", "raising_right_arm", "Raising Right Arm"])
def test_a_gesture_is_written_either_way(written: str) -> None:
    data = home()
    data["people"] = {"ada": {"gender": "female", "room": "east", "pose": [5.5, 2.3], "gesture": written}}
    assert load(data).people["ada"].gesture == "raising_right_arm"


def test_a_spheres_size_need_not_be_three_equal_values() -> None:
    data = home()
    data["objects"]["ball"] = {"category": "things", "shape": "sphere", "size": [0.05, 0.06, 0.07]}
    assert load(data).objects["ball"].size == (0.05, 0.06, 0.07)


def test_a_pose_without_yaw_faces_east() -> None:
    data = home()
    data["operator"]["pose"] = {"x": 1.0, "y": 0.6}
    arena = load(data)
    assert arena.waiting_pose.yaw == 0.0 and arena.operator_pose.yaw == 0.0
    assert math.isclose(arena.rooms["east"].stand_pose.yaw, 0.0)


def test_an_alias_of_an_alias_says_so() -> None:
    data = home(aliases={"cupboard": "shelf", "closet": "cupboard"})
    found = problems(data)
    assert found == ["alias 'closet', field 'target': 'cupboard' is itself an alias (of 'shelf'); "
                     "an alias must name a canonical name"], found
    data["aliases"]["closet"] = "attic"
    assert any("'attic' is not a name the arena defines" in p for p in problems(data))
