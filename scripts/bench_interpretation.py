"""Interpretation benchmark: commands per second and per-command latency (p50/p99).

Runs the interpreter in one process over generated command sets (2015 thesis
grammar and 2016 Category I, Leipzig vocabulary). The interpreter is built
once (that compiles the phrase matcher); only interpretation is timed.
``--json`` prints one object: commands_per_second, p50_ms, p99_ms (and the
set sizes and how many commands gave exactly their ground truth).

The 2024-2026 set (``gpsr2024``, the same arena) is timed apart: gpsr2024_commands_per_second
and gpsr2024_p99_ms, and, in the same run on the same commands, the floor any spaCy-based
reading pays: a blank English tokenizer and one lower-case PhraseMatcher over the arena's
names, built once (matcher_only_per_second). The two are timed in alternating blocks of
100 commands, so a load that comes and goes weighs on both alike; gpsr2024_vs_matcher is
their ratio (absolute rates move with the machine, the ratio much less).

The 2016 Categories II and III (``cat23_...``: 2,000 commands of each grammar, the same arena)
are timed apart too: their commands chain three tasks, with vaguer words in Category III.

Reworded commands (the 2026 rule): every rewording of the sets in
``tests/interpretation/rephrased/`` is read in its set's arena; ``rephrased_exact_percent`` is
the share that gives exactly the task list of the command it rewords (``rephrased_wrong``: how
many gave another one), and ``rephrased_by`` the same by set, grammar, level and style. The
leipzig sets' rewordings mixed with as many generated commands are timed against the matcher
floor as above (``rephrased_vs_matcher``), the rewording rules' memory emptied before each
round so each rewording is rewritten anew (``rephrased_p99_ms``).
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path
from typing import Any

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

import spacy  # noqa: E402
import yaml  # noqa: E402
from spacy.matcher import PhraseMatcher  # noqa: E402

from interpretation.generate import GPSR2024, generate  # noqa: E402
from interpretation.interpreter import Interpreter  # noqa: E402
from world_model.arena import load_arena  # noqa: E402


def percentile(sorted_values: list[float], q: float) -> float:
    if not sorted_values:
        return 0.0
    k = min(len(sorted_values) - 1, max(0, round(q * (len(sorted_values) - 1))))
    return sorted_values[k]


BLOCK = 100


def floor_matcher(arena: object) -> tuple[object, object]:
    """The blank tokenizer and one PhraseMatcher (lower case) over the arena's names."""
    nlp = spacy.blank("en")
    matcher = PhraseMatcher(nlp.vocab, attr="LOWER")
    names = {n.replace("_", " ") for n in arena.all_names()} | set(arena.aliases)  # type: ignore[attr-defined]
    matcher.add("ARENA", [nlp.make_doc(n) for n in sorted(names)])
    return nlp, matcher


def against_floor(interpreter: Interpreter, arena: object, texts: list[str], rounds: int,
                  each_round: Any = None) -> tuple[list[float], float, float]:
    """Latencies, reading time and floor time of ``texts`` read in alternating blocks with
    the matcher floor (``each_round`` is called before each round)."""
    nlp, matcher = floor_matcher(arena)
    make_doc = nlp.make_doc  # type: ignore[attr-defined]
    clock = time.perf_counter
    latencies: list[float] = []
    reading = floor = 0.0
    for _ in range(rounds):
        if each_round is not None:
            each_round()
        for k in range(0, len(texts), BLOCK):
            block = texts[k:k + BLOCK]
            start = clock()
            for text in block:
                matcher(make_doc(text))  # type: ignore[operator]
            floor += clock() - start
            start = clock()
            for text in block:
                t = clock()
                interpreter.interpret(text)
                latencies.append(clock() - t)
            reading += clock() - start
    latencies.sort()
    return latencies, reading, floor


