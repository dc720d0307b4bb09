"""`scripts/replay FILE`: show a trace — in the rerun viewer where there is a display,
else as a readable timeline; ``--json`` for programs, ``--check`` to verify the file.

Exit status: 0 on success; 1 when the file cannot be read or `--check` finds a
problem; 2 for bad usage. The viewer runs like the verifier, with a temporary
HOME and analytics disabled.
"""

from __future__ import annotations

import argparse
import os
import subprocess
import sys
from collections.abc import Sequence

from gpsr_smach.tracing.reader import TraceReadError, read_trace
from gpsr_smach.tracing.timeline import format_jsonl, format_timeline
from gpsr_smach.tracing.verify import check_trace, rerun_cli, sandboxed_env


def has_display(env: dict[str, str] | os._Environ[str] = os.environ) -> bool:
    """Whether a graphical display is available (X11 or Wayland)."""
    return bool(env.get("DISPLAY") or env.get("WAYLAND_DISPLAY"))


def open_viewer(path: str) -> int:
    """Open `path` in the rerun viewer and wait for it to be closed."""
    cli = rerun_cli()
    if cli is None:
        print("replay: the rerun CLI is not installed; showing the timeline", file=sys.stderr)
        return -1
    with sandboxed_env() as env:
        return subprocess.call([cli, path], env=env)


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="scripts/replay",
        description="Show a GPSR execution trace (.rrd): the rerun viewer where there is a "
                    "display, else a readable timeline.")
    parser.add_argument("file", help="the .rrd trace")
    mode = parser.add_mutually_exclusive_group()
    mode.add_argument("--json", action="store_true",
                      help="print JSON lines: the run header, then one object per event")
    mode.add_argument("--check", action="store_true",
                      help="verify the file (rerun rrd verify) and its entity paths; exit 1 if bad")
    mode.add_argument("--text", action="store_true",
                      help="print the timeline even where there is a display")
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    args = _parser().parse_args(argv)
    if args.check:
        result = check_trace(args.file)
        if result.ok:
            print(f"OK {args.file}: rerun verify passed, {result.events} events, "
                  f"{len(result.entity_paths)} entity paths, all documented")
            return 0
        for problem in result.problems:
            print(f"FAIL {args.file}: {problem}", file=sys.stderr)
        return 1
    if not os.path.isfile(args.file):
        print(f"replay: {args.file}: no such file", file=sys.stderr)
        return 1
    if not (args.json or args.text) and has_display():
        status = open_viewer(args.file)
        if status >= 0:
            return status
    try:
        trace = read_trace(args.file)
    except TraceReadError as exc:
        print(f"replay: {exc}", file=sys.stderr)
        return 1
    try:
        sys.stdout.write(format_jsonl(trace) if args.json else format_timeline(trace))
        sys.stdout.flush()
    except BrokenPipeError:  # `scripts/replay FILE | head`
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
    return 0


if __name__ == "__main__":
    sys.exit(main())
