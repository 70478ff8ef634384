"""Checkpointers: SQLite on ``<runs>/checkpoints.sqlite`` by default, PostgreSQL when the config
names a DSN (extra ``postgres``, imported lazily).

Checkpoint metadata (`run_metadata`) records what a run needs to be inspected and reproduced: the
config hash, prompt hashes, model ids, seed and the prior's content hash (the prior itself is
never in a checkpoint), plus fork provenance for branches made by `worlds fork`.
"""

from __future__ import annotations

import json
import sqlite3
import time
import zlib
from collections.abc import Iterator
from contextlib import ExitStack, contextmanager, suppress
from pathlib import Path
from typing import Any

from langgraph.checkpoint.base import BaseCheckpointSaver
from langgraph.checkpoint.serde.jsonplus import JsonPlusSerializer

from worlds_flow.config import CheckpointConfig
from worlds_flow.errors import ConfigError, StorageError
from worlds_flow.paths import runs_dir
from worlds_flow.redact import redact
from worlds_flow.runstore import RunStore, postgres_store, sqlite_store

ZLIB_SUFFIX = "+zlib"
ZLIB_MIN_BYTES = 512


class CompressedSerializer(JsonPlusSerializer):
    """LangGraph's msgpack serializer, with blobs over 512 bytes zlib-compressed.

    SQLite keeps every channel value inline in every checkpoint; the state's records repeat their
    field names, so compression cuts a run's checkpoint bytes several times over. The type tag
    gets a ``+zlib`` suffix, so uncompressed blobs (older checkpoints) still load."""

    def dumps_typed(self, obj: Any) -> tuple[str, bytes]:
        kind, data = super().dumps_typed(obj)
        if len(data) >= ZLIB_MIN_BYTES and not kind.endswith(ZLIB_SUFFIX):
            return kind + ZLIB_SUFFIX, zlib.compress(data, 6)
        return kind, data

    def loads_typed(self, data: tuple[str, bytes]) -> Any:
        kind, blob = data
        if kind.endswith(ZLIB_SUFFIX):
            return super().loads_typed((kind.removesuffix(ZLIB_SUFFIX), zlib.decompress(blob)))
        return super().loads_typed(data)


def flow_serde() -> JsonPlusSerializer:
    """A serializer that allow-lists exactly the flow's state types (and their enums), so loading
    never falls back to 'unregistered type' and anything else is blocked, strict mode or not."""
    from worlds_flow.records import Outcome
    from worlds_flow.state import STATE_TYPES

    allowed = [(t.__module__, t.__name__) for t in (*STATE_TYPES, Outcome)]
    return CompressedSerializer(allowed_msgpack_modules=allowed)


def sqlite_path(cfg: CheckpointConfig | None = None) -> Path:
    if cfg is not None and cfg.path:
        return Path(cfg.path).expanduser()
    return runs_dir() / "checkpoints.sqlite"


# pg_advisory_lock key of the schema set-up ("WRLD"): PostgresSaver.setup() reads the migration
# version, then creates tables and inserts the version rows, with nothing held in between; workers
# starting together on a fresh database both see version -1 and all but one fail on a duplicate key.
PG_SETUP_LOCK = 0x57524C44
PG_SETUP_TIMEOUT_S = 120.0


def redact_dsn(dsn: str) -> str:
    """The DSN with any password masked (for messages; stored copies drop it: redact.redact)."""
    import re

    dsn = re.sub(r"(://[^:/@]*:)[^@]*@", r"\1***@", dsn)
    return re.sub(r"(password\s*=\s*)\S+", r"\1***", dsn)


