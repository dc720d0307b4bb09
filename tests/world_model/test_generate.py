"""Random homes (`python -m world_model.generate`): every seed gives an arena the loader accepts
and a robot can drive (the arena tests' occupancy grid and the simulator's own planner grid),
the same seed the same bytes, the words those of the shipped arena, the furniture clear of the
doors, and the command line writes the file."""

from __future__ import annotations

import ast
import functools
import math
import os
import subprocess
import sys
from collections import deque
from pathlib import Path

import pytest

from world_model.arena import Arena, load_arena
from world_model.floorplan import OccupancyGrid
from world_model.generate import GeneratedArena, arena_name, generate
from world_model.generate.__main__ import main
from world_model.generate.furniture import KINDS
from world_model.generate.reach import obstacles_in_scene, occupancy_grid, places, unreachable
from world_model.geometry import (
    convex_overlap,
    distance_to_outline,
    distance_to_polygon,
    segment_distance,
)

SEEDS = range(1, 21)
PACKAGE = Path(__file__).resolve().parents[2] / "world_model" / "generate"


@functools.cache
def made(seed: int, rooms: int | None = None) -> GeneratedArena:
    return generate(seed, rooms)


def _sim_reachable(arena: Arena) -> tuple[list[str], object]:
    """What the simulator's planner cannot reach from the start: its static grid
    (`sim_bridge.occupancy.static_grid`: walls with door gaps, furniture) with the present
    people and the operator, free for the robot's plan radius, flooded with A*'s moves (8
    neighbours, no corner cutting)."""
    from sim_bridge.occupancy import PLAN_MARGIN, static_grid
    from sim_bridge.planner import Obstacle
    from sim_bridge.scene import PERSON_RADIUS

    grid = static_grid(arena).with_obstacles([Obstacle.disc(str(i), pose.point, PERSON_RADIUS)
                                              for i, pose in enumerate(obstacles_in_scene(arena))])
    radius = arena.robot_radius + PLAN_MARGIN
    free = grid.distance >= radius
    nx, ny = grid.shape
    start = grid.cell(arena.robot_start.point)
    seen = {start} if free[start] else set()
    queue = deque(seen)
    while queue:
        i, j = queue.popleft()
        for di in (-1, 0, 1):
            for dj in (-1, 0, 1):
                n = (i + di, j + dj)
                if n in seen or not (0 <= n[0] < nx and 0 <= n[1] < ny) or not free[n]:
                    continue
                if di and dj and not (free[i, j + dj] and free[i + di, j]):
                    continue
                seen.add(n)
                queue.append(n)
    missing = [what for what, pose in places(arena).items()
               if not grid.is_free(pose.point, radius) or grid.cell(pose.point) not in seen]
    return missing, grid


@pytest.mark.parametrize("seed", SEEDS)
def test_generated_arena_loads_and_is_driveable(seed: int, tmp_path: Path) -> None:
    text = made(seed).text
    path = tmp_path / f"{arena_name(seed)}.yaml"
    path.write_text(text, encoding="utf-8")
    arena = load_arena(path)
    assert arena.name == arena_name(seed)
    assert 3 <= len(arena.rooms) <= 7
    assert arena.room_at(arena.robot_start.point) is None            # starts outside
    assert arena.doors[arena.entrance_door].is_entrance
    # the shipped arenas' layout test: furniture apart, stand poses free and facing it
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
    # reachable on the arena tests' grid (at the robot radius and at the generator's margin) ...
    grid = occupancy_grid(arena, people=obstacles_in_scene(arena))
    reached = grid.reachable_from(arena.robot_start.point)
    assert [what for what, pose in places(arena).items() if grid.cell_of(pose.point) not in reached] == []
    closed = occupancy_grid(arena, people=obstacles_in_scene(arena), closed_doors=[arena.entrance_door])
    assert closed.cell_of(arena.waiting_pose.point) not in closed.reachable_from(arena.robot_start.point)
    # ... and on the simulator's planner grid, at its plan radius
    missing, _ = _sim_reachable(arena)
    assert missing == []


