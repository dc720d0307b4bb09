"""The evaluation's settings and the command line that sets them (``scripts/evaluate``)."""

from __future__ import annotations

import argparse
import os
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from world_model.skills import DEFAULT_ATTEMPTS
from world_model.thesis_rates import PROFILES

GRAMMARS = ("thesis", "2016-cat1", "2016-cat2", "2016-cat3", "gpsr2024")
RECOVERY_CHOICES = ("on", "off", "both")
RUNNERS = ("ros", "fake")

#: ROS domain ids workers may claim, unless --domains or GPSR_EVAL_DOMAINS says otherwise
#: (the same range and lock files as scripts/_ros_env.sh).
DEFAULT_DOMAINS = (10, 100)
DEFAULT_ARENA = "leipzig_2016"
#: ``--arena random:N``: the home ``python -m world_model.generate --seed N`` draws.
RANDOM_ARENA = "random:"


@dataclass(frozen=True)
class EvaluationConfig:
    """Everything one evaluation run needs to be repeated."""

    commands: int = 100
    grammar: str = "thesis"
    arena: str = DEFAULT_ARENA
    profile: str = "thesis_sim"
    recovery: str = "both"
    seed: int = 0
    workers: int = 2
    out: Path = Path("evaluation-results")
    #: Wall-clock cap of one command (staging excluded), seconds.
    command_timeout_s: float = 30.0
    #: Wall-clock cap for a worker's nodes to come up, seconds.
    startup_timeout_s: float = 60.0
    domains: tuple[int, int] = DEFAULT_DOMAINS
    runner: str = "ros"
    progress: bool = True
    #: The attempts budget passed to the executor (DESIGN.md: 4 by default).
    attempts: int = DEFAULT_ATTEMPTS
    #: Record each executor's run to ``out/traces/`` (rerun .rrd) — off: 100 commands' traces
    #: are not what an evaluation is for, but a check of the counts against them is.
    traces: bool = False
    #: ``--arenas``: run the same command set in each of these arenas (empty: just ``arena``).
    arenas: tuple[str, ...] = ()
    #: ``--commands-file``: run these lines (the generators' wording, truth from the
    #: grammar's strict reader) instead of generated commands; None: generate.
    commands_file: Path | None = None

    @property
    def recovery_modes(self) -> tuple[bool, ...]:
        """The recovery settings to run, "on" first."""
        return {"on": (True,), "off": (False,), "both": (True, False)}[self.recovery]

    def command_line(self) -> str:
        """The ``scripts/evaluate`` command that repeats this run (output folder included)."""
        where = f"--arenas {format_arena_list(self.arenas)}" if self.arenas else f"--arena {self.arena}"
        source = f"--commands-file {self.commands_file}" if self.commands_file else f"--commands {self.commands}"
        parts = [
            "scripts/evaluate", source, f"--grammar {self.grammar}",
            where, f"--profile {self.profile}", f"--recovery {self.recovery}",
            f"--seed {self.seed}", f"--workers {self.workers}", f"--out {self.out}",
        ]
        if self.runner != "ros":
            parts.append(f"--runner {self.runner}")
        return " ".join(parts)


def _bounded(kind: Callable[[str], float], low: float, strict: bool, what: str,
             bound: str = "") -> Callable[[str], Any]:
    """An argparse type: a number of `kind` at least (or, if `strict`, more than) `low`;
    `bound` words the limit in the error ("must <bound>")."""
    bound = bound or (f"be more than {low:g}" if strict else f"be at least {low:g}")

    def parse(text: str) -> Any:
        try:
            value = kind(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"not {what}: {text!r}") from None
        if value < low or (strict and value == low):
            raise argparse.ArgumentTypeError(f"must {bound}, got {value}")
        return value
    return parse


_positive_int = _bounded(int, 1, False, "a whole number")
_seed = _bounded(int, 0, False, "a whole number", bound="not be negative")
_positive_float = _bounded(float, 0, True, "a number")