def time_2024(interpreter: Interpreter, arena: object, texts: list[str], rounds: int) -> dict[str, float]:
    """The 2024 set against the matcher floor, in alternating blocks."""
    for text in texts[:200]:  # warm-up
        interpreter.interpret(text)
    latencies, reading, floor = against_floor(interpreter, arena, texts, rounds)
    n = len(latencies)
    return {
        "gpsr2024_commands_per_second": round(n / reading, 1),
        "gpsr2024_p50_ms": round(percentile(latencies, 0.50) * 1000, 4),
        "gpsr2024_p99_ms": round(percentile(latencies, 0.99) * 1000, 4),
        "matcher_only_per_second": round(n / floor, 1),
        "gpsr2024_vs_matcher": round(floor / reading, 4),
    }


def time_set(interpreter: Interpreter, commands: list[Any], rounds: int, name: str) -> dict[str, Any]:
    """Latency and exactness of one more set of generated commands (``name_...`` figures)."""
    texts = [c.text for c in commands]
    for text in texts[:200]:
        interpreter.interpret(text)
    latencies: list[float] = []
    clock = time.perf_counter
    start = clock()
    for _ in range(rounds):
        for text in texts:
            t = clock()
            interpreter.interpret(text)
            latencies.append(clock() - t)
    total = clock() - start
    latencies.sort()
    exact = sum(1 for c in commands
                if (r := interpreter.interpret(c.text)).ok and r.tasks.compact() == c.tasks.compact())
    return {f"{name}_commands_per_second": round(len(latencies) / total, 1),
            f"{name}_p99_ms": round(percentile(latencies, 0.99) * 1000, 4),
            f"{name}_max_ms": round(latencies[-1] * 1000, 4),
            f"{name}_commands": len(texts), f"{name}_exact": exact}


REPHRASED = Path(__file__).resolve().parent.parent / "tests" / "interpretation" / "rephrased"


def rephrased_sets() -> list[tuple[str, str, dict[str, Any]]]:
    """(set name, arena, item) for every item of the rewording sets."""
    out = []
    for path in sorted(REPHRASED.glob("*.yaml")):
        data = yaml.safe_load(path.read_text(encoding="utf-8"))
        for item in data["items"]:
            out.append((path.stem, str(item.get("arena", data.get("arena"))), item))
    return out


def rephrased_exactness(sets: list[tuple[str, str, dict[str, Any]]]) -> dict[str, Any]:
    """How many rewordings give exactly their command's task list, overall and by kind."""
    readers: dict[str, Interpreter] = {}
    totals: dict[str, list[int]] = {}
    wrong = 0
    for name, arena, item in sets:
        if arena not in readers:
            path = Path(__file__).resolve().parent.parent / arena
            readers[arena] = Interpreter(load_arena(str(path) if path.suffix == ".yaml" else arena))
        for rw in item["rewordings"]:
            result = readers[arena].interpret(rw["text"])
            good = result.ok and result.tasks.compact() == item["tasks"]
            wrong += result.ok and not good
            for key in ("all", f"set:{name}", f"grammar:{item['grammar']}", f"level:{rw['level']}",
                        *(f"style:{style}" for style in rw["styles"])):
                totals.setdefault(key, [0, 0])
                totals[key][0] += good
                totals[key][1] += 1
    by = {k: round(100 * good / n, 1) for k, (good, n) in sorted(totals.items()) if k != "all"}
    good, n = totals["all"]
    return {"rephrased_commands": n, "rephrased_exact_percent": round(100 * good / n, 1),
            "rephrased_wrong": wrong, "rephrased_by": by}


