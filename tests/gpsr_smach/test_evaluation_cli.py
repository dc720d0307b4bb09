"""scripts/evaluate's command line (argument errors), the fake-runner pipeline end to end
(outputs agree with each other, same seed same figures), and staging from ground truth."""

import json
import subprocess
import sys
from pathlib import Path
from types import SimpleNamespace

import pytest
import yaml

from gpsr_smach.evaluation.cli import main
from gpsr_smach.evaluation.config import parse_config
from gpsr_smach.evaluation.jobs import CommandJob
from gpsr_smach.evaluation.staging import crowding_objects, staging_for
from sim_bridge.person_staging import parse_item

ROOT = Path(__file__).resolve().parents[2]


@pytest.mark.parametrize("argv, message", [
    (["--commands", "0"], "--commands: must be at least 1"),
    (["--commands", "many"], "not a whole number"),
    (["--grammar", "2017"], "invalid choice: '2017'"),
    (["--profile", "perfect"], "invalid choice: 'perfect'"),
    (["--recovery", "maybe"], "invalid choice: 'maybe'"),
    (["--workers", "-1"], "--workers: must be at least 1"),
    (["--seed", "-3"], "--seed: must not be negative"),
    (["--domains", "59-50"], "0 <= LO <= HI"),
    (["--workers", "3", "--domains", "50-51"], "needs as many ROS domain ids"),
    (["--timeout", "0"], "must be more than 0"),
])
def test_bad_arguments_exit_2_with_a_message(argv, message, capsys):
    with pytest.raises(SystemExit) as exc:
        parse_config(argv)
    assert exc.value.code == 2
    assert message in capsys.readouterr().err


def test_defaults_and_command_line():
    cfg = parse_config(["--commands", "7", "--recovery", "off", "--out", "res"])
    assert (cfg.commands, cfg.grammar, cfg.profile, cfg.workers) == (7, "thesis", "thesis_sim", 2)
    assert cfg.recovery_modes == (False,)
    assert parse_config([]).recovery_modes == (True, False)
    assert cfg.command_line().startswith("scripts/evaluate --commands 7 --grammar thesis")


def test_unknown_arena_is_a_clear_error(tmp_path, capsys):
    assert main(["--runner", "fake", "--arena", str(tmp_path / "nowhere.yaml"),
                 "--out", str(tmp_path / "out"), "--no-progress"]) == 2
    assert "evaluate:" in capsys.readouterr().err
    assert not (tmp_path / "out").exists()


def _figures(folder):
    data = json.loads((folder / "metrics.json").read_text())
    return [{k: v for k, v in m.items() if not k.endswith("wall_s")} for m in data["modes"]]


def test_fake_pipeline_outputs_agree_and_repeat(tmp_path):
    argv = ["--runner", "fake", "--commands", "12", "--profile", "thesis_real", "--seed", "4",
            "--no-progress"]
    assert main(argv + ["--out", str(tmp_path / "a")]) == 0
    assert main(argv + ["--out", str(tmp_path / "b")]) == 0
    assert _figures(tmp_path / "a") == _figures(tmp_path / "b")
    # per-skill counts add up to the attempts recorded in the summaries
    lines = [json.loads(x) for x in (tmp_path / "a" / "summaries.jsonl").read_text().splitlines()]
    assert len(lines) == 24
    for mode in json.loads((tmp_path / "a" / "metrics.json").read_text())["modes"]:
        recovery = mode["recovery"] == "on"
        attempts = [a for x in lines if x["recovery"] == recovery for a in x["summary"]["attempts"]]
        assert sum(s["total"] for s in mode["all_skills"].values()) == len(attempts)
        assert mode["skills"]["navigation"]["total"] == sum(a["skill"] == "navigate" for a in attempts)


def test_script_rejects_bad_arguments_before_any_work():
    proc = subprocess.run([str(ROOT / "scripts" / "evaluate"), "--profile", "nope"],
                          capture_output=True, text=True, timeout=600)
    assert proc.returncode == 2
    assert "invalid choice: 'nope'" in proc.stderr


