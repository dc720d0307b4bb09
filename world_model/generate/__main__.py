"""``python -m world_model.generate --seed N [--rooms K] [--out FILE]``: a random home's arena
file (standard output without ``--out``)."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from world_model.generate import MAX_ROOMS, MIN_ROOMS, GenerationError, generate


def _rooms(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not a whole number: {text!r}") from None
    if not MIN_ROOMS <= value <= MAX_ROOMS:
        raise argparse.ArgumentTypeError(f"must be {MIN_ROOMS} to {MAX_ROOMS}, got {value}")
    return value


def _seed(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not a whole number: {text!r}") from None
    if value < 0:
        raise argparse.ArgumentTypeError(f"must not be negative, got {value}")
    return value


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m world_model.generate",
                                     description="Write a random home as an arena file.")
    parser.add_argument("--seed", type=_seed, required=True, metavar="N",
                        help="the seed: the same seed, the same file")
    parser.add_argument("--rooms", type=_rooms, default=None, metavar="K",
                        help=f"how many rooms, corridor included ({MIN_ROOMS}-{MAX_ROOMS}; default: drawn)")
    parser.add_argument("--out", type=Path, default=None, metavar="FILE",
                        help="write here instead of standard output")
    args = parser.parse_args(argv)
    try:
        made = generate(args.seed, args.rooms)
    except GenerationError as exc:
        print(f"generate: {exc}", file=sys.stderr)
        return 1
    if args.out is None:
        sys.stdout.write(made.text)
        return 0
    try:
        args.out.parent.mkdir(parents=True, exist_ok=True)
        args.out.write_text(made.text, encoding="utf-8")
    except OSError as exc:
        print(f"generate: cannot write {args.out}: {exc}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