def test_the_simulator_planner_finds_the_paths() -> None:
    arena = made(1).arena
    _, grid = _sim_reachable(arena)
    from sim_bridge.occupancy import PLAN_MARGIN
    radius = arena.robot_radius + PLAN_MARGIN
    for pose in (arena.waiting_pose, *(loc.stand_pose for loc in list(arena.locations.values())[:3])):
        assert grid.astar(arena.robot_start.point, pose.point, radius) is not None  # type: ignore[attr-defined]


@pytest.mark.parametrize(("arena", "kwargs"), [
    ("leipzig_2016", {}),
    ("generated", {"resolution": 0.2, "clearance": 0.35}),
    ("generated", {"resolution": 0.2, "closed_doors": ["entrance"], "margin": 1.0}),
])
def test_the_fast_grid_is_the_floorplan_grid(arena: str, kwargs: dict) -> None:
    """The generator's grid is `OccupancyGrid.from_arena`'s, cell for cell (the slow original
    at a coarser resolution for the generated home, to keep the test quick)."""
    a = load_arena(arena) if arena != "generated" else made(2).arena
    people = obstacles_in_scene(a)
    assert occupancy_grid(a, people=people, **kwargs) == OccupancyGrid.from_arena(a, people=people, **kwargs)


def test_same_seed_same_text_other_seed_other_home() -> None:
    assert generate(5).text == made(5).text
    outlines = {tuple(tuple(r.outline) for r in made(s).arena.rooms.values()) for s in SEEDS}
    assert len(outlines) == len(SEEDS)
    assert len({made(s).text for s in SEEDS}) == len(SEEDS)
    counts = {len(made(s).arena.rooms) for s in SEEDS}
    assert counts <= set(range(3, 8)) and len(counts) >= 3


@pytest.mark.parametrize("rooms", range(3, 8))
def test_rooms_fixes_the_room_count(rooms: int) -> None:
    arena = made(4, rooms).arena
    assert len(arena.rooms) == rooms
    assert arena.name == f"random_4_{rooms}rooms"
    assert unreachable(arena) == []


def test_the_words_are_the_shipped_arena_s(leipzig: Arena) -> None:
    for seed in (1, 2, 3):
        arena = made(seed).arena
        assert set(arena.objects) <= set(leipzig.objects)
        assert set(arena.categories) == set(leipzig.categories)
        assert set(arena.people) <= set(leipzig.people)
        assert arena.questions == leipzig.questions
        assert {c: (cat.singular, cat.plural) for c, cat in arena.categories.items()} == \
            {c: (cat.singular, cat.plural) for c, cat in leipzig.categories.items()}
        assert arena.trash_bin == "trash_bin" and arena.locations["trash_bin"].manipulable
        assert all(o.start != "trash_bin" for o in arena.objects.values())
        assert "trash_bin" not in {c.default_location for c in arena.categories.values()}
        assert arena.robot_facts == leipzig.robot_facts
        assert set(arena.locations) <= set(KINDS)
        for name, person in arena.people.items():
            assert person.gender == leipzig.people[name].gender
        for room in arena.rooms:   # every room has somewhere to put an object
            assert any(loc.room == room and loc.manipulable for loc in arena.placements.values()), room
        assert any(p.gesture == "waving" and p.present for p in arena.people.values())
        # one absent person sits and one lies (unless the home had no room for them)
        postures = [p.posture for p in arena.people.values() if not p.present]
        assert postures.count("sitting") <= 1 and postures.count("lying") <= 1
        assert "sitting" in postures or "lying" in postures
        assert all(p.posture == "standing" for p in arena.people.values() if p.present)
        for name, person in arena.people.items():
            assert person.clothes == leipzig.people[name].clothes


def test_generated_commands_are_understood() -> None:
    from interpretation.generate import generate as commands
    from interpretation.interpreter import Interpreter

    for seed in (3, 6):
        arena = made(seed).arena
        interpreter = Interpreter(arena)
        for grammar in ("thesis", "2016-cat1"):
            wrong = []
            for cmd in commands(grammar, arena, 40, seed):
                result = interpreter.interpret(cmd.text)
                got = result.tasks.compact() if result.ok else result.reason
                if got != cmd.tasks.compact():
                    wrong.append((cmd.text, got))
            assert wrong == [], (seed, grammar)