def _arena():
    people = {"anna": SimpleNamespace(gesture=None), "noah": SimpleNamespace(gesture="waving"),
              "taylor": SimpleNamespace(gesture="waving"), "emma": SimpleNamespace(gesture=None)}
    locations = {"bar": SimpleNamespace(room="kitchen", manipulable=True, category=None),
                 "sink": SimpleNamespace(room="kitchen", manipulable=True, category="containers")}
    return SimpleNamespace(people=people, locations=locations,
                           rooms={"kitchen": None, "bathroom": None},
                           objects={"bowl": SimpleNamespace(category="containers"),
                                    "coke": SimpleNamespace(category="drinks")})


def test_staging_from_ground_truth():
    arena = _arena()
    job = CommandJob(3, "t", [], objects={"coke": "bar"}, people={"man_call": "kitchen", "anna": "bar"})
    req = staging_for(job, arena)
    assert req.reset and req.objects == ("coke=bar",)
    assert req.people[0] == "anna=bar"
    assert req.people[1] in ("noah=kitchen", "taylor=kitchen")   # a waving stand-in
    assert staging_for(job, arena) == req                          # the same every time
    anyone = staging_for(CommandJob(0, "t", [], people={"man": "kitchen"}), arena)
    assert anyone.people == ("emma=kitchen",) or anyone.people[0].split("=")[0] in arena.people
    rooms = staging_for(CommandJob(0, "t", [], objects={"bowl": "kitchen", "coke": "bathroom"}), arena)
    assert rooms.objects == ("bowl=sink",)          # the category's placement in that room
    assert "no placement in room 'bathroom'" in rooms.problems[0]
    entities = [SimpleNamespace(name="apple", kind="object", location="bar"),
                SimpleNamespace(name="coke", kind="object", location="desk"),
                SimpleNamespace(name="anna", kind="person", location="bar")]
    assert crowding_objects(job, entities, arena) == ["apple"]
    assert staging_for(job, arena, clear=["apple"]).objects == ("apple=absent", "coke=bar")
    assert staging_for(job).people == ("anna=bar", "man_call=kitchen")   # no arena: as generated


def test_python_module_entry_point(tmp_path):
    proc = subprocess.run([sys.executable, "-m", "gpsr_smach.evaluation", "--runner", "fake",
                           "--commands", "2", "--recovery", "on", "--out", str(tmp_path),
                           "--no-progress"], capture_output=True, text=True, timeout=120, cwd=ROOT)
    assert proc.returncode == 0, proc.stderr
    assert "recovery on: 2 commands" in proc.stdout
    assert (tmp_path / "report.md").exists()


def test_the_operator_answers_what_the_command_left_unsaid() -> None:
    """A Category III "guide him to the room": the staging gives the operator a rule that
    answers "which room do you mean?" with the room meant (the generator's ``answers``)."""
    from sim_bridge.scenario import parse_scripts
    from world_model.arena import load_arena

    arena = load_arena("leipzig_2016")
    assert staging_for(CommandJob(0, "t", []), arena).scripts_yaml == ""
    req = staging_for(CommandJob(0, "t", [], answers={"room": "living_room"}), arena)
    scripts = yaml.safe_load(req.scripts_yaml)
    assert scripts == {"operator": {"rules": [{"when_robot_says": "which room", "reply": "the living room"}]}}
    assert set(parse_scripts(scripts)) == {"operator"}   # the simulator's Stage accepts it
    from interpretation.generate import generate
    asked = [c for c in generate("2016-cat3", arena, 200, seed=4) if c.tasks[0].action_type == "ask_operator"]
    assert asked and all(c.answers["room"] in arena.rooms for c in asked)


def test_the_person_described_by_a_gesture_is_played_by_one_making_it() -> None:
    from world_model.arena import load_arena

    arena = load_arena("leipzig_2016")
    for gesture in ("raising_left_arm", "pointing_right", "waving"):
        job = CommandJob(5, "t", [{"action_type": "find_person_in_room", "params": ["man", "kitchen", gesture]}],
                         people={"man": "kitchen"})
        actor, staged = parse_item(staging_for(job, arena).people[0])
        # one who makes it already plays them, and is staged making it
        assert staged.at == "kitchen" and arena.people[actor].gesture == gesture == staged.gesture
