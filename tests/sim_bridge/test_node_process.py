"""The node as a program: a scenario file sets it up, the same seed gives the same outcomes,
SIGINT ends it cleanly."""

from __future__ import annotations

from pathlib import Path

from sim_rosclient import SimClient, SimulatorProcess

SCENARIOS = Path(__file__).resolve().parents[1] / "scenarios"


def run_thesis_real(client: SimClient) -> list[str]:
    ok, msg = client.stage(reset=True, robot_place="kitchen_table", objects=["coke=kitchen_table"])
    assert ok, msg
    out = []
    for _ in range(3):
        out.append(client.call("find_objects", names=["coke"], location="kitchen_table").reason)
        r = client.call("grasp", object_name="coke")
        out.append(r.reason)
        if r.success:
            out.append(client.call("release", location="kitchen_table").reason)
    return out


def test_scenario_parameter_same_seed_same_results(simulator, client):
    # the session's simulator must not answer while the scenario ones run: stop it meanwhile
    simulator.stop()
    runs = []
    try:
        for _ in range(2):
            proc = SimulatorProcess(["-p", f"scenario:={SCENARIOS / 'sim_thesis_real.yaml'}"])
            try:
                assert client.wait_ready(30.0)
                runs.append(run_thesis_real(client))
            finally:
                assert proc.stop() == 0
    finally:
        simulator.start()
        assert client.wait_ready(30.0)
    assert runs[0] == runs[1]
    assert runs[0][1] == "SLIPPED"  # the scenario forces the first grasp to fail


def test_bad_scenario_file_is_a_clear_error(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("staging: {objects: {unicorn: desk}}\n")
    proc = SimulatorProcess(["-p", f"scenario:={bad}"])
    code = proc.proc.wait(timeout=30)
    assert code == 2
    assert "unicorn" in proc.proc.stderr.read().decode()