def time_rephrased(interpreter: Interpreter, arena: object, reworded: list[str], generated: list[str],
                   rounds: int) -> dict[str, float]:
    """The rewordings mixed with generated commands against the matcher floor (as `time_2024`),
    each rewording rewritten anew every round."""
    mix = [t for pair in zip(reworded, generated, strict=False) for t in pair]
    latencies, reading, floor = against_floor(interpreter, arena, mix, rounds,
                                              each_round=interpreter.rewriter.forget)
    n = len(latencies)
    return {"rephrased_mix_per_second": round(n / reading, 1),
            "rephrased_p50_ms": round(percentile(latencies, 0.50) * 1000, 4),
            "rephrased_p99_ms": round(percentile(latencies, 0.99) * 1000, 4),
            "rephrased_max_ms": round(latencies[-1] * 1000, 4),
            "rephrased_matcher_per_second": round(n / floor, 1),
            "rephrased_vs_matcher": round(floor / reading, 4)}


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--json", action="store_true")
    parser.add_argument("--count", type=int, default=2000, help="commands per grammar")
    parser.add_argument("--arena", default="leipzig_2016")
    parser.add_argument("--rounds", type=int, default=3, help="passes over the sets")
    args = parser.parse_args()

    arena = load_arena(args.arena)
    t0 = time.perf_counter()
    interpreter = Interpreter(arena)
    build_s = time.perf_counter() - t0
    commands = []
    for grammar in ("thesis", "2016-cat1"):
        commands.extend(generate(grammar, arena, args.count, seed=12345))
    texts = [c.text for c in commands]
    for text in texts[:200]:  # warm-up
        interpreter.interpret(text)

    latencies: list[float] = []
    clock = time.perf_counter
    start = clock()
    for _ in range(args.rounds):
        for text in texts:
            t = clock()
            interpreter.interpret(text)
            latencies.append(clock() - t)
    total = clock() - start
    exact = sum(
        1 for c in commands
        if (r := interpreter.interpret(c.text)).ok and r.tasks.compact() == c.tasks.compact()
    )
    latencies.sort()
    figures = {
        "commands_per_second": round(len(latencies) / total, 1),
        "p50_ms": round(percentile(latencies, 0.50) * 1000, 4),
        "p99_ms": round(percentile(latencies, 0.99) * 1000, 4),
        "max_ms": round(latencies[-1] * 1000, 4),
        "commands": len(texts),
        "rounds": args.rounds,
        "exact": exact,
        "build_s": round(build_s, 3),
    }
    commands_2024 = generate(GPSR2024, arena, args.count, seed=12345)
    figures.update(time_2024(interpreter, arena, [c.text for c in commands_2024], args.rounds))
    figures["gpsr2024_commands"] = len(commands_2024)
    figures["gpsr2024_exact"] = sum(
        1 for c in commands_2024
        if (r := interpreter.interpret(c.text)).ok and r.tasks.compact() == c.tasks.compact())
    commands_2016 = [c for g in ("2016-cat2", "2016-cat3") for c in generate(g, arena, args.count, seed=12345)]
    figures.update(time_set(interpreter, commands_2016, args.rounds, "cat23"))
    sets = rephrased_sets()
    reworded = [rw["text"] for _, set_arena, item in sets if set_arena == args.arena
                for rw in item["rewordings"]]
    generated = [c.text for c in commands_2024[:len(reworded) // 2]] + texts[:len(reworded) - len(reworded) // 2]
    figures.update(time_rephrased(interpreter, arena, reworded, generated, args.rounds))
    figures.update(rephrased_exactness(sets))
    if args.json:
        print(json.dumps(figures))
    else:
        print("interpretation benchmark (one process, generated thesis + 2016 Cat I sets; "
              "cat23: 2016 Categories II and III; gpsr2024: the 2024-2026 set; "
              f"arena {arena.name})")
        for key, value in figures.items():
            if isinstance(value, dict):
                print(f"  {key}:")
                for k, v in value.items():
                    print(f"    {k:<28} {v}")
            else:
                print(f"  {key:<22} {value}")
        print("  target                 >= 5000 commands/s, p99 < 2 ms; gpsr2024_vs_matcher >= 0.1; "
              "rephrased_vs_matcher >= 0.1, rephrased_p99_ms < 2")
    return 0


if __name__ == "__main__":
    sys.exit(main())
