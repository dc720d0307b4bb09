"""Persistence: journaling, resume after restart, snapshots, and a writer killed mid-update."""

from __future__ import annotations

import os
import signal
import sqlite3
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import pytest

from world_model.arena import Arena, Pose2D
from world_model.journal import Journal, JournalError
from world_model.world import WorldModel

REPO_ROOT = Path(__file__).resolve().parents[2]


def test_journal_uses_wal(tmp_path: Path, leipzig: Arena):
    with Journal(tmp_path / "beliefs.db", leipzig.name):
        pass
    db = sqlite3.connect(tmp_path / "beliefs.db")
    assert db.execute("PRAGMA journal_mode").fetchone()[0] == "wal"


def test_resume_after_restart(tmp_path: Path, leipzig: Arena):
    path = tmp_path / "beliefs.db"
    world = WorldModel(leipzig)
    journal = Journal(path, leipzig.name)
    journal.attach(world)
    world.set_robot_pose(Pose2D(1.2, 1.3, -1.57), 1.0)
    world.seen_at("coke", "desk", 2.0)
    world.taken("coke", 3.0)
    world.not_found_at("soup", "desk", 4.0)
    world.person_seen("alfred", Pose2D(3.0, 0.8), 5.0)
    world.remember_command_position(6.0)
    journal.close()

    restarted = WorldModel(leipzig)
    journal = Journal(path, leipzig.name)
    journal.resume(restarted)
    for name in ("coke", "soup", "alfred", "chips"):
        assert restarted.item(name) == world.item(name), name
    assert restarted.robot == world.robot and restarted.now == world.now
    # later changes keep being journaled
    restarted.placed_on("coke", "bar", 7.0)
    kinds = [e.kind for e in journal.events()]
    assert kinds[:3] == ["robot_pose", "seen", "robot_holding"] and kinds[-1] == "placed"
    entry = journal.events()[-1]
    assert entry.item == "coke" and entry.after["zone"] == "bar" and entry.before["status"] == "held"
    journal.close()


def test_snapshots(tmp_path: Path, leipzig: Arena):
    world = WorldModel(leipzig)
    journal = Journal(tmp_path / "beliefs.db", leipzig.name)
    journal.attach(world)
    world.seen_at("coke", "desk", 1.0)
    first = journal.save_snapshot(world, "after the desk")
    world.seen_at("coke", "bar", 2.0)
    journal.save_snapshot(world, "after the bar")
    other = WorldModel(leipzig)
    assert journal.restore_into(other, first)
    assert other.item("coke").zone == "desk"
    assert journal.snapshot().items["coke"].zone == "bar"
    assert journal.restore_into(other) and other.item("coke").zone == "bar"
    journal.close()


def test_empty_journal_restores_nothing(tmp_path: Path, leipzig: Arena):
    with Journal(tmp_path / "beliefs.db", leipzig.name) as journal:
        world = WorldModel(leipzig)
        assert journal.restore_into(world) is False and journal.state() is None


def test_other_arena_or_garbage_is_refused(tmp_path: Path, leipzig: Arena, harbour: Arena):
    path = tmp_path / "beliefs.db"
    Journal(path, leipzig.name).close()
    with pytest.raises(JournalError, match="arena 'leipzig_2016'"):
        Journal(path, harbour.name)
    with Journal(path, leipzig.name) as journal, pytest.raises(JournalError):
        journal.attach(WorldModel(harbour))
    garbage = tmp_path / "garbage.db"
    garbage.write_bytes(b"this is not a database" * 100)
    with pytest.raises(JournalError):
        Journal(garbage, leipzig.name)


WRITER = textwrap.dedent("""
    import sys
    from world_model.arena import load_arena, Pose2D
    from world_model.journal import Journal
    from world_model.world import WorldModel

    arena = load_arena("leipzig_2016")
    world = WorldModel(arena)
    journal = Journal(sys.argv[1], arena.name)
    journal.attach(world)
    objects = sorted(arena.objects)
    places = sorted(arena.placements)
    i = 0
    while True:
        i += 1
        obj = objects[i % len(objects)]
        place = places[i % len(places)]
        world.seen_at(obj, place, float(i), robot_pose=Pose2D(0.1 * (i % 50), 1.0))
        print(f"ack {i} {obj} {place}", flush=True)
""")


def test_killed_writer_loses_nothing_acknowledged(tmp_path: Path, leipzig: Arena):
    """A writer journals updates and acknowledges each one after the update returned; it is
    killed with SIGKILL while writing. Every acknowledged update is in the journal, the file
    opens, passes an integrity check, and resumes a model."""
    path = tmp_path / "beliefs.db"
    env = dict(os.environ, PYTHONPATH=str(REPO_ROOT) + os.pathsep + os.environ.get("PYTHONPATH", ""))
    proc = subprocess.Popen([sys.executable, "-c", WRITER, str(path)], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, cwd=REPO_ROOT, env=env)
    acked: list[tuple[int, str, str]] = []
    deadline = time.monotonic() + 60
    try:
        assert proc.stdout is not None
        while len(acked) < 150 and time.monotonic() < deadline:
            line = proc.stdout.readline()
            if not line:
                break
            _, i, obj, place = line.split()
            acked.append((int(i), obj, place))
    finally:
        proc.send_signal(signal.SIGKILL)
        proc.wait(timeout=10)
    assert proc.returncode == -signal.SIGKILL
    assert len(acked) >= 150, proc.stderr.read() if proc.stderr else "writer produced no acks"

    journal = Journal(path, leipzig.name)
    assert journal.integrity_ok()
    journaled = {int(e.sim_time): e for e in journal.events() if e.kind == "seen"}
    for i, obj, place in acked:
        assert i in journaled, f"acknowledged update {i} lost"
        assert journaled[i].item == obj and journaled[i].after["zone"] == place
    # the latest belief of each object is its last journaled sighting, at least as new as the last ack
    world = WorldModel(leipzig)
    journal.resume(world)
    last_acked = {obj: (i, place) for i, obj, place in acked}
    for obj, (i, place) in last_acked.items():
        item = world.item(obj)
        assert item.provenance.time >= i
        if item.provenance.time == i:
            assert item.zone == place
    journal.close()


def test_a_forgotten_item_leaves_the_journal(tmp_path: Path, leipzig: Arena):
    path = tmp_path / "beliefs.db"
    world = WorldModel(leipzig)
    with Journal(path, leipzig.name) as journal:
        journal.attach(world)
        world.person_seen("person 7", None, 3.0, room="kitchen")
        world.forget(4.0)
    resumed = WorldModel(leipzig)
    with Journal(path, leipzig.name) as journal:
        journal.resume(resumed)
    assert resumed.item("person_7") is None
