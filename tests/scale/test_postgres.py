"""PostgresSaver against a real PostgreSQL server (tests/scale/pg_server.py): every state type
round-trips; kill -9 then resume; several runs in parallel processes sharing one fresh database
(their schema set-ups race); `worlds runs` / `worlds inspect` read runs checkpointed there."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
from pathlib import Path

import pytest

from tests.flow.support import FAST_MISSION, MISSION
from tests.flow.test_state_roundtrip import read_back_in_fresh_process, write_samples
from tests.scale.pg_server import PgServer
from worlds_flow.config import CheckpointConfig
from worlds_flow.context import KILL_AT_STOP_ENV
from worlds_flow.runfolder import RunFolder

pytest.importorskip(
    "langgraph.checkpoint.postgres",
    reason="langgraph-checkpoint-postgres is not installed (pip install 'worlds-flow[postgres]')",
)


def _worlds(args: list[str], env: dict[str, str], timeout: float = 240) -> subprocess.Popen[str]:
    return subprocess.Popen([sys.executable, "-m", "worlds_flow", *args], env=env,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)


def _done(p: subprocess.Popen[str], timeout: float = 300) -> tuple[int, str, str]:
    try:
        out, err = p.communicate(timeout=timeout)
    except subprocess.TimeoutExpired:
        p.kill()
        out, err = p.communicate()
    return p.returncode, out, err


def _run(args: list[str], env: dict[str, str]) -> tuple[int, str, str]:
    return _done(_worlds(args, env))


@pytest.fixture
def env(tmp_path: Path) -> dict[str, str]:
    return {**os.environ, "WORLDS_RUNS": str(tmp_path / "runs")}


@pytest.mark.parametrize("strict", ["true", "false"])
def test_every_state_type_roundtrips_through_postgres(pg_server: PgServer, strict: str) -> None:
    ck = CheckpointConfig(dsn=pg_server.create_database(f"t_roundtrip_{strict}"))
    write_samples(ck)
    read_back_in_fresh_process(ck, strict)


def test_kill_then_resume_runs_and_inspect_against_postgres(
    pg_dsn: str, env: dict[str, str]
) -> None:
    ck = f"checkpoint.dsn={pg_dsn}"
    rc, out, err = _run(["run", str(MISSION), "--run-id", "whole", "--set", ck, "--json"], env)
    assert rc == 0, err[-3000:]
    base = json.loads(out)
    assert base["stops"] >= 1
    kill_at = 1 if base["stops"] >= 2 else 0  # the second stop when there is one
    # No SQLite file anywhere: the checkpoints went to the server.
    assert not list(Path(env["WORLDS_RUNS"]).rglob("*.sqlite"))

    rc, out, err = _run(["run", str(MISSION), "--run-id", "killed", "--set", ck],
                        {**env, KILL_AT_STOP_ENV: str(kill_at)})
    assert rc == -signal.SIGKILL, err[-3000:]
    run = RunFolder("killed", Path(env["WORLDS_RUNS"]))
    assert run.result() is None and run.node_counts()["observe"] == kill_at

    rc, out, err = _run(["runs", "--json"], env)
    assert rc == 0, err
    status = {r["run_id"]: r["status"] for r in json.loads(out)}
    assert status == {"whole": "finished", "killed": "interrupted"}

    rc, out, err = _run(["resume", "killed", "--json"], env)
    assert rc == 0, err[-3000:]
    r = json.loads(out)
    assert r["resumed"] is True
    for k in ("status", "target_id", "target_xy", "via", "stops", "passes"):
        assert r[k] == base[k], k
    assert "reason" not in r["calls"] and "tour" not in r["calls"]
    assert r["calls"]["observe"] == base["stops"] - kill_at
    # Model usage adds up the killed process's steps and the resumed one's: the same as one run.
    assert r["usage"]["total"]["requests"] == base["usage"]["total"]["requests"]
    assert r["usage"].keys() == base["usage"].keys()
    assert run.node_counts() == RunFolder("whole", Path(env["WORLDS_RUNS"])).node_counts()

    rc, out, err = _run(["inspect", "killed", "--history", "--json"], env)
    assert rc == 0, err[-3000:]
    info = json.loads(out)
    assert info["result"]["target_id"] == base["target_id"]
    assert info["metadata"]["run_id"] == "killed" and info["metadata"].get("resumed") is True
    ids = [h["checkpoint_id"] for h in info["history"]]
    assert len(ids) == len(set(ids)) > 5 and info["next"] == []
    stats = info["checkpoint_stats"]
    assert stats["checkpoint_rows"] == len(ids) and stats["bytes"] > 0
    rc, out, err = _run(["runs"], env)
    assert rc == 0 and "killed" in out and "interrupted" not in out, out + err


def test_parallel_runs_share_one_fresh_database(pg_server: PgServer, env: dict[str, str]) -> None:
    """Four processes start on an empty database at once: the schema set-up races (without a lock
    PostgresSaver.setup() fails with duplicate-key errors), then four threads write side by side."""
    dsn = pg_server.create_database("t_parallel")
    n = 4
    procs = [
        _worlds(["run", str(FAST_MISSION), "--run-id", f"p{i}", "--set", f"checkpoint.dsn={dsn}",
                 "--json"], env)
        for i in range(n)
    ]
    outs = [_done(p) for p in procs]
    for rc, _, err in outs:
        assert rc == 0, err[-3000:]
    results = [json.loads(out) for _, out, _ in outs]
    decided = {(r["status"], r["target_id"], tuple(r["target_xy"] or ()), r["stops"])
               for r in results}
    assert len(decided) == 1, decided  # same mission and seed: one decision, no cross-talk

    import psycopg

    with psycopg.connect(dsn) as conn:
        rows = dict(conn.execute(
            "SELECT thread_id, COUNT(*) FROM checkpoints GROUP BY thread_id").fetchall())
        versions = conn.execute("SELECT COUNT(*), COUNT(DISTINCT v) FROM checkpoint_migrations"
                                ).fetchone()
    assert set(rows) == {f"p{i}" for i in range(n)}
    assert len(set(rows.values())) == 1  # every thread wrote the same number of checkpoints
    assert versions[0] == versions[1]  # each migration recorded once


_SETUP_AT_ONCE = """
import sys, time
from worlds_flow.checkpoint import open_saver
from worlds_flow.config import CheckpointConfig
time.sleep(max(0.0, float(sys.argv[2]) - time.time()))
with open_saver(CheckpointConfig(dsn=sys.argv[1])):
    print("SETUP-OK")
