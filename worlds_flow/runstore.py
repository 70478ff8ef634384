"""What binds a checkpoint thread to one mission, and who may write it: two small tables that live
in the checkpointer's own database (the same SQLite file, or the same PostgreSQL database), so the
rules hold wherever the checkpoints are, also when run folders are deleted or the DB is shared.

- ``worlds_run_bindings``: one row per thread (= run id): the config hash, prior hash and mission
  name it was started with. A run id that names a thread bound to another mission is refused, so a
  reused id never returns (or continues) another mission's stored decision.
- ``worlds_run_locks``: one row per thread while a process writes it (host, pid, start time,
  command). A second writer is refused with the holder's details; a lock whose process is gone
  (same host, dead pid, or a pid reused since) is taken over and the takeover reported.

The SQL is portable between SQLite (>= 3.24) and PostgreSQL: TEXT / BIGINT / DOUBLE PRECISION
columns, ``INSERT ... ON CONFLICT (thread_id) DO NOTHING`` and row counts; only the placeholder
style differs (``?`` for sqlite3, ``%s`` for psycopg). Each store opens its own autocommit
connection, so a lock row is visible to other writers at once.
"""

from __future__ import annotations

import os
import socket
import sqlite3
import sys
import time
import uuid
from collections.abc import Iterator
from contextlib import contextmanager, suppress
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from worlds_flow.errors import WorldsError

BINDINGS_TABLE = "worlds_run_bindings"
LOCKS_TABLE = "worlds_run_locks"

_SCHEMA = (
    f"CREATE TABLE IF NOT EXISTS {BINDINGS_TABLE} ("
    " thread_id TEXT PRIMARY KEY, config_hash TEXT NOT NULL, prior_hash TEXT NOT NULL,"
    " mission TEXT NOT NULL, created_at DOUBLE PRECISION NOT NULL,"
    " updated_at DOUBLE PRECISION NOT NULL, note TEXT NOT NULL DEFAULT '')",
    f"CREATE TABLE IF NOT EXISTS {LOCKS_TABLE} ("
    " thread_id TEXT PRIMARY KEY, token TEXT NOT NULL, host TEXT NOT NULL,"
    " pid BIGINT NOT NULL, started_at DOUBLE PRECISION NOT NULL, command TEXT NOT NULL)",
)


class RunBusyError(WorldsError):
    """Another live process holds the run's writer lock."""


class RunBindingError(WorldsError):
    """A run id names a checkpoint thread that belongs to another mission / config / map."""


@dataclass(frozen=True)
class Binding:
    thread_id: str
    config_hash: str
    prior_hash: str
    mission: str
    created_at: float = 0.0
    note: str = ""


@dataclass(frozen=True)
class LockHolder:
    thread_id: str
    token: str
    host: str
    pid: int
    started_at: float
    command: str

    def describe(self) -> str:
        when = time.strftime("%Y-%m-%d %H:%M:%S UTC", time.gmtime(self.started_at))
        return f"pid {self.pid} on host {self.host} since {when} ({self.command})"


# --------------------------------------------------------------------------------------------
# Processes
# --------------------------------------------------------------------------------------------
def _proc_start_time(pid: int) -> float | None:
    """Wall-clock start time of a local process (Linux /proc), or None when unknown."""
    try:
        stat = Path(f"/proc/{pid}/stat").read_text()
        ticks = int(stat.rsplit(")", 1)[1].split()[19])
        btime = next(
            float(ln.split()[1])
            for ln in Path("/proc/stat").read_text().splitlines()
            if ln.startswith("btime ")
        )
        return btime + ticks / os.sysconf("SC_CLK_TCK")
    except (OSError, ValueError, IndexError, StopIteration):
        return None


def pid_alive(pid: int, started_at: float | None = None) -> bool:
    """Whether ``pid`` runs on this host (and, when known, is the process that started at
    ``started_at``: a pid reused by a later process does not keep a lock alive)."""
    if pid <= 0:
        return False
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    if started_at is not None:
        t = _proc_start_time(pid)
        if t is not None and t > started_at + 2.0:  # started after the lock was taken
            return False
    return True


