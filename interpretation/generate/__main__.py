"""``python -m interpretation.generate --grammar thesis|thesis-srgs|2016-cat1|2016-cat2|2016-cat3|gpsr2024
--arena A --count N --seed S [--structure NAME] [--out FILE]``: generated commands as JSONL (one
object a line). ``--truth-of FILE [--grammar G] [--arena A]``: each line of FILE (a command in
the exact wording of the grammar, ``gpsr2024`` by default: this generator's or the official
one's) read back by a strict reader of its own (``match2024`` for the 2024-2026 set,
``read_grammar`` for a grammar file): its structure and truth task list, or why it matches
none (exit status 1 when a line matched none).
``--write-cmdgen-data DIR [--arena A]``: the arena's names, rooms, locations and objects as
the official generator's data files (see ``cmdgen_data``), to draw its commands in that arena."""

from __future__ import annotations

import argparse
import json
import sys

from . import GPSR2024, GRAMMARS, generate


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m interpretation.generate",
                                     description=__doc__)
    parser.add_argument("--grammar", default=None,
                        help=f"{', '.join(GRAMMARS)}, {GPSR2024} or a grammar file (default: "
                             f"2016-cat1; with --truth-of {GPSR2024})")
    parser.add_argument("--arena", default="leipzig_2016",
                        help="a shipped arena's name or an arena file")
    parser.add_argument("--count", type=int, default=10)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--structure", help="gpsr2024: only this main structure")
    parser.add_argument("--truth-of", metavar="FILE",
                        help="read each line of FILE with the gpsr2024 strict matcher")
    parser.add_argument("--write-cmdgen-data", metavar="DIR",
                        help="write the arena's words as the official generator's data files")
    parser.add_argument("--out", help="write here instead of standard output")
    args = parser.parse_args(argv)
    from world_model.arena import ArenaError, load_arena

    if args.truth_of:
        return _truth_of(args.truth_of, args.grammar or GPSR2024, args.arena, args.out)
    if args.write_cmdgen_data:
        from .cmdgen_data import write_cmdgen_data

        try:
            for path in write_cmdgen_data(load_arena(args.arena), args.write_cmdgen_data):
                print(path)
        except (ArenaError, OSError) as exc:
            print(f"generate: {exc}", file=sys.stderr)
            return 2
        return 0
    try:
        arena = load_arena(args.arena)
        commands = generate(args.grammar or "2016-cat1", arena, args.count, args.seed,
                            structure=args.structure)
    except (ArenaError, ValueError, OSError) as exc:
        print(f"generate: {exc}", file=sys.stderr)
        return 2
    out = open(args.out, "w", encoding="utf-8") if args.out else sys.stdout
    try:
        for cmd in commands:
            out.write(json.dumps(cmd.to_dict()) + "\n")
    finally:
        if args.out:
            out.close()
    return 0


def _truth_of(path: str, grammar: str, arena_name: str, out_path: str | None) -> int:
    from world_model.arena import ArenaError, load_arena

    from . import truth_reader
    from .grammar import GrammarError
    from .match2024 import NoMatch
    from .read_grammar import NoReading

    try:
        arena = load_arena(arena_name)
        reader = truth_reader(grammar, arena)
        with open(path, encoding="utf-8") as fh:
            lines = [line.strip() for line in fh if line.strip()]
    except (ArenaError, GrammarError, ValueError, OSError) as exc:
        print(f"generate: {exc}", file=sys.stderr)
        return 2
    missed = 0
    out = open(out_path, "w", encoding="utf-8") if out_path else sys.stdout
    try:
        for line in lines:
            try:
                record = reader.read(line).to_dict()
            except (NoMatch, NoReading) as exc:
                missed += 1
                record = {"ok": False, "text": line, "reason": str(exc)}
            out.write(json.dumps(record) + "\n")
    finally:
        if out_path:
            out.close()
    return 1 if missed else 0


if __name__ == "__main__":
    sys.exit(main())
