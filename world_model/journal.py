"""Persistence: the world model's beliefs journaled to SQLite as they change.

A `Journal` subscribes to a `WorldModel` and, for every `BeliefEvent`, appends
the event and upserts the item's latest state in one transaction, committed
before the update returns (WAL mode, synchronous=FULL). So every update that
returned ("acknowledged") survives a crash of the process, and a restarted
executor resumes with what it knew (`Journal.resume`). Snapshots store the
whole belief state under a label, to restore later.

Only the standard library's sqlite3 is used.
"""

from __future__ import annotations

import json
import sqlite3
import threading
import time as wall
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from world_model.beliefs import (
    BeliefEvent,
    Item,
    RobotState,
    item_from_dict,
    item_to_dict,
    robot_from_dict,
    robot_to_dict,
)
from world_model.world import ROBOT_ITEM, WorldModel, WorldSnapshot

SCHEMA_VERSION = "1"

_SCHEMA = """
CREATE TABLE IF NOT EXISTS meta (key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS events (
    id INTEGER PRIMARY KEY AUTOINCREMENT,
    model_seq INTEGER NOT NULL,
    sim_time REAL,
    wall_time REAL NOT NULL,
    kind TEXT NOT NULL,
    item TEXT NOT NULL,
    before TEXT,
    after TEXT
);
CREATE TABLE IF NOT EXISTS items (name TEXT PRIMARY KEY, data TEXT NOT NULL, event_id INTEGER NOT NULL);
CREATE TABLE IF NOT EXISTS robot (id INTEGER PRIMARY KEY CHECK (id = 1), data TEXT NOT NULL, event_id INTEGER NOT NULL);
CREATE TABLE IF NOT EXISTS snapshots (
    id INTEGER PRIMARY KEY AUTOINCREMENT,
    label TEXT NOT NULL,
    sim_time REAL NOT NULL,
    model_seq INTEGER NOT NULL,
    data TEXT NOT NULL
);
"""


class JournalError(RuntimeError):
    """The journal file cannot be used (another arena's, a newer schema, not a database)."""


@dataclass(frozen=True)
class JournalEntry:
    """One journaled event, as read back."""

    id: int
    model_seq: int
    sim_time: float | None
    kind: str
    item: str
    before: dict[str, Any] | None
    after: dict[str, Any] | None


def _encode(state: Item | RobotState | None) -> str | None:
    if state is None:
        return None
    data = item_to_dict(state) if isinstance(state, Item) else robot_to_dict(state)
    return json.dumps(data, sort_keys=True)