def parse_domains(text: str) -> tuple[int, int]:
    """``"LO-HI"`` -> (LO, HI), both ROS domain ids (0..232), LO <= HI."""
    try:
        lo_text, hi_text = text.split("-", 1)
        lo, hi = int(lo_text), int(hi_text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected LO-HI (like 50-59), got {text!r}") from None
    if not 0 <= lo <= hi <= 232:
        raise argparse.ArgumentTypeError(f"domain ids must satisfy 0 <= LO <= HI <= 232, got {text!r}")
    return lo, hi


def random_seed(arena: str) -> int | None:
    """N of a ``random:N`` arena argument (None for a name or a file)."""
    if not arena.startswith(RANDOM_ARENA):
        return None
    return int(arena[len(RANDOM_ARENA):])


def parse_arena(text: str) -> str:
    """An ``--arena`` value: a shipped arena's name, a file, or ``random:N`` (N a seed)."""
    text = text.strip()
    if not text:
        raise argparse.ArgumentTypeError("expected an arena name, a file or random:N, got nothing")
    if text.startswith(RANDOM_ARENA):
        seed = text[len(RANDOM_ARENA):]
        if not seed.isdigit():
            raise argparse.ArgumentTypeError(
                f"expected random:N with N a whole number (the generator's seed), got {text!r}")
        return f"{RANDOM_ARENA}{int(seed)}"
    return text


def parse_arena_list(text: str) -> tuple[str, ...]:
    """An ``--arenas`` value: names, files and ``random:N`` separated by commas, where
    ``random:LO-HI`` stands for random:LO, ..., random:HI; none twice."""
    out: list[str] = []
    for item in text.split(","):
        item = item.strip()
        seeds = item[len(RANDOM_ARENA):] if item.startswith(RANDOM_ARENA) else ""
        if "-" in seeds:
            lo, _, hi = seeds.partition("-")
            if not (lo.isdigit() and hi.isdigit()):
                raise argparse.ArgumentTypeError(
                    f"expected random:LO-HI with whole numbers (like random:1-10), got {item!r}")
            if int(lo) > int(hi):
                raise argparse.ArgumentTypeError(f"{item}: the range must run upwards (LO <= HI)")
            out += [f"{RANDOM_ARENA}{n}" for n in range(int(lo), int(hi) + 1)]
        else:
            out.append(parse_arena(item))
    twice = sorted({a for a in out if out.count(a) > 1})
    if twice:
        raise argparse.ArgumentTypeError(f"arena(s) listed twice: {', '.join(twice)}")
    return tuple(out)


def format_arena_list(arenas: tuple[str, ...]) -> str:
    """``--arenas``'s text for a list: runs of consecutive random seeds as random:LO-HI."""
    parts: list[str] = []
    run: list[int] = []

    def flush() -> None:
        if run:
            parts.append(f"{RANDOM_ARENA}{run[0]}" if len(run) == 1 else f"{RANDOM_ARENA}{run[0]}-{run[-1]}")
            run.clear()
    for arena in arenas:
        seed = random_seed(arena)
        if seed is not None and (not run or seed == run[-1] + 1):
            run.append(seed)
            continue
        flush()
        if seed is not None:
            run.append(seed)
        else:
            parts.append(arena)
    flush()
    return ",".join(parts)


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="scripts/evaluate",
        description="Run generated GPSR commands end to end in simulation and count per-skill "
                    "attempts in the layout of the thesis's table 5-14.",
    )
    parser.add_argument("--commands", type=_positive_int, default=100, metavar="N",
                        help="how many generated commands (default 100)")
    parser.add_argument("--grammar", choices=GRAMMARS, default=None,
                        help="the generator's grammar (default thesis; with --commands-file the "
                             "grammar whose strict reader gives each line's truth, default gpsr2024)")
    parser.add_argument("--commands-file", type=Path, default=None, metavar="FILE",
                        help="run the commands of FILE (one a line, in the generators' wording, "
                             "e.g. the official generator's) instead of generated ones: each "
                             "line's truth comes from python -m interpretation.generate --truth-of")
    parser.add_argument("--arena", type=parse_arena, default=None, metavar="FILE",
                        help="an arena file, a shipped arena's name, or random:N (the home "
                             "python -m world_model.generate --seed N draws, kept in "
                             "DIR/arenas/) (default leipzig_2016)")
    parser.add_argument("--arenas", type=parse_arena_list, default=(), metavar="LIST",
                        help="run the same commands in each of these arenas (comma-separated "
                             "names, files, random:N, random:LO-HI) and report across them")
    parser.add_argument("--profile", choices=PROFILES, default="thesis_sim",
                        help="the simulator's fault profile (default thesis_sim)")
    parser.add_argument("--recovery", choices=RECOVERY_CHOICES, default="both",
                        help="the executor's recovery behaviours (default both: on, then off)")
    parser.add_argument("--seed", type=_seed, default=0, metavar="N",
                        help="seeds the generator and the simulator's faults (default 0)")
    parser.add_argument("--workers", type=_positive_int, default=2, metavar="N",
                        help="parallel workers, each with its own ROS domain, simulator and "
                             "executor (default 2)")
    parser.add_argument("--out", type=Path, default=Path("evaluation-results"), metavar="DIR",
                        help="output folder (default evaluation-results)")
    parser.add_argument("--timeout", type=_positive_float, default=30.0, metavar="S",
                        dest="command_timeout_s",
                        help="wall-clock cap of one command in seconds (default 30; commands "
                             "take about 1 s, the slowest about 4 s)")
    parser.add_argument("--attempts", type=_positive_int, default=DEFAULT_ATTEMPTS, metavar="N",
                        help="the executor's attempts budget per skill call (default %(default)s)")
    parser.add_argument("--domains", type=parse_domains, default=None, metavar="LO-HI",
                        help="ROS domain ids the workers may claim (default $GPSR_EVAL_DOMAINS "
                             "or 10-100)")
    parser.add_argument("--runner", choices=RUNNERS, default="ros",
                        help="ros: the real nodes; fake: a ROS-free stand-in (pipeline checks)")
    parser.add_argument("--no-progress", dest="progress", action="store_false",
                        help="no progress bar")
    parser.add_argument("--traces", action="store_true",
                        help="record every executor's run as a rerun trace in DIR/traces/")
    return parser


