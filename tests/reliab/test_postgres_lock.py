"""The run lock and bindings on a real PostgreSQL server (the same SQL as on SQLite): a second
writer from another process is refused with the holder's pid, a killed holder's lock is taken
over, a binding mismatch is refused, and several processes creating the tables at once on a fresh
database do not collide. Skipped with the reason when no server can start (tests/scale starts it
as in CI)."""

from __future__ import annotations

import os
import subprocess
import sys
from collections.abc import Iterator

import pytest

from worlds_flow.runstore import Binding, RunBindingError, RunBusyError

pytest.importorskip("psycopg", reason="psycopg is missing (pip install 'worlds-flow[postgres]')")


@pytest.fixture(scope="module")
def dsn() -> Iterator[str]:
    from tests.scale.pg_server import start_server, unavailable_reason

    why = unavailable_reason()
    if why:
        pytest.skip(why)
    server = start_server()
    try:
        yield server.create_database("t_reliab_lock")
    finally:
        server.stop()


HOLDER = """
import sys, time
from worlds_flow.checkpoint import open_run_store
from worlds_flow.config import CheckpointConfig
with open_run_store(CheckpointConfig(dsn=sys.argv[1])) as store, store.lock("pg-run"):
    print("locked", flush=True)
    time.sleep(120)
"""

OPENERS = """
import sys
from worlds_flow.checkpoint import open_run_store
from worlds_flow.config import CheckpointConfig
with open_run_store(CheckpointConfig(dsn=sys.argv[1])) as store:
    print("ok", store.holder("none"))
"""


def test_lock_and_binding_on_postgres(dsn: str) -> None:
    from worlds_flow.checkpoint import open_run_store
    from worlds_flow.config import CheckpointConfig

    # Tables created by several processes at once on the fresh database.
    procs = [subprocess.Popen([sys.executable, "-c", OPENERS, dsn], stdout=subprocess.PIPE,
                              stderr=subprocess.PIPE, text=True) for _ in range(4)]
    outs = [p.communicate(timeout=120) for p in procs]
    assert all(p.returncode == 0 for p in procs), [e[-1500:] for _, e in outs]

    holder = subprocess.Popen([sys.executable, "-c", HOLDER, dsn], stdout=subprocess.PIPE,
                              text=True)
    try:
        assert holder.stdout is not None and holder.stdout.readline().strip() == "locked"
        with open_run_store(CheckpointConfig(dsn=dsn)) as store:
            with pytest.raises(RunBusyError, match=f"pid {holder.pid}"), store.lock("pg-run"):
                pass
            from worlds_flow.checkpoint import redact_dsn

            assert store.where == redact_dsn(dsn)  # messages never carry a password
    finally:
        holder.kill()
        holder.wait(timeout=30)
    with open_run_store(CheckpointConfig(dsn=dsn)) as store:
        seen: list[str] = []
        with store.lock("pg-run", notify=seen.append):
            assert store.holder("pg-run").pid == os.getpid()
        assert seen and str(holder.pid) in seen[0]
        store.bind(Binding("pg-run", "cfgA", "priorA", "mission-a"))
        with pytest.raises(RunBindingError, match="mission-a"):
            store.bind(Binding("pg-run", "cfgB", "priorA", "mission-b"))
        assert store.binding("pg-run").config_hash == "cfgA"
