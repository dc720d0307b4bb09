"""Draws a whole home from a seed and keeps the first draw that passes the project's checks:
`parse_arena` (the loader and validator) and `reach.examine` (every place reachable from the
start through the doors). A draw that fails is thrown away and the next one drawn from the
same `random.Random(seed)`, a bounded number of times, so a seed always gives the same file;
people whose standing spot alone would cut a way off are left out of the home instead.

The trash bin is added last, to a draw that passed, at the first place (no random draw: in the
kitchen, else another room) clear of everything the home has where it still passes
(`furniture.trash_bin_places`); so the rest of a home is the one drawn without a bin, and only
a draw with no place for the bin is drawn anew.
"""

from __future__ import annotations

import random
from dataclasses import dataclass

from world_model.arena import Arena, ArenaError, parse_arena
from world_model.generate.emit import emit
from world_model.generate.furniture import Layout, furnish, trash_bin_places
from world_model.generate.population import Population, populate, vocabulary
from world_model.generate.reach import examine
from world_model.generate.rooms import MAX_ROOMS, MIN_ROOMS, FloorPlan, plan_floor

#: Draws tried before a seed is given up on; furniture drawn anew this often per floor plan.
MAX_DRAWS = 40
FURNISH_TRIES = 4
#: Places for the trash bin checked (loader and reach check) before the draw is given up.
BIN_TRIES = 8


class GenerationError(RuntimeError):
    """No draw of a seed passed the checks (names the seed and the last problems)."""


@dataclass(frozen=True)
class GeneratedArena:
    """A generated arena file's text, the arena it loads as, and how many draws it took."""

    text: str
    arena: Arena
    draws: int


def arena_name(seed: int, rooms: int | None = None) -> str:
    """The name a generated arena goes by: `random_<seed>` (`random_<seed>_<K>rooms` with a
    fixed room count)."""
    return f"random_{seed}" if rooms is None else f"random_{seed}_{rooms}rooms"


def generate(seed: int, rooms: int | None = None) -> GeneratedArena:
    """The home of `seed` with `rooms` rooms (default: drawn, 3 to 7). Raises `ValueError` for
    a room count out of range, `GenerationError` if no draw passes the checks."""
    if rooms is not None and not MIN_ROOMS <= rooms <= MAX_ROOMS:
        raise ValueError(f"--rooms must be {MIN_ROOMS} to {MAX_ROOMS}, got {rooms}")
    rng = random.Random(seed)
    drawn = rng.randint(MIN_ROOMS, MAX_ROOMS)
    count = drawn if rooms is None else rooms
    name = arena_name(seed, rooms)
    command = f"python -m world_model.generate --seed {seed}" + ("" if rooms is None else f" --rooms {rooms}")
    words = vocabulary()
    last: list[str] = []
    for draw in range(1, MAX_DRAWS + 1):
        plan = plan_floor(rng, count)
        if plan is None:
            last = ["the floor plan did not work out"]
            continue
        layout = next((f for f in (furnish(rng, plan) for _ in range(FURNISH_TRIES)) if f is not None), None)
        if layout is None:
            last = ["the furniture did not fit"]
            continue
        population = populate(rng, plan, layout, words)
        if population is None:
            last = ["no room left for the people"]
            continue
        text = emit(name, command, plan, layout, population)
        try:
            arena = parse_arena(text, f"{name}.yaml")
        except ArenaError as exc:
            last = exc.problems
            continue
        found = examine(arena)
        if not found.missing and found.blocking:
            # people whose spot would cut a way off stay out of this home: one try without them
            population.people = [p for p in population.people if p.name not in found.blocking]
            text = emit(name, command, plan, layout, population)
            arena = parse_arena(text, f"{name}.yaml")
            found = examine(arena)
        last = found.problems
        if last:
            continue
        home = _with_bin(name, command, plan, layout, population)
        if isinstance(home, GeneratedArena):
            return GeneratedArena(home.text, home.arena, draw)
        last = home
    raise GenerationError(f"seed {seed}: no home of {count} rooms passed the checks in {MAX_DRAWS} draws; "
                          f"the last: {'; '.join(last[:5])}")


def _with_bin(name: str, command: str, plan: FloorPlan, layout: Layout,
              population: Population) -> GeneratedArena | list[str]:
    """The home with its trash bin at the first of `BIN_TRIES` places where it passes the
    loader and the reach check (`draws` not set), or the last problems found."""
    spots = [p.pose.point for p in population.people] + [population.operator.point, population.waiting.point]
    last = ["no place for the trash bin"]
    for _, bin_piece in zip(range(BIN_TRIES), trash_bin_places(plan, layout, spots), strict=False):
        text = emit(name, command, plan, Layout([*layout.pieces, bin_piece], layout.room_stands), population)
        try:
            arena = parse_arena(text, f"{name}.yaml")
        except ArenaError as exc:
            last = exc.problems
            continue
        last = examine(arena).problems
        if not last:
            return GeneratedArena(text, arena, 0)
    return last
