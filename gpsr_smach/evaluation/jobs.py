"""The commands of an evaluation: generated from a grammar and an arena, with their staging."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from .config import random_seed

#: Where the generated arenas of a run are kept, under its output folder.
ARENAS_FOLDER = "arenas"


@dataclass(frozen=True)
class CommandJob:
    """One command to run: its text, its ground-truth tasks and the world it needs."""

    index: int
    text: str
    tasks: list[dict[str, Any]] = field(default_factory=list)
    #: Ground-truth staging: object -> placement, person -> place.
    objects: dict[str, str] = field(default_factory=dict)
    people: dict[str, str] = field(default_factory=dict)
    #: What the operator answers when the robot asks about a word the command left unsaid
    #: (Category III: ``room`` -> the room meant).
    answers: dict[str, str] = field(default_factory=dict)
    #: The command set's structure the line reads as (``takeObjFromPlcmt+deliverObjToMe``).
    structure: str = ""
    #: A line of a commands file no structure reads: why ("" for a line with a truth).
    unmatched: str = ""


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
                   objects=dict(cmd.objects), people=dict(cmd.people), answers=dict(cmd.answers),
                   structure=str(cmd.derivation.get("structure", "")))
        for cmd in generate(grammar, arena, count, seed)
    ]


def read_commands_file(path: Path) -> list[str]:
    """The commands of a file: one a line, blank lines and ``#`` comments left out. Raises
    OSError when it cannot be read, ValueError when it holds no command."""
    lines = [line.strip() for line in path.read_text(encoding="utf-8").splitlines()]
    commands = [line for line in lines if line and not line.startswith("#")]
    if not commands:
        raise ValueError(f"{path} holds no command")
    return commands


def jobs_from_file(path: Path, grammar: str, arena_name: str) -> list[CommandJob]:
    """A job per line of a commands file in the generators' wording, with no truth of its own:
    each line's truth comes from the grammar's strict reader (``python -m
    interpretation.generate --truth-of``), never from the interpreter; its staging from that
    truth. A line the reader cannot match keeps why, and is neither staged nor run."""
    from interpretation.generate import truth_reader
    from interpretation.generate.truth import staging_of
    from world_model.arena import load_arena

    arena = load_arena(arena_name)
    reader = truth_reader(grammar, arena)
    jobs = []
    for index, line in enumerate(read_commands_file(path)):
        try:
            reading = reader.read(line)
        except ValueError as exc:
            jobs.append(CommandJob(index=index, text=line, unmatched=str(exc)))
            continue
        staging = staging_of(reading.tasks, arena)
        jobs.append(CommandJob(index=index, text=line, tasks=reading.tasks.to_list(),
                               objects=dict(staging.objects), people=dict(staging.people),
                               structure=reading.structure))
    return jobs


def arena_label(arena: str) -> str:
    """A short name for an arena argument, fit for a folder: ``random:3`` -> ``random_3``,
    a file -> its stem, a shipped arena -> its name."""
    seed = random_seed(arena)
    if seed is not None:
        return f"random_{seed}"
    return Path(arena).stem if arena.endswith((".yaml", ".yml")) else arena


def arena_file(arena: str, folder: Path) -> str:
    """What to load for an arena argument: for ``random:N`` the generated home of seed N,
    written to ``folder/arenas/random_N.yaml`` (kept, so the run can be repeated from the
    file; rewritten only if its text differs) and given as an absolute path; anything else
    as it is."""
    seed = random_seed(arena)
    if seed is None:
        return arena
    from world_model.generate import generate

    text = generate(seed).text
    path = (folder / ARENAS_FOLDER / f"{arena_label(arena)}.yaml").resolve()
    if not path.exists() or path.read_text(encoding="utf-8") != text:
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(text, encoding="utf-8")
    return str(path)