@contextmanager
def _postgres_saver(dsn: str) -> Iterator[BaseCheckpointSaver]:
    try:
        import psycopg
        from langgraph.checkpoint.postgres import PostgresSaver  # type: ignore[import-not-found]
    except ImportError as e:
        raise ConfigError(
            "checkpoint.dsn names PostgreSQL but langgraph-checkpoint-postgres is missing",
            where="checkpoint.dsn",
            fix="pip install 'worlds-flow[postgres]', or remove checkpoint.dsn to use SQLite",
        ) from e
    with ExitStack() as stack:
        try:
            saver = stack.enter_context(PostgresSaver.from_conn_string(dsn))
        except psycopg.OperationalError as e:
            first = (str(e).strip().splitlines() or [type(e).__name__])[0]
            raise ConfigError(
                f"cannot connect to the PostgreSQL checkpointer {redact_dsn(dsn)}: {first}",
                where="checkpoint.dsn",
                fix="start the server or correct host, port, user and database in the DSN "
                "(postgresql://USER@HOST:PORT/DB); give a password through PGPASSWORD or "
                "~/.pgpass rather than in the config",
            ) from None
        saver.serde = flow_serde()
        _setup_serialised(saver, dsn)
        yield saver


def _setup_serialised(saver: Any, dsn: str) -> None:
    """PostgresSaver.setup() under the advisory lock. The lock is polled with the non-blocking
    try-lock: a session blocked in pg_advisory_lock() holds a snapshot, and the migrations' CREATE
    INDEX CONCURRENTLY (run by the lock holder) waits for every snapshot, a deadlock."""
    import time

    deadline = time.monotonic() + PG_SETUP_TIMEOUT_S
    while not saver.conn.execute(
        "SELECT pg_try_advisory_lock(%s) AS ok", (PG_SETUP_LOCK,)
    ).fetchone()["ok"]:
        if time.monotonic() > deadline:
            raise ConfigError(
                f"the checkpoint schema set-up on {redact_dsn(dsn)} did not finish in "
                f"{PG_SETUP_TIMEOUT_S:.0f} s (another process holds advisory lock {PG_SETUP_LOCK})",
                where="checkpoint.dsn",
                fix="find the session holding it (SELECT pid FROM pg_locks WHERE locktype = "
                "'advisory'), end that process and run again",
            )
        time.sleep(0.05)
    try:
        saver.setup()
    finally:
        saver.conn.execute("SELECT pg_advisory_unlock(%s)", (PG_SETUP_LOCK,))


def db_label(cfg: CheckpointConfig | None = None) -> str:
    """The checkpoint database for messages: the SQLite path, or the DSN without credentials."""
    if cfg is not None and cfg.dsn:
        return redact_dsn(cfg.dsn)
    return str(sqlite_path(cfg))


def _storage_error(e: BaseException, cfg: CheckpointConfig | None) -> StorageError:
    where = db_label(cfg)
    if isinstance(e, sqlite3.DatabaseError) and not isinstance(e, sqlite3.OperationalError):
        return StorageError(
            f"the checkpoint database is corrupt or not a SQLite file ({e})",
            where=where,
            fix=f"move it aside (mv {where} {where}.broken) and start new runs; run folders keep "
            "their result.json and trace.jsonl",
        )
    text = str(e)
    if "readonly" in text or "read-only" in text or isinstance(e, PermissionError):
        fix = "make the runs folder writable, or point checkpoint.path / $WORLDS_RUNS elsewhere"
    elif "disk" in text and "full" in text:
        fix = "free disk space, or point checkpoint.path / $WORLDS_RUNS at another disk"
    elif "locked" in text:
        fix = "another process holds the database for too long; retry when it is done"
    else:
        fix = "check that the file is a readable, writable SQLite database"
    return StorageError(f"cannot use the checkpoint database: {text}", where=where, fix=fix)


def _open_sqlite(path: Path, *, read_only: bool) -> sqlite3.Connection:
    if read_only:
        if not path.is_file():
            raise StorageError("no checkpoint database", where=str(path),
                               fix="run a mission first (worlds run ...)")
        uri = f"file:{path.resolve()}?mode=ro"
        try:
            conn = sqlite3.connect(uri, uri=True, check_same_thread=False, timeout=60.0)
            conn.execute("SELECT count(*) FROM sqlite_master").fetchone()
            return conn
        except sqlite3.OperationalError:
            # A read-only folder: no -shm file can be made beside a WAL database. No writer can
            # work there either, so reading the file as immutable is exact.
            return sqlite3.connect(uri + "&immutable=1", uri=True, check_same_thread=False,
                                   timeout=60.0)
    path.parent.mkdir(parents=True, exist_ok=True)
    # timeout: several evaluation workers may share one file; WAL lets readers run beside a writer.
    conn = sqlite3.connect(str(path), check_same_thread=False, timeout=60.0)
    _use_wal(conn)
    # WAL + NORMAL: a commit survives a killed process (what resume relies on) without an fsync
    # per checkpoint write (~50 per demo episode, each holding the write lock other workers on
    # the same file wait for); only a power loss may roll the newest steps back, consistently.
    conn.execute("PRAGMA synchronous=NORMAL")
    return conn


