"""``python -m interpretation.actions [--check]``: rewrite (or check) ACTION_TYPES.md's table."""

from __future__ import annotations

import sys

from .doc import DOC_PATH, with_table


def main(argv: list[str]) -> int:
    page = DOC_PATH.read_text(encoding="utf-8")
    wanted = with_table(page)
    if "--check" in argv:
        if page != wanted:
            print(f"{DOC_PATH} is out of date: run python -m interpretation.actions", file=sys.stderr)
            return 1
        return 0
    if page != wanted:
        DOC_PATH.write_text(wanted, encoding="utf-8")
        print(f"wrote {DOC_PATH}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
