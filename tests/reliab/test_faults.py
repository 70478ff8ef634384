"""Faults around run identity and storage (issue 12 items 1, 2, 8): reused run ids against a shared
checkpoint DB, two writers of one run, a killed run's lock, corrupt DBs and run files.

Before the fix a reused id returned another mission's stored decision with exit 0, and two
`worlds run` with one id both ran every stage into one thread."""

from __future__ import annotations

import json
import os
import signal
import socket
import sqlite3
import subprocess
import sys
import time
from pathlib import Path

import pytest

from tests.reliab.support import FAST, OTHER, assert_what_where_fix, console_script, worlds
from worlds_flow.checkpoint import open_run_store
from worlds_flow.config import CheckpointConfig
from worlds_flow.context import KILL_AT_STOP_ENV
from worlds_flow.runfolder import RunFolder
from worlds_flow.runstore import LOCKS_TABLE, RunBusyError


def _threads(db: Path, thread_id: str) -> int:
    with sqlite3.connect(db) as c:
        return c.execute("SELECT COUNT(*) FROM checkpoints WHERE thread_id = ?",
                         (thread_id,)).fetchone()[0]


@pytest.fixture(scope="module")
def shared(tmp_path_factory: pytest.TempPathFactory, shared_cache: Path) -> dict[str, Path]:
    """Mission FAST finished as run t1 in folder a/, its checkpoints in a DB shared with b/, c/."""
    base = tmp_path_factory.mktemp("shared-db")
    for d in "abc":
        (base / d).mkdir()
    r = worlds("run", FAST, "--set", "checkpoint.path=../s.sqlite", "--run-id", "t1", "-q",
               cwd=base / "a", env={"WORLDS_CACHE": str(shared_cache), "WORLDS_RUNS": "runs"})
    assert r.rc == 0 and "decision: commit" in r.out, str(r)
    return {"base": base, "db": base / "s.sqlite", "cache": shared_cache}


def _env(shared: dict[str, Path]) -> dict[str, str]:
    return {"WORLDS_CACHE": str(shared["cache"]), "WORLDS_RUNS": "runs"}


def test_reused_id_of_another_mission_on_a_shared_db_is_refused(shared: dict[str, Path]) -> None:
    before = _threads(shared["db"], "t1")
    r = worlds("run", OTHER, "--set", "checkpoint.path=../s.sqlite", "--run-id", "t1",
               cwd=shared["base"] / "b", env=_env(shared))
    assert_what_where_fix(r, "already names a checkpoint thread",
                          "mission helsinki-station-parking", "pick a new --run-id")
    assert "decision:" not in r.out  # never another mission's stored decision
    assert _threads(shared["db"], "t1") == before
    assert not (shared["base"] / "b" / "runs" / "t1").exists()  # no orphan folder either


def test_reused_id_with_another_config_is_refused(shared: dict[str, Path]) -> None:
    r = worlds("run", FAST, "--set", "checkpoint.path=../s.sqlite", "--set", "flow.seed=7",
               "--run-id", "t1", cwd=shared["base"] / "b", env=_env(shared))
    assert_what_where_fix(r, "config hash")


def test_same_mission_without_its_run_folder_is_refused(shared: dict[str, Path]) -> None:
    r = worlds("run", FAST, "--set", "checkpoint.path=../s.sqlite", "--run-id", "t1",
               cwd=shared["base"] / "c", env=_env(shared))
    assert_what_where_fix(r, "no run folder")


def test_same_mission_in_its_own_folder_returns_its_result(shared: dict[str, Path]) -> None:
    r = worlds("run", FAST, "--set", "checkpoint.path=../s.sqlite", "--run-id", "t1", "-q",
               cwd=shared["base"] / "a", env=_env(shared))
    assert r.rc == 0 and "stored result" in r.out, str(r)


def test_thread_from_before_bindings_is_checked_by_its_metadata(shared: dict[str, Path]) -> None:
    with sqlite3.connect(shared["db"]) as c:  # as if t1 were made before the bindings table
        c.execute("DELETE FROM worlds_run_bindings WHERE thread_id = 't1'")
    r = worlds("run", OTHER, "--set", "checkpoint.path=../s.sqlite", "--run-id", "t1",
               cwd=shared["base"] / "b", env=_env(shared))
    assert_what_where_fix(r, "config hash")


# --------------------------------------------------------------------------------------------
# One writer per run
# --------------------------------------------------------------------------------------------
HOLDER = """
import sys, time
from worlds_flow.checkpoint import open_run_store
from worlds_flow.config import CheckpointConfig
with open_run_store(CheckpointConfig(path=sys.argv[1])) as store, store.lock(sys.argv[2]):
    print("locked", flush=True)
    time.sleep(120)
"""


