"""The grid and A* planner on their own (no pybullet, no ROS)."""

from __future__ import annotations

from sim_bridge.planner import Obstacle, OccupancyGrid, path_length, wall_segments

SQUARE_ROOMS = [((0, 0), (4, 0), (4, 4), (0, 4)), ((4, 0), (8, 0), (8, 4), (4, 4))]


def grid_with(doors, obstacles=()):
    grid = OccupancyGrid.empty((-1, -1, 9, 5))
    grid.add_segments(wall_segments(SQUARE_ROOMS, doors))
    for ob in obstacles:
        grid.add_obstacle(ob)
    return grid


def test_door_cuts_a_gap_in_the_shared_wall():
    segs = wall_segments(SQUARE_ROOMS, [((4.0, 2.0), 1.0)])
    on_shared = [s for s in segs if s[0][0] == 4.0 and s[1][0] == 4.0]
    covered = sum(abs(b[1] - a[1]) for a, b in on_shared)
    assert covered == 2 * (4.0 - 1.0)  # the wall appears in both rooms, less the gap each time


def test_path_goes_through_the_door_and_is_smoothed():
    grid = grid_with([((4.0, 2.0), 1.0)])
    path = grid.astar((1.0, 1.0), (7.0, 3.0), 0.3)
    assert path is not None
    assert path[0] == (1.0, 1.0) and path[-1] == (7.0, 3.0)
    assert len(path) <= 5
    assert any(abs(p[0] - 4.0) < 0.6 and 1.5 < p[1] < 2.5 for p in path[1:-1])
    assert all(grid.line_free(a, b, 0.3) for a, b in zip(path, path[1:], strict=False))
    assert 6.0 < path_length(path) < 8.0


def test_no_door_no_path():
    grid = grid_with([])
    assert grid.astar((1.0, 1.0), (7.0, 3.0), 0.3) is None


def test_an_obstacle_in_the_door_blocks_it():
    grid = grid_with([((4.0, 2.0), 1.0)], [Obstacle.box("box", (4.0, 2.0), (0.6, 1.2))])
    assert grid.astar((1.0, 1.0), (7.0, 3.0), 0.3) is None


def test_nearest_free_moves_a_goal_out_of_furniture():
    grid = grid_with([], [Obstacle.box("table", (2.0, 2.0), (1.0, 1.0))])
    assert not grid.is_free((2.0, 2.0), 0.3)
    spot = grid.nearest_free((2.0, 2.0), 0.3, 1.5)
    assert spot is not None and grid.is_free(spot, 0.3)
