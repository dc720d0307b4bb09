"""``python -m interpretation.generate --grammar thesis|thesis-srgs|2016-cat1 --arena FILE
--count N --seed S [--out FILE]``: generated commands as JSONL (one object a line)."""

from __future__ import annotations

import argparse
import json
import sys

from . import GRAMMARS, generate


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m interpretation.generate",
                                     description=__doc__)
    parser.add_argument("--grammar", default="2016-cat1",
                        help=f"{', '.join(GRAMMARS)} or a grammar file")
    parser.add_argument("--arena", default="leipzig_2016",
                        help="a shipped arena's name or an arena file")
    parser.add_argument("--count", type=int, default=10)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--out", help="write here instead of standard output")
    args = parser.parse_args(argv)
    from world_model.arena import ArenaError, load_arena

    try:
        arena = load_arena(args.arena)
        commands = generate(args.grammar, arena, args.count, args.seed)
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


if __name__ == "__main__":
    sys.exit(main())