def parse_config(argv: list[str] | None = None) -> EvaluationConfig:
    """Settings from a command line; exits with status 2 and a message on bad arguments."""
    parser = build_parser()
    args = parser.parse_args(argv)
    domains = args.domains
    if domains is None:
        env = os.environ.get("GPSR_EVAL_DOMAINS", "")
        try:
            domains = parse_domains(env) if env else DEFAULT_DOMAINS
        except argparse.ArgumentTypeError as exc:
            parser.error(f"GPSR_EVAL_DOMAINS: {exc}")
    if args.commands_file is not None and args.arenas:
        parser.error("--commands-file names one arena's words: use --arena, not --arenas")
    if args.arena is not None and args.arenas:
        parser.error("--arena and --arenas exclude each other (list the one arena in --arenas)")
    if domains[1] - domains[0] + 1 < args.workers and args.runner == "ros":
        parser.error(f"--workers {args.workers} needs as many ROS domain ids, "
                     f"--domains {domains[0]}-{domains[1]} has {domains[1] - domains[0] + 1}")
    return EvaluationConfig(
        commands=args.commands,
        grammar=args.grammar or ("gpsr2024" if args.commands_file is not None else "thesis"),
        arena=args.arena or DEFAULT_ARENA, commands_file=args.commands_file,
        arenas=args.arenas, profile=args.profile,
        recovery=args.recovery, seed=args.seed, workers=args.workers, out=args.out,
        command_timeout_s=args.command_timeout_s, domains=domains, runner=args.runner,
        progress=args.progress, attempts=args.attempts, traces=args.traces,
    )