class Journal:
    """A SQLite journal of one arena's beliefs. Thread-safe; one writer process at a time."""

    def __init__(self, path: str | Path, arena_name: str, log_robot_pose: bool = True):
        self.path = str(path)
        self.arena_name = arena_name
        self.log_robot_pose = log_robot_pose
        self._lock = threading.Lock()
        try:
            self._db = sqlite3.connect(self.path, check_same_thread=False, isolation_level=None, timeout=10.0)
            self._db.execute("PRAGMA journal_mode=WAL")
            self._db.execute("PRAGMA synchronous=FULL")
            self._db.executescript(_SCHEMA)
            self._check_meta()
        except sqlite3.DatabaseError as exc:
            raise JournalError(f"{self.path}: cannot use as a world model journal ({exc})") from None

    def _check_meta(self) -> None:
        meta = dict(self._db.execute("SELECT key, value FROM meta").fetchall())
        if not meta:
            self._db.execute("BEGIN IMMEDIATE")
            self._db.executemany("INSERT INTO meta VALUES (?, ?)",
                                 [("schema", SCHEMA_VERSION), ("arena", self.arena_name)])
            self._db.execute("COMMIT")
            return
        if meta.get("schema") != SCHEMA_VERSION:
            raise JournalError(f"{self.path}: journal schema {meta.get('schema')}, this code reads {SCHEMA_VERSION}")
        if meta.get("arena") != self.arena_name:
            raise JournalError(f"{self.path}: journal of arena '{meta.get('arena')}', not '{self.arena_name}'")

    # ------------------------------------------------------------------ writing

    def record(self, event: BeliefEvent) -> None:
        """Journal one event and the item's new state, committed before returning."""
        with self._lock:
            robot_only = event.item == ROBOT_ITEM and isinstance(event.after, RobotState)
            self._db.execute("BEGIN IMMEDIATE")
            try:
                event_id = 0
                if not (robot_only and event.kind == "robot_pose" and not self.log_robot_pose):
                    cur = self._db.execute(
                        "INSERT INTO events (model_seq, sim_time, wall_time, kind, item, before, after) "
                        "VALUES (?, ?, ?, ?, ?, ?, ?)",
                        (event.seq, event.time, wall.time(), event.kind, event.item,
                         _encode(event.before), _encode(event.after)))
                    event_id = cur.lastrowid or 0
                after = _encode(event.after)
                if after is not None and robot_only:
                    self._db.execute("INSERT OR REPLACE INTO robot (id, data, event_id) VALUES (1, ?, ?)",
                                     (after, event_id))
                elif after is not None:
                    self._db.execute("INSERT OR REPLACE INTO items (name, data, event_id) VALUES (?, ?, ?)",
                                     (event.item, after, event_id))
                elif not robot_only and event.item != ROBOT_ITEM:  # the item was forgotten
                    self._db.execute("DELETE FROM items WHERE name = ?", (event.item,))
                self._db.execute("COMMIT")
            except BaseException:
                self._db.execute("ROLLBACK")
                raise

    def attach(self, model: WorldModel) -> Callable[[], None]:
        """Journal every later change of `model`; returns the unsubscribe function."""
        self._check_model(model)
        return model.subscribe(self.record)

    def resume(self, model: WorldModel) -> Callable[[], None]:
        """Restore what the journal knows into `model`, then journal its later changes."""
        self.restore_into(model)
        return self.attach(model)

    def save_snapshot(self, model: WorldModel, label: str = "") -> int:
        """Store the whole belief state; returns the snapshot's id."""
        self._check_model(model)
        snap = model.snapshot()
        data = json.dumps({"items": {n: item_to_dict(i) for n, i in snap.items.items()},
                           "robot": robot_to_dict(snap.robot)}, sort_keys=True)
        with self._lock:
            self._db.execute("BEGIN IMMEDIATE")
            cur = self._db.execute("INSERT INTO snapshots (label, sim_time, model_seq, data) VALUES (?, ?, ?, ?)",
                                   (label, snap.time, snap.seq, data))
            self._db.execute("COMMIT")
            return cur.lastrowid or 0

    # ------------------------------------------------------------------ reading

    def state(self) -> WorldSnapshot | None:
        """The latest belief state the journal holds (None if it holds nothing yet)."""
        with self._lock:
            rows = self._db.execute("SELECT data FROM items").fetchall()
            robot_row = self._db.execute("SELECT data FROM robot WHERE id = 1").fetchone()
            last = self._db.execute("SELECT MAX(sim_time), MAX(model_seq) FROM events").fetchone()
        if not rows and robot_row is None:
            return None
        items = {i.name: i for i in (item_from_dict(json.loads(r[0])) for r in rows)}
        robot = robot_from_dict(json.loads(robot_row[0])) if robot_row else RobotState()
        return WorldSnapshot(items, robot, float(last[0] or 0.0), int(last[1] or 0))

    def snapshot(self, snapshot_id: int | None = None) -> WorldSnapshot | None:
        """A saved snapshot by id (default: the latest), or None."""
        with self._lock:
            if snapshot_id is None:
                row = self._db.execute(
                    "SELECT data, sim_time, model_seq FROM snapshots ORDER BY id DESC LIMIT 1").fetchone()
            else:
                row = self._db.execute("SELECT data, sim_time, model_seq FROM snapshots WHERE id = ?",
                                       (snapshot_id,)).fetchone()
        if row is None:
            return None
        data = json.loads(row[0])
        items = {n: item_from_dict(d) for n, d in data["items"].items()}
        return WorldSnapshot(items, robot_from_dict(data["robot"]), float(row[1]), int(row[2]))

    def restore_into(self, model: WorldModel, snapshot_id: int | None = None) -> bool:
        """Put the journal's latest state (or a snapshot's) into `model`; False if there is none."""
        self._check_model(model)
        snap = self.state() if snapshot_id is None else self.snapshot(snapshot_id)
        if snap is None:
            return False
        if snapshot_id is None:
            # the journal holds the items that changed: the others are what the model has now
            snap = WorldSnapshot({**model.snapshot().items, **snap.items}, snap.robot, snap.time, snap.seq,
                                 snap.last_perception)
        model.restore(snap)
        return True

    def events(self, since_id: int = 0) -> list[JournalEntry]:
        """Journaled events after `since_id`, oldest first."""
        with self._lock:
            rows = self._db.execute(
                "SELECT id, model_seq, sim_time, kind, item, before, after FROM events WHERE id > ? ORDER BY id",
                (since_id,)).fetchall()
        return [JournalEntry(r[0], r[1], r[2], r[3], r[4], json.loads(r[5]) if r[5] else None,
                             json.loads(r[6]) if r[6] else None) for r in rows]

    def integrity_ok(self) -> bool:
        with self._lock:
            return self._db.execute("PRAGMA integrity_check").fetchone()[0] == "ok"

    def _check_model(self, model: WorldModel) -> None:
        if model.arena.name != self.arena_name:
            raise JournalError(f"{self.path}: journal of arena '{self.arena_name}', "
                               f"the model is of arena '{model.arena.name}'")

    def close(self) -> None:
        with self._lock:
            self._db.close()

    def __enter__(self) -> Journal:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()
