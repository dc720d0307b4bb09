"""scripts/evaluate in generated arenas: ``--arena random:N`` and ``--arenas LIST`` parse (bad
ones are clear errors), a random arena's file is kept under the output folder, and a sweep with
the fake runner writes every arena's outputs and one report across them."""

import csv
import json
from pathlib import Path

import pytest

from gpsr_smach.evaluation.cli import main
from gpsr_smach.evaluation.config import format_arena_list, parse_config
from gpsr_smach.evaluation.jobs import arena_file, arena_label, generate_jobs
from gpsr_smach.evaluation.outputs import OUTPUT_FILES, SWEEP_FILES
from world_model.arena import load_arena
from world_model.generate import generate

FAKE = ["--runner", "fake", "--no-progress", "--commands", "4", "--recovery", "both", "--seed", "2"]


def test_random_arena_arguments_parse():
    assert parse_config(["--arena", "random:7"]).arena == "random:7"
    assert parse_config(["--arena", "random:007"]).arena == "random:7"
    assert parse_config([]).arena == "leipzig_2016" and parse_config([]).arenas == ()
    cfg = parse_config(["--arenas", "random:1-3"])
    assert cfg.arenas == ("random:1", "random:2", "random:3")
    cfg = parse_config(["--arenas", "leipzig_2016, random:4 ,my/home.yaml,random:9-10"])
    assert cfg.arenas == ("leipzig_2016", "random:4", "my/home.yaml", "random:9", "random:10")
    assert "--arenas leipzig_2016,random:4,my/home.yaml,random:9-10 " in cfg.command_line()
    assert format_arena_list(("random:1", "random:2", "random:3", "harbour_flat", "random:5")) == \
        "random:1-3,harbour_flat,random:5"
    assert parse_config(["--arenas", format_arena_list(cfg.arenas)]).arenas == cfg.arenas


@pytest.mark.parametrize("argv, message", [
    (["--arena", "random:x"], "expected random:N with N a whole number"),
    (["--arena", "random:"], "expected random:N with N a whole number"),
    (["--arena", "random:-1"], "expected random:N with N a whole number"),
    (["--arenas", "random:5-2"], "random:5-2: the range must run upwards"),
    (["--arenas", "random:1-x"], "expected random:LO-HI with whole numbers"),
    (["--arenas", "random:1-3,random:2"], "listed twice: random:2"),
    (["--arenas", "leipzig_2016,,random:1"], "got nothing"),
    (["--arena", "random:1", "--arenas", "random:2"], "--arena and --arenas exclude each other"),
])
def test_bad_arena_arguments_exit_2_with_a_message(argv, message, capsys):
    with pytest.raises(SystemExit) as exc:
        parse_config(argv)
    assert exc.value.code == 2
    assert message in capsys.readouterr().err


def test_a_random_arena_is_written_once_under_the_output_folder(tmp_path):
    assert arena_label("random:12") == "random_12"
    assert arena_label("some/where/flat.yaml") == "flat" and arena_label("harbour_flat") == "harbour_flat"
    assert arena_file("harbour_flat", tmp_path) == "harbour_flat"
    path = Path(arena_file("random:2", tmp_path))
    assert path == (tmp_path / "arenas" / "random_2.yaml").resolve()
    assert path.read_text(encoding="utf-8") == generate(2).text
    stamp = path.stat().st_mtime_ns
    assert arena_file("random:2", tmp_path) == str(path) and path.stat().st_mtime_ns == stamp


def test_commands_use_each_arena_s_own_words(tmp_path):
    for arena in ("random:1", "random:2"):
        loaded = load_arena(arena_file(arena, tmp_path))
        jobs = generate_jobs("thesis", arena_file(arena, tmp_path), 30, 2)
        assert len(jobs) == 30
        for job in jobs:
            assert set(job.objects) <= set(loaded.objects), job.text
            assert set(job.objects.values()) <= set(loaded.locations) | set(loaded.rooms), job.text
            named = {p for p in job.people if p not in ("man", "man_call")}
            assert named <= set(loaded.people), job.text


def test_one_random_arena_run_keeps_its_file(tmp_path):
    out = tmp_path / "one"
    assert main(FAKE + ["--arena", "random:3", "--out", str(out)]) == 0
    kept = out / "arenas" / "random_3.yaml"
    assert load_arena(kept).name == "random_3"
    for name in OUTPUT_FILES:
        assert (out / name).exists(), name
    figures = json.loads((out / "metrics.json").read_text())
    assert figures["config"]["arena"] == "random:3" and "arenas" not in figures["config"]
    assert "--arena random:3 " in figures["command_line"]
    assert "python -m world_model.generate --seed 3" in (out / "report.md").read_text()


def test_a_sweep_over_two_random_arenas_reports_each_and_across(tmp_path):
    out = tmp_path / "sweep"
    assert main(FAKE + ["--arenas", "random:1-2", "--out", str(out)]) == 0
    for name in SWEEP_FILES:
        assert (out / name).exists(), name
    for label in ("random_1", "random_2"):
        assert (out / "arenas" / f"{label}.yaml").exists()
        for name in OUTPUT_FILES:
            assert (out / label / name).exists(), (label, name)
        assert f"--arena random:{label[-1]} " in json.loads((out / label / "metrics.json").read_text())["command_line"]
    with open(out / "arenas.csv", newline="") as fh:
        rows = list(csv.DictReader(fh))
    assert [(r["arena"], r["recovery"]) for r in rows] == [
        ("random:1", "on"), ("random:1", "off"), ("random:2", "on"), ("random:2", "off")]
    for row in rows:
        arena = load_arena(out / "arenas" / f"{row['label']}.yaml")
        assert int(row["rooms"]) == len(arena.rooms) and int(row["commands"]) == 4
        mode = next(m for m in json.loads((out / row["label"] / "metrics.json").read_text())["modes"]
                    if m["recovery"] == row["recovery"])
        assert float(row["command_success"]) == pytest.approx(mode["command_success_rate"], abs=1e-4)
    figures = json.loads((out / "metrics.json").read_text())
    assert figures["config"]["arenas"] == "('random:1', 'random:2')"
    for tag in ("on", "off"):
        rates = [float(r["command_success"]) for r in rows if r["recovery"] == tag]
        across = figures["across_arenas"][tag]
        assert across["command_success_mean"] == pytest.approx(sum(rates) / 2, abs=1e-4)
        assert across["command_success_worst"] == pytest.approx(min(rates), abs=1e-4)
        assert across["command_success_worst_arena"] in ("random:1", "random:2")
    report = (out / "report.md").read_text()
    assert "--arenas random:1-2 " in report
    assert "| `random:1` |" in report and "| `random:2` |" in report
    assert "| **mean** |" in report and "| **worst** |" in report
    assert "[random_1/report.md](random_1/report.md)" in report


def test_a_bad_arena_stops_the_sweep_before_any_work(tmp_path, capsys):
    out = tmp_path / "bad"
    assert main(FAKE + ["--arenas", f"random:1,{tmp_path / 'nowhere.yaml'}", "--out", str(out)]) == 2
    assert "evaluate:" in capsys.readouterr().err
    assert not out.exists()