def _command() -> str:
    argv = [Path(sys.argv[0]).name, *sys.argv[1:]] if sys.argv and sys.argv[0] else ["python"]
    return " ".join(argv)[:200]


# --------------------------------------------------------------------------------------------
# The store
# --------------------------------------------------------------------------------------------
class RunStore:
    """Bindings and locks in the checkpoint database (``conn``: a DB-API autocommit connection)."""

    def __init__(self, conn: Any, *, paramstyle: str, where: str, setup: bool = True) -> None:
        self.conn = conn
        self.ph = "?" if paramstyle == "qmark" else "%s"
        self.where = where  # the database, for messages (credentials redacted)
        if setup:
            for stmt in _SCHEMA:
                self._exec(stmt)

    def _exec(self, sql: str, params: tuple[Any, ...] = ()) -> Any:
        return self.conn.execute(sql.replace("?", self.ph), params)

    # --- bindings --------------------------------------------------------------------------
    def binding(self, thread_id: str) -> Binding | None:
        row = self._exec(
            f"SELECT thread_id, config_hash, prior_hash, mission, created_at, note"
            f" FROM {BINDINGS_TABLE} WHERE thread_id = ?",
            (thread_id,),
        ).fetchone()
        return Binding(*row) if row else None

    def bind(self, b: Binding) -> None:
        """Record the thread's mission (first writer wins; a differing row raises)."""
        now = time.time()
        self._exec(
            f"INSERT INTO {BINDINGS_TABLE} (thread_id, config_hash, prior_hash, mission,"
            " created_at, updated_at, note) VALUES (?, ?, ?, ?, ?, ?, ?)"
            " ON CONFLICT (thread_id) DO NOTHING",
            (b.thread_id, b.config_hash, b.prior_hash, b.mission, now, now, b.note),
        )
        self.check_binding(b)

    def rebind(self, b: Binding, note: str) -> None:
        """Replace the thread's config hash after an explicit, recorded config change."""
        self._exec(
            f"UPDATE {BINDINGS_TABLE} SET config_hash = ?, prior_hash = ?, mission = ?,"
            " updated_at = ?, note = ? WHERE thread_id = ?",
            (b.config_hash, b.prior_hash, b.mission, time.time(), note, b.thread_id),
        )

    def unbind(self, thread_id: str) -> None:
        self._exec(f"DELETE FROM {BINDINGS_TABLE} WHERE thread_id = ?", (thread_id,))

    def check_binding(self, want: Binding, *, stored: Binding | None = None) -> None:
        """Raise RunBindingError when the thread is bound to another config / map / mission."""
        have = stored or self.binding(want.thread_id)
        if have is None:
            return
        diffs = [
            f"{label} {a} (this command: {b})"
            for label, a, b in (
                ("mission", have.mission, want.mission),
                ("config hash", have.config_hash, want.config_hash),
                ("prior (map) hash", have.prior_hash[:16], want.prior_hash[:16]),
            )
            if a != b
        ]
        if diffs:
            raise RunBindingError(
                f"run id {want.thread_id!r} already names a checkpoint thread of another run: "
                + "; ".join(diffs),
                where=f"--run-id {want.thread_id} in {self.where}",
                fix="pick a new --run-id (the stored thread is left untouched), or resume that "
                "run with the config it was started with",
            )

    # --- locks -----------------------------------------------------------------------------
    def holder(self, thread_id: str) -> LockHolder | None:
        row = self._exec(
            f"SELECT thread_id, token, host, pid, started_at, command FROM {LOCKS_TABLE}"
            " WHERE thread_id = ?",
            (thread_id,),
        ).fetchone()
        return LockHolder(*row) if row else None

    def _insert_lock(self, thread_id: str, host: str) -> str | None:
        token = uuid.uuid4().hex
        cur = self._exec(
            f"INSERT INTO {LOCKS_TABLE} (thread_id, token, host, pid, started_at, command)"
            " VALUES (?, ?, ?, ?, ?, ?) ON CONFLICT (thread_id) DO NOTHING",
            (thread_id, token, host, os.getpid(), time.time(), _command()),
        )
        return token if cur.rowcount == 1 else None

    def try_acquire(self, thread_id: str) -> tuple[str | None, LockHolder | None]:
        """(token, None) when taken; (None, holder) when a live process holds it. A stale lock
        (this host, its process gone) is taken over: (token, the stale holder)."""
        host = socket.gethostname()
        stale: LockHolder | None = None
        for _ in range(4):
            token = self._insert_lock(thread_id, host)
            if token is not None:
                return token, stale
            h = self.holder(thread_id)
            if h is None:
                continue  # released between our insert and our read: try again
            if h.host != host or pid_alive(h.pid, h.started_at):
                return None, h
            # Stale: delete exactly that row (a racing recoverer deletes nothing of ours).
            self._exec(
                f"DELETE FROM {LOCKS_TABLE} WHERE thread_id = ? AND token = ?", (thread_id, h.token)
            )
            stale = h
        return None, self.holder(thread_id)

    def release(self, thread_id: str, token: str) -> None:
        self._exec(
            f"DELETE FROM {LOCKS_TABLE} WHERE thread_id = ? AND token = ?", (thread_id, token)
        )

    def force_unlock(self, thread_id: str) -> LockHolder | None:
        """Remove a lock whatever holds it (`worlds runs unlock`): the old holder, if any."""
        h = self.holder(thread_id)
        if h is not None:
            self._exec(f"DELETE FROM {LOCKS_TABLE} WHERE thread_id = ?", (thread_id,))
        return h

    @contextmanager
    def lock(self, thread_id: str, *, notify=None) -> Iterator[str]:
        """Hold the writer lock of ``thread_id`` for the block, or raise RunBusyError."""
        token, h = self.try_acquire(thread_id)
        if token is None:
            desc = h.describe() if h else "another process"
            raise RunBusyError(
                f"run {thread_id!r} is being written by {desc}",
                where=f"run lock in {self.where}",
                fix="wait until that process ends (or stop it); if it is gone for good "
                f"(another host, crashed machine): worlds runs unlock {thread_id}",
            )
        if h is not None and notify is not None:
            notify(f"lock     took over the stale lock of {thread_id} ({h.describe()}: gone)")
        try:
            yield token
        finally:
            with suppress(Exception):  # a lost connection must not hide the run's own outcome
                self.release(thread_id, token)


def sqlite_store(path: Path) -> RunStore:
    conn = sqlite3.connect(str(path), check_same_thread=False, timeout=60.0, isolation_level=None)
    return RunStore(conn, paramstyle="qmark", where=str(path))


# pg_advisory_xact_lock key of the tables' set-up ("WRRS"): two sessions running CREATE TABLE IF
# NOT EXISTS at once can both pass the check and one fails on pg_type's unique index.
PG_SETUP_LOCK = 0x57525253


def postgres_store(dsn: str, where: str) -> RunStore:
    import psycopg  # type: ignore[import-not-found]

    try:
        conn = psycopg.connect(dsn, autocommit=True)
    except psycopg.OperationalError as e:
        first = (str(e).strip().splitlines() or [type(e).__name__])[0]
        raise WorldsError(f"cannot connect to the PostgreSQL checkpointer {where}: {first}",
                          where="checkpoint.dsn",
                          fix="start the server or correct the DSN") from None
    with conn.transaction():
        conn.execute("SELECT pg_advisory_xact_lock(%s)", (PG_SETUP_LOCK,))
        for stmt in _SCHEMA:
            conn.execute(stmt)
    return RunStore(conn, paramstyle="format", where=where, setup=False)