WAL_SWITCH_WAIT_S = 60.0
"""How long a new connection retries switching a fresh file to WAL while others do the same."""


def _use_wal(conn: sqlite3.Connection) -> None:
    """Put the file in WAL mode (persistent: done once per file). Switching needs the file to
    itself, and SQLite answers "database is locked" at once, without its busy timeout, when
    another process opens or switches the same fresh file at that moment (benchmark workers
    warming up together): retry, bounded, with a short back-off."""
    deadline = time.monotonic() + WAL_SWITCH_WAIT_S
    pause = 0.005
    while True:
        try:
            if conn.execute("PRAGMA journal_mode").fetchone()[0].lower() != "wal":
                conn.execute("PRAGMA journal_mode=WAL")
            return
        except sqlite3.OperationalError as e:
            if "locked" not in str(e) and "busy" not in str(e):
                raise
            if time.monotonic() >= deadline:
                raise
            time.sleep(pause)
            pause = min(pause * 2, 0.2)


@contextmanager
def open_saver(
    cfg: CheckpointConfig | None = None, *, read_only: bool = False
) -> Iterator[BaseCheckpointSaver]:
    """A ready checkpointer (tables set up) for the duration of the block. ``read_only`` opens a
    SQLite file without writing to it or its folder (`worlds inspect` on a read-only runs folder).
    A corrupt, read-only or full database is a StorageError, not a traceback."""
    if cfg is not None and cfg.dsn:
        with _postgres_saver(cfg.dsn) as saver:
            yield saver
        return
    from langgraph.checkpoint.sqlite import SqliteSaver

    path = sqlite_path(cfg)
    try:
        conn = _open_sqlite(path, read_only=read_only)
    except (sqlite3.Error, OSError) as e:
        raise _storage_error(e, cfg) from None
    try:
        saver = SqliteSaver(conn, serde=flow_serde())
        if read_only:
            saver.is_setup = True  # tables are there (or the queries fail as StorageError below)
        else:
            saver.setup()
        yield saver
    except sqlite3.Error as e:
        raise _storage_error(e, cfg) from None
    finally:
        conn.close()


@contextmanager
def open_run_store(cfg: CheckpointConfig | None = None) -> Iterator[RunStore]:
    """The run bindings and writer locks (worlds_flow.runstore) in the checkpoint database."""
    if cfg is not None and cfg.dsn:
        store = postgres_store(cfg.dsn, db_label(cfg))
    else:
        path = sqlite_path(cfg)
        try:
            path.parent.mkdir(parents=True, exist_ok=True)
            store = sqlite_store(path)
        except (sqlite3.Error, OSError) as e:
            raise _storage_error(e, cfg) from None
    try:
        yield store
    except sqlite3.Error as e:
        raise _storage_error(e, cfg) from None
    finally:
        store.conn.close()


