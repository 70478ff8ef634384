"""What a benchmark worker pays per episode on storage: checkpoints committed without an fsync
each (WAL + synchronous=NORMAL, still durable against a killed process), usage snapshots
rewritten only when they change and without an fsync, and the task thread's time split into
CPU, run-queue wait and blocked."""

from __future__ import annotations

import os
import subprocess
import sys
import time
from pathlib import Path

import pytest

from worlds_flow.checkpoint import _open_sqlite
from worlds_flow.fileio import atomic_write_text
from worlds_flow.runfolder import RunFolder


def test_checkpoint_writer_uses_wal_without_fsync_per_commit(tmp_path: Path) -> None:
    conn = _open_sqlite(tmp_path / "c.sqlite", read_only=False)
    try:
        assert conn.execute("PRAGMA journal_mode").fetchone()[0] == "wal"
        assert conn.execute("PRAGMA synchronous").fetchone()[0] == 1  # NORMAL
    finally:
        conn.close()


def test_commits_survive_a_killed_writer(tmp_path: Path) -> None:
    """A process SIGKILLed right after its commits returned: every commit is in the file."""
    db = tmp_path / "k.sqlite"
    code = (
        "import os, signal, sys\n"
        "from worlds_flow.checkpoint import _open_sqlite\n"
        "from pathlib import Path\n"
        "c = _open_sqlite(Path(sys.argv[1]), read_only=False)\n"
        "c.execute('CREATE TABLE t (i INTEGER)'); c.commit()\n"
        "for i in range(50):\n"
        "    c.execute('INSERT INTO t VALUES (?)', (i,)); c.commit()\n"
        "os.kill(os.getpid(), signal.SIGKILL)\n"
    )
    p = subprocess.run([sys.executable, "-c", code, str(db)], timeout=60)
    assert p.returncode == -9
    conn = _open_sqlite(db, read_only=False)
    try:
        assert conn.execute("SELECT count(*) FROM t").fetchone()[0] == 50
    finally:
        conn.close()


def test_usage_snapshot_written_only_when_changed_and_unsynced(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    synced: list[int] = []
    real = os.fsync
    monkeypatch.setattr(os, "fsync", lambda fd: synced.append(fd) or real(fd))
    run = RunFolder("r1", tmp_path)
    run.save_usage("s", {"requests": 1})
    f = tmp_path / "r1" / "usage" / "s.json"
    first = f.stat().st_mtime_ns
    time.sleep(0.01)
    run.save_usage("s", {"requests": 1})  # unchanged: not rewritten
    assert f.stat().st_mtime_ns == first
    run.save_usage("s", {"requests": 2})
    assert run.usage_sessions() == [{"requests": 2}]
    assert synced == []
    atomic_write_text(tmp_path / "durable.txt", "x")  # the default still syncs
    assert len(synced) == 1


def test_task_rows_split_wall_time_into_cpu_wait_and_blocked() -> None:
    from worlds_flow.eval.throughput import thread_sched

    s0 = thread_sched()
    if s0 is None:
        pytest.skip("no /proc/thread-self/schedstat on this system")
    deadline = time.perf_counter() + 10.0
    while (s1 := thread_sched()) is not None and s1[0] - s0[0] < 0.02:  # busy: on a CPU
        assert time.perf_counter() < deadline
    assert s1 is not None
    t = time.perf_counter()
    time.sleep(0.1)
    wall = time.perf_counter() - t
    s2 = thread_sched()
    assert s2 is not None
    blocked = wall - (s2[0] - s1[0]) - (s2[1] - s1[1])
    assert blocked >= 0.05  # the sleep counts as blocked, not as CPU or run-queue wait


_OPEN_TOGETHER = (
    "import sys, time\n"
    "from worlds_flow.checkpoint import open_run_store, open_saver\n"
    "from worlds_flow.config import CheckpointConfig\n"
    "cfg = CheckpointConfig(path=sys.argv[1])\n"
    "t0 = float(sys.argv[2])\n"
    "while time.time() < t0:\n"
    "    pass\n"
    "with open_saver(cfg), open_run_store(cfg):\n"
    "    pass\n"
    "print('ok')\n"
)


def test_workers_opening_a_fresh_database_together_all_get_it(tmp_path: Path) -> None:
    """Benchmark workers warming up at the same instant open one fresh checkpoints.sqlite; the
    switch to WAL needs the file to itself and SQLite refuses it at once ("database is locked")
    instead of waiting its busy timeout, so 1 of 4 workers failed on most fresh files."""
    for trial in range(3):
        db, t0 = tmp_path / f"fresh{trial}.sqlite", time.time() + 4.0
        procs = [subprocess.Popen([sys.executable, "-c", _OPEN_TOGETHER, str(db), str(t0)],
                                  stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
                 for _ in range(4)]
        outs = [p.communicate(timeout=120) for p in procs]
        failed = [err[-600:] for (out, err), p in zip(outs, procs, strict=True)
                  if p.returncode != 0 or out.strip() != "ok"]
        assert not failed, failed[0]
