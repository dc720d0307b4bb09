"""Where staging stands an object on a placement (`world_model.placing`): on the top, clear of
the others, and in sight from the stand pose — neither hidden behind an object already there
nor hiding one — even on a crowded top of the shipped arena and of generated homes."""

import dataclasses
import math

import pytest

from world_model import camera, geometry
from world_model.arena import Pose2D, load_arena
from world_model.generate import generate
from world_model.placing import OBJECT_GAP, OnTop, _hides, candidates, free_spots


def _fill(arena, loc, sizes):
    """Stand objects of ``sizes`` (radius, height) on ``loc`` one after another."""
    on_top: list[OnTop] = []
    for radius, height in sizes:
        spots = free_spots(loc, radius, height, on_top)
        if not spots:
            break
        on_top.append(OnTop(spots[0], radius, height))
    return on_top


def _hidden(loc, on_top):
    eye = camera.eye(loc.stand_pose)
    return [(i, j) for i, a in enumerate(on_top) for j, b in enumerate(on_top)
            if i != j and _hides(eye, a.point, loc.height + a.height / 2, b, loc.height)]


def test_candidates_lie_on_the_top_inside_its_edge():
    arena = load_arena("leipzig_2016")
    for loc in arena.locations.values():
        if not loc.is_placement:
            continue
        for p in candidates(loc, 0.04):
            assert geometry.contains(loc.footprint, p), (loc.name, p)
            assert geometry.distance_to_polygon(loc.footprint, p) == 0.0


def test_the_first_spot_is_the_one_nearest_the_stand_pose_inside_the_edge():
    arena = load_arena("leipzig_2016")
    for loc in arena.locations.values():
        if not loc.is_placement:
            continue
        spots = candidates(loc, 0.04)
        stand = loc.stand_pose.point
        assert math.dist(spots[0], stand) == min(math.dist(p, stand) for p in spots)
        assert free_spots(loc, 0.04, 0.2, [])[0] == spots[0]


def test_an_end_on_stand_pose_gets_objects_at_its_end_of_a_long_table():
    """A stand pose at the short side of a 1.2 m table (as written for an unseen arena): the
    objects stand at that end, within the arm's reach, not in the middle 1.3 m away."""
    loc = load_arena("leipzig_2016").locations["kitchen_table"]
    end_on = dataclasses.replace(loc, size=(1.2, 0.8), yaw=0.0, center=(9.8, 6.4),
                                 stand_pose=Pose2D(8.5, 6.4, 0.0))
    on_top = _fill(None, end_on, [(0.04, 0.2), (0.04, 0.1), (0.03, 0.08)])
    assert len(on_top) == 3
    assert all(p.point[0] < 9.8 - 0.2 for p in on_top), [p.point for p in on_top]
    assert not _hidden(end_on, on_top)


@pytest.mark.parametrize("name", ["bedside", "desk", "kitchen_table", "sink", "bookcase"])
def test_a_crowded_top_hides_nothing_from_the_stand_pose(name):
    arena = load_arena("leipzig_2016")
    loc = arena.locations.get(name)
    if loc is None or not loc.is_placement:
        pytest.skip(f"{name} is no placement of leipzig_2016")
    # tall bottles and small fruit, in an order that used to put the small ones behind
    on_top = _fill(arena, loc, [(0.04, 0.25), (0.035, 0.06), (0.04, 0.25), (0.03, 0.05), (0.04, 0.2)])
    assert len(on_top) >= 2
    for i, a in enumerate(on_top):
        for b in on_top[i + 1:]:
            assert math.dist(a.point, b.point) >= a.radius + b.radius + OBJECT_GAP - 1e-9
    assert not _hidden(loc, on_top)


def test_tops_of_generated_homes_take_three_objects_in_sight():
    for seed in (2, 5, 9):
        arena = generate(seed).arena
        for loc in arena.locations.values():
            if not loc.is_placement:
                continue
            on_top = _fill(arena, loc, [(0.04, 0.2), (0.035, 0.06), (0.04, 0.2)])
            assert on_top, (seed, loc.name)
            assert not _hidden(loc, on_top), (seed, loc.name)


def test_a_small_object_behind_a_tall_one_counts_as_hidden():
    loc = load_arena("leipzig_2016").locations["kitchen_table"]
    eye = camera.eye(loc.stand_pose)
    ahead = (loc.center[0] + 0.3 * (eye[0] - loc.center[0]) / math.dist(eye[:2], loc.center),
             loc.center[1] + 0.3 * (eye[1] - loc.center[1]) / math.dist(eye[:2], loc.center))
    tall = OnTop(ahead, 0.04, 0.3)
    assert _hides(eye, loc.center, loc.height + 0.03, tall, loc.height)
    assert not _hides(eye, loc.center, loc.height + 0.03, OnTop(ahead, 0.04, 0.01), loc.height)