def run_metadata(
    *,
    run_id: str,
    config_hash: str,
    seed: int,
    scene_seed: int,
    prior_hash: str,
    agents_meta: dict[str, Any],
    fork: dict[str, Any] | None = None,
    mission: str = "",
) -> dict[str, Any]:
    """Metadata written on every checkpoint of the run (``config["metadata"]``).

    LangGraph keeps only scalar metadata values, so a mapping (model ids, prompt hashes, fork
    provenance) is stored twice: as canonical JSON under its key (read back by `decode_metadata`)
    and flattened as ``key.sub`` scalars that `get_state_history(filter=...)` can select on.
    String values are redacted (no password of a DSN or base URL reaches the database)."""
    raw: dict[str, Any] = {
        "run_id": run_id,
        "config_hash": config_hash,
        "seed": seed,
        "scene_seed": scene_seed,
        "prior_hash": prior_hash,
        "mission": mission,
        **agents_meta,
    }
    if fork:
        raw["forked_from"] = fork
    meta: dict[str, Any] = {}
    for k, v in raw.items():
        if isinstance(v, dict):
            meta[k] = redact(json.dumps(v, sort_keys=True, default=str))
            for sk, sv in v.items():
                if isinstance(sv, str | int | float | bool):
                    meta[f"{k}.{sk}"] = redact(sv) if isinstance(sv, str) else sv
        else:
            meta[k] = redact(v) if isinstance(v, str) else v
    return meta


def decode_metadata(md: dict[str, Any]) -> dict[str, Any]:
    """Checkpoint metadata with the JSON-encoded mappings decoded and the flat copies dropped."""
    out: dict[str, Any] = {}
    for k, v in md.items():
        if "." in k:
            continue
        if isinstance(v, str) and v.startswith("{"):
            with suppress(json.JSONDecodeError):
                v = json.loads(v)
        out[k] = v
    return out


def checkpoint_stats(saver: BaseCheckpointSaver, thread_id: str) -> dict[str, int]:
    """Rows and stored bytes of one thread (SQLite or PostgreSQL; -1 for other savers)."""
    conn = getattr(saver, "conn", None)
    if isinstance(conn, sqlite3.Connection):
        return _sqlite_stats(conn, thread_id)
    if type(saver).__name__ == "PostgresSaver":
        return _postgres_stats(saver, thread_id)
    return {"checkpoint_rows": -1, "write_rows": -1, "bytes": -1}


def _sqlite_stats(conn: sqlite3.Connection, thread_id: str) -> dict[str, int]:
    c_rows, c_bytes = conn.execute(
        "SELECT COUNT(*), COALESCE(SUM(LENGTH(checkpoint) + LENGTH(metadata)), 0) FROM checkpoints"
        " WHERE thread_id = ?",
        (thread_id,),
    ).fetchone()
    w_rows, w_bytes = conn.execute(
        "SELECT COUNT(*), COALESCE(SUM(LENGTH(value)), 0) FROM writes WHERE thread_id = ?",
        (thread_id,),
    ).fetchone()
    return {
        "checkpoint_rows": int(c_rows),
        "write_rows": int(w_rows),
        "bytes": int(c_bytes) + int(w_bytes),
    }


def _postgres_stats(saver: Any, thread_id: str) -> dict[str, int]:
    """PostgresSaver keeps channel values apart from the checkpoint (checkpoint_blobs, one row per
    channel version), so its bytes are the three tables' stored sizes for the thread."""
    with saver._cursor() as cur:
        cur.execute(
            "SELECT"
            " (SELECT COUNT(*) FROM checkpoints WHERE thread_id = %(t)s) AS c_rows,"
            " (SELECT COALESCE(SUM(pg_column_size(checkpoint) + pg_column_size(metadata)), 0)"
            "    FROM checkpoints WHERE thread_id = %(t)s) AS c_bytes,"
            " (SELECT COALESCE(SUM(pg_column_size(blob)), 0) FROM checkpoint_blobs"
            "    WHERE thread_id = %(t)s) AS b_bytes,"
            " (SELECT COUNT(*) FROM checkpoint_writes WHERE thread_id = %(t)s) AS w_rows,"
            " (SELECT COALESCE(SUM(pg_column_size(blob)), 0) FROM checkpoint_writes"
            "    WHERE thread_id = %(t)s) AS w_bytes",
            {"t": thread_id},
        )
        row = cur.fetchone()
    return {
        "checkpoint_rows": int(row["c_rows"]),
        "write_rows": int(row["w_rows"]),
        "bytes": int(row["c_bytes"]) + int(row["b_bytes"]) + int(row["w_bytes"]),
    }