def _wall_direction(arena: Arena, point: tuple[float, float]) -> tuple[float, float]:
    best = (math.inf, (1.0, 0.0))
    for room in arena.rooms.values():
        pts = room.outline
        for i in range(len(pts)):
            a, b = pts[i], pts[(i + 1) % len(pts)]
            d = segment_distance(point, a, b)
            if d < best[0]:
                length = math.dist(a, b)
                best = (d, ((b[0] - a[0]) / length, (b[1] - a[1]) / length))
    return best[1]


def test_furniture_keeps_off_the_doors_and_walls() -> None:
    for seed in SEEDS:
        arena = made(seed).arena
        for door in arena.doors.values():
            ux, uy = _wall_direction(arena, door.center)
            half, deep = door.width / 2 + 0.15, 1.0     # the leaf swung either way, and a margin
            cx, cy = door.center
            opening = tuple((cx + ux * a - uy * b, cy + uy * a + ux * b)
                            for a, b in ((-half, -deep), (half, -deep), (half, deep), (-half, deep)))
            for loc in arena.locations.values():
                assert not convex_overlap(loc.footprint, opening), (seed, door.name, loc.name)
        for loc in arena.locations.values():
            room = arena.rooms[loc.room]
            assert min(distance_to_outline(room.outline, c) for c in loc.footprint) >= 0.05


def test_furniture_sizes_vary() -> None:
    pieces = [loc for s in SEEDS for loc in made(s).arena.locations.values()]
    assert len({loc.height for loc in pieces}) >= 20
    assert max(loc.height for loc in pieces) >= 1.7 and min(loc.height for loc in pieces) <= 0.45
    assert any(loc.is_placement and loc.is_beacon for loc in pieces)


def test_the_command_line_writes_the_file(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "homes" / "one.yaml"
    assert main(["--seed", "3", "--out", str(out)]) == 0
    assert out.read_text(encoding="utf-8") == made(3).text
    assert load_arena(out).name == "random_3"
    assert main(["--seed", "3"]) == 0
    assert capsys.readouterr().out == made(3).text
    assert main(["--seed", "4", "--rooms", "5", "--out", str(out)]) == 0
    assert len(load_arena(out).rooms) == 5


def test_the_same_bytes_in_another_process() -> None:
    """No hash order or global random state leaks into the file."""
    env = {**os.environ, "PYTHONHASHSEED": "12345"}
    proc = subprocess.run([sys.executable, "-m", "world_model.generate", "--seed", "3"], capture_output=True,
                          text=True, timeout=600, cwd=PACKAGE.parents[1], env=env)
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout == made(3).text


@pytest.mark.parametrize(("argv", "message"), [
    (["--seed", "1", "--rooms", "9"], "must be 3 to 7"),
    (["--seed", "x"], "not a whole number"),
    (["--seed", "-1"], "must not be negative"),
    ([], "--seed"),
])
def test_bad_arguments(argv: list[str], message: str, capsys: pytest.CaptureFixture[str]) -> None:
    with pytest.raises(SystemExit) as exc:
        main(argv)
    assert exc.value.code == 2
    assert message in capsys.readouterr().err


def test_the_generator_imports_only_world_model_stdlib_and_yaml() -> None:
    allowed = {"world_model", "yaml", "__future__"} | set(sys.stdlib_module_names)
    for path in sorted(PACKAGE.glob("*.py")):
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            names = [a.name for a in node.names] if isinstance(node, ast.Import) else \
                [node.module] if isinstance(node, ast.ImportFrom) and node.level == 0 and node.module else []
            for name in names:
                assert name.split(".")[0] in allowed, (path.name, name)
        text = path.read_text(encoding="utf-8")
        assert "random.seed" not in text and "random.random()" not in text, path.name
