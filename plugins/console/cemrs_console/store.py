"""Every session's foils, answers and edits, in one embedded SQLite database (WAL mode).

A session is a row of ``sessions`` (the scenario as it was loaded, with its truth block,
and the choices it started with) and the ordered rows of ``events``: each plan (or adopted S'), edit,
undo, redo, foil with its answer, choice, assessment and save, with its time. Nothing
else is kept: a session's state is its events replayed, so a restarted server reopens
it exactly where it was, and the study's log is the same rows.

Each event is committed before the request that made it answers, so neither a closed
browser nor a stopped server loses anything acknowledged.
"""

from __future__ import annotations

import json
import secrets
import sqlite3
import threading
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from cemrs_core.plugin import CemrsError

SCHEMA_VERSION = 1
SCHEMA = """
CREATE TABLE IF NOT EXISTS sessions (
    id TEXT PRIMARY KEY,
    scenario TEXT NOT NULL,     -- the scenario as asked for: a built-in name or a path
    label TEXT NOT NULL,        -- free text: an operator's or a participant's name
    created REAL NOT NULL,      -- seconds since the epoch
    source TEXT NOT NULL,       -- the scenario as loaded, in YAML, with its truth block
    base_dir TEXT,              -- the folder its relative paths (a grid map) start from
    choices TEXT NOT NULL,      -- JSON: planner, explainer, templates, threshold, seed
    study INTEGER NOT NULL      -- 1: the scenario has a truth block (study mode)
);
CREATE TABLE IF NOT EXISTS events (
    session TEXT NOT NULL REFERENCES sessions(id),
    seq INTEGER NOT NULL,       -- 1, 2, ... within the session
    at REAL NOT NULL,
    kind TEXT NOT NULL,         -- plan, edit, undo, redo, foil, choices, assess, verdict, save, diagnose, adopt
    data TEXT NOT NULL,         -- JSON
    PRIMARY KEY (session, seq)
);
"""


@dataclass(frozen=True)
class SessionRow:
    id: str
    scenario: str
    label: str
    created: float
    source: str
    base_dir: str | None
    choices: dict[str, Any]
    study: bool


@dataclass(frozen=True)
class Event:
    seq: int
    at: float
    kind: str
    data: dict[str, Any]


class Store:
    """One connection, shared by the server's threads behind a lock (writes are small)."""

    def __init__(self, path: Path) -> None:
        self.path = path
        self._lock = threading.Lock()
        try:
            path.parent.mkdir(parents=True, exist_ok=True)
            # autocommit: each write below is its own transaction
            self._db = sqlite3.connect(path, check_same_thread=False, isolation_level=None)
            mode = self._db.execute("PRAGMA journal_mode=WAL").fetchone()[0]
            self._db.execute("PRAGMA synchronous=NORMAL")  # durable at each commit in WAL mode
            self._db.execute("PRAGMA foreign_keys=ON")
            version = self._db.execute("PRAGMA user_version").fetchone()[0]
            if version not in (0, SCHEMA_VERSION):
                raise CemrsError(f"{path}: console database of schema {version}; this cemrs reads {SCHEMA_VERSION}")
            self._db.executescript(SCHEMA)
            self._db.execute(f"PRAGMA user_version={SCHEMA_VERSION}")
        except (sqlite3.Error, OSError) as exc:
            raise CemrsError(f"{path}: cannot open the console database: {exc}") from None
        self.journal_mode = str(mode)

    def close(self) -> None:
        with self._lock:
            self._db.close()

    # --- sessions ------------------------------------------------------------------
    def create(self, scenario: str, label: str, source: str, base_dir: str | None,
               choices: dict[str, Any], study: bool) -> SessionRow:
        with self._lock:
            while True:
                sid = secrets.token_hex(5)
                if self._db.execute("SELECT 1 FROM sessions WHERE id = ?", (sid,)).fetchone() is None:
                    break
            row = SessionRow(sid, scenario, label, time.time(), source, base_dir, choices, study)
            self._db.execute("INSERT INTO sessions VALUES (?, ?, ?, ?, ?, ?, ?, ?)",
                             (row.id, row.scenario, row.label, row.created, row.source, row.base_dir,
                              json.dumps(row.choices), int(study)))
            return row

    def session(self, sid: str) -> SessionRow | None:
        with self._lock:
            r = self._db.execute("SELECT * FROM sessions WHERE id = ?", (sid,)).fetchone()
        return None if r is None else SessionRow(r[0], r[1], r[2], r[3], r[4], r[5], json.loads(r[6]), bool(r[7]))

    def sessions(self) -> list[dict[str, Any]]:
        """Every session, newest first, with its last event's time and whether it finished."""
        with self._lock:
            rows = self._db.execute(
                "SELECT s.id, s.scenario, s.label, s.created, MAX(e.at), "
                "SUM(CASE WHEN e.kind = 'foil' THEN 1 ELSE 0 END), "
                "SUM(CASE WHEN e.kind = 'verdict' THEN 1 ELSE 0 END), s.study "
                "FROM sessions s LEFT JOIN events e ON e.session = s.id GROUP BY s.id "
                "ORDER BY COALESCE(MAX(e.at), s.created) DESC, s.created DESC").fetchall()
        return [{"id": r[0], "scenario": r[1], "label": r[2], "created": r[3], "updated": r[4] or r[3],
                 "foils": r[5] or 0, "finished": bool(r[6]), "study": bool(r[7])} for r in rows]

    # --- events --------------------------------------------------------------------
    def append(self, sid: str, kind: str, data: dict[str, Any], text: str | None = None) -> Event:
        """Add one event at the end of a session (``text``: ``data`` already serialised)."""
        at = time.time()
        body = text if text is not None else json.dumps(data, allow_nan=False)
        with self._lock:
            seq = self._db.execute("SELECT COALESCE(MAX(seq), 0) + 1 FROM events WHERE session = ?",
                                   (sid,)).fetchone()[0]
            self._db.execute("INSERT INTO events VALUES (?, ?, ?, ?, ?)", (sid, seq, at, kind, body))
        return Event(seq, at, kind, data)

    def events(self, sid: str) -> list[Event]:
        with self._lock:
            rows = self._db.execute("SELECT seq, at, kind, data FROM events WHERE session = ? ORDER BY seq",
                                    (sid,)).fetchall()
        return [Event(r[0], r[1], r[2], json.loads(r[3])) for r in rows]

    def event(self, sid: str, seq: int) -> Event | None:
        with self._lock:
            r = self._db.execute("SELECT seq, at, kind, data FROM events WHERE session = ? AND seq = ?",
                                 (sid, seq)).fetchone()
        return None if r is None else Event(r[0], r[1], r[2], json.loads(r[3]))
