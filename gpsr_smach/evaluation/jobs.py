"""The commands of an evaluation: generated from a grammar and an arena, with their staging."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any


@dataclass(frozen=True)
class CommandJob:
    """One command to run: its text, its ground-truth tasks and the world it needs."""

    index: int
    text: str
    tasks: list[dict[str, Any]] = field(default_factory=list)
    #: Ground-truth staging: object -> placement, person -> place.
    objects: dict[str, str] = field(default_factory=dict)
    people: dict[str, str] = field(default_factory=dict)


def generate_jobs(grammar: str, arena_name: str, count: int, seed: int) -> list[CommandJob]:
    """``count`` commands from the interpretation generator; the same seed, the same list.

    Raises ``world_model.arena.ArenaError`` for a bad arena and ``ValueError`` for a
    grammar the generator cannot expand.
    """
    from interpretation.generate import generate
    from world_model.arena import load_arena

    arena = load_arena(arena_name)
    return [
        CommandJob(index=cmd.index, text=cmd.text, tasks=cmd.tasks.to_list(),
                   objects=dict(cmd.objects), people=dict(cmd.people))
        for cmd in generate(grammar, arena, count, seed)
    ]