"""


def test_schema_setup_started_together_on_a_fresh_database(pg_server: PgServer) -> None:
    """Six processes set the schema up at the same instant (PostgresSaver.setup() alone fails here
    with 'duplicate key ... checkpoint_migrations' in most of them)."""
    import time

    dsn = pg_server.create_database("t_setup_race")
    at = time.time() + 4.0  # after every interpreter has imported
    procs = [subprocess.Popen([sys.executable, "-c", _SETUP_AT_ONCE, dsn, str(at)],
                              stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
             for _ in range(6)]
    outs = [_done(p, timeout=120) for p in procs]
    failed = [err.strip().splitlines()[-1:] for rc, out, err in outs if "SETUP-OK" not in out]
    assert not failed, failed


def test_unreachable_server_is_a_clear_error(
    env: dict[str, str], capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    from tests.scale.pg_server import free_port
    from worlds_flow.cli import main

    monkeypatch.setenv("WORLDS_RUNS", env["WORLDS_RUNS"])
    dsn = f"postgresql://worlds:secret@127.0.0.1:{free_port()}/nowhere"
    assert main(["run", str(FAST_MISSION), "--run-id", "x", "--set", f"checkpoint.dsn={dsn}"]) == 2
    err = capsys.readouterr().err
    assert "checkpoint.dsn: cannot connect to the PostgreSQL checkpointer" in err
    assert "secret" not in err and "worlds:***@127.0.0.1" in err
    assert "Traceback" not in err
    # Nothing was left behind: the same run id starts cleanly once the DSN is right.
    assert not (Path(env["WORLDS_RUNS"]) / "x").exists()


_HOLD_LOCK = """
import sys, time
from worlds_flow.checkpoint import open_run_store
from worlds_flow.config import CheckpointConfig
with open_run_store(CheckpointConfig(dsn=sys.argv[1])) as store, store.lock(sys.argv[2]):
    print("LOCKED", flush=True)
    time.sleep(600)
"""


def test_run_lock_and_binding_live_in_postgres(
    pg_dsn: str, env: dict[str, str], tmp_path: Path
) -> None:
    """The per-run writer lock and the run/mission binding (issue 12) on the server: a second
    writer is refused while the first lives, a SIGKILLed holder's lock is taken over, and another
    runs folder sharing the database cannot reuse a run id for another mission."""
    ck = f"checkpoint.dsn={pg_dsn}"
    holder = subprocess.Popen([sys.executable, "-c", _HOLD_LOCK, pg_dsn, "locked"],
                              stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        assert holder.stdout is not None and holder.stdout.readline().strip() == "LOCKED"
        rc, out, err = _run(["run", str(FAST_MISSION), "--run-id", "locked", "--set", ck], env)
        assert rc == 2, err[-2000:]
        assert f"is being written by pid {holder.pid}" in err and "Traceback" not in err
    finally:
        holder.send_signal(signal.SIGKILL)
        holder.communicate(timeout=30)
    # The holder died without releasing: its row is stale and the next writer takes over.
    rc, out, err = _run(["run", str(FAST_MISSION), "--run-id", "locked", "--set", ck, "--json"],
                        env)
    assert rc == 0, err[-2000:]
    assert json.loads(out)["status"] in ("committed", "no_commitment")

    other = {**env, "WORLDS_RUNS": str(tmp_path / "other-lab")}
    rc, out, err = _run(["run", str(MISSION), "--run-id", "locked", "--set", ck], other)
    assert rc == 2, err[-2000:]
    assert "run id 'locked'" in err and "Traceback" not in err
    assert not (tmp_path / "other-lab" / "locked").exists()
