"""``python -m world_model.arena FILE [FILE ...]``: check arena files the way the tests do.

Each file is loaded (`load_arena`: every problem of the file) and, if it loads, checked for
reachability (`world_model.generate.reach.examine`: every place reachable for the robot). A
file passes when both find nothing; the exit status is 1 if any file fails, so a judge can run
it on an arena before handing it in.
"""

from __future__ import annotations

import argparse
import sys

from world_model.arena.loader import load_arena
from world_model.arena.validate import ArenaError


def check(name: str) -> list[str]:
    """Every problem of one arena file or shipped arena: the loader's, else the reach check's."""
    # imported here: the reach check builds on this package, which must not import it back
    from world_model.generate.reach import unreachable

    try:
        arena = load_arena(name)
    except ArenaError as exc:
        return [f"{exc.source}: {p}" for p in exc.problems]
    return [f"{arena.source}: reach check: {p}" for p in unreachable(arena)]


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m world_model.arena",
                                     description="Load arena files and check that the robot can reach every place.")
    parser.add_argument("arenas", nargs="+", metavar="FILE", help="an arena file, or a shipped arena's name")
    args = parser.parse_args(argv)
    failed = False
    for name in args.arenas:
        problems = check(name)
        failed = failed or bool(problems)
        print("\n".join(problems) if problems else f"{name}: ok")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