def test_second_writer_is_told_who_holds_the_run(tmp_path: Path) -> None:
    db = tmp_path / "runs" / "checkpoints.sqlite"
    db.parent.mkdir()
    holder = subprocess.Popen([sys.executable, "-c", HOLDER, str(db), "busy"],
                              stdout=subprocess.PIPE, text=True)
    try:
        assert holder.stdout is not None and holder.stdout.readline().strip() == "locked"
        r = worlds("run", FAST, "--run-id", "busy", env={"WORLDS_RUNS": str(tmp_path / "runs")})
        assert_what_where_fix(r, "is being written by", f"pid {holder.pid}", socket.gethostname(),
                              "worlds runs unlock busy")
        assert not RunFolder("busy", tmp_path / "runs").exists()
    finally:
        holder.kill()
        holder.wait(timeout=30)
    # The holder died without releasing: the next writer takes the stale lock over.
    with open_run_store(CheckpointConfig(path=str(db))) as store:
        seen: list[str] = []
        with store.lock("busy", notify=seen.append):
            assert store.holder("busy").pid == os.getpid()
        assert seen and "stale" in seen[0] and str(holder.pid) in seen[0]
        assert store.holder("busy") is None


def test_lock_rules_other_host_reused_pid_and_same_process(tmp_path: Path) -> None:
    db = tmp_path / "ck.sqlite"
    with open_run_store(CheckpointConfig(path=str(db))) as store:
        ins = f"INSERT INTO {LOCKS_TABLE} VALUES (?, ?, ?, ?, ?, ?)"
        store.conn.execute(ins, ("far", "t", "other-host", 1, time.time(), "worlds run"))
        with pytest.raises(RunBusyError, match="other-host"), store.lock("far"):
            pass
        # Our own pid, but the row predates this process: a pid reused since -> stale.
        store.conn.execute(ins, ("reused", "t", socket.gethostname(), os.getpid(), 1.0, "x"))
        with store.lock("reused") as tok:
            assert store.holder("reused").token == tok
        # The same process asking twice is a second writer, refused.
        with store.lock("twice"), pytest.raises(RunBusyError), store.lock("twice"):
            pass
        assert store.force_unlock("far").host == "other-host"


def test_two_runs_with_one_id_at_once_run_each_stage_once(tmp_path: Path) -> None:
    runs = tmp_path / "runs"
    env = {**os.environ, "WORLDS_RUNS": str(runs)}
    cmd = [console_script(), "run", str(FAST), "--run-id", "race", "-q"]
    first = subprocess.Popen(cmd, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                             text=True)
    db = runs / "checkpoints.sqlite"
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline:  # start the second once the first holds the lock
        try:
            with sqlite3.connect(db, timeout=5) as c:
                if c.execute(f"SELECT 1 FROM {LOCKS_TABLE} WHERE thread_id='race'").fetchone():
                    break
        except sqlite3.OperationalError:
            pass
        time.sleep(0.05)
    second = subprocess.run(cmd, env=env, capture_output=True, text=True, timeout=180)
    out1, err1 = first.communicate(timeout=180)
    assert first.returncode == 0 and "decision: commit" in out1, err1[-2000:]
    # The second either met the lock (told who holds it) or came after the first had finished
    # (then it got the stored result); it never ran a stage of its own.
    assert "Traceback" not in second.stderr
    if second.returncode == 2:
        assert "is being written by" in second.stderr and f"pid {first.pid}" in second.stderr
    else:
        assert second.returncode == 0 and "stored result" in second.stdout, second.stderr
    counts = RunFolder("race", runs).node_counts()
    assert counts["reason"] == 5 and counts["tour"] == 1 and counts["finalize"] == 1, counts


def test_killed_run_resumes_after_taking_over_its_lock(tmp_path: Path) -> None:
    runs = tmp_path / "runs"
    env = {"WORLDS_RUNS": str(runs)}
    killed = worlds("run", FAST, "--run-id", "k", env={**env, KILL_AT_STOP_ENV: "0"})
    assert killed.rc == -signal.SIGKILL, str(killed)
    with open_run_store(CheckpointConfig(path=str(runs / "checkpoints.sqlite"))) as store:
        assert store.holder("k") is not None  # left behind by the killed process
    r = worlds("resume", "k", env=env)
    assert r.rc == 0 and "decision: commit" in r.out, str(r)
    assert "took over the stale lock" in r.out
    assert json.loads((runs / "k" / "result.json").read_text())["status"] == "committed"


def test_run_killed_during_set_up_starts_over_under_its_id(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """Bound and a folder made, but killed before the first checkpoint (what `worlds bench run`
    meets after a crash): the same id starts over instead of being refused."""
    from worlds_flow.config import load_config
    from worlds_flow.runbinding import binding_of
    from worlds_flow.runner import run_mission

    runs = tmp_path / "runs"
    monkeypatch.setenv("WORLDS_RUNS", str(runs))
    cfg = load_config(FAST)
    db = runs / "checkpoints.sqlite"
    runs.mkdir()
    with open_run_store(CheckpointConfig(path=str(db))) as store:
        store.bind(binding_of(cfg, "setup", "p" * 64))
        RunFolder("setup", runs).create(cfg.to_yaml(), {"status": "running",
                                                       "checkpoint_db": store.where})
    r = run_mission(cfg, "setup")
    assert r.status == "committed" and not r.resumed
    with open_run_store(CheckpointConfig(path=str(db))) as store:
        assert store.binding("setup").prior_hash != "p" * 64
