"""A pool worker that dies by a signal (a native crash, a kill) does not cut a bench run short:
its task becomes an error row naming the signal (so a rerun with the same --out runs it again),
the pool restarts and the other tasks finish; past `Pool.max_restarts` breaks the driver gets a
`WorkerDiedError` naming the tasks left, recorded as errors too."""

from __future__ import annotations

import os
import signal
import time
from pathlib import Path
from typing import Any

import pytest

from worlds_flow.eval.workers import Pool, WorkerDiedError


def _fake_task(task: dict[str, Any]) -> dict[str, Any]:
    """A task runner the pool imports: an episode with ``kill`` kills its own worker with that
    signal (after touching ``mark``, when set); one with ``wait_for`` waits (bounded) for that
    file, so it is in flight on the other worker when the pool breaks."""
    ep = task["episode"]
    if ep.get("kill"):
        if ep.get("mark"):
            Path(ep["mark"]).touch()
        os.kill(os.getpid(), ep["kill"])
    if ep.get("wait_for"):
        for _ in range(600):  # at most 30 s
            if Path(ep["wait_for"]).exists():
                break
            time.sleep(0.05)
    return {"episode_id": ep["episode_id"], "arm": task["arm"]["name"], "status": "done"}


def _task(i: int, **ep: Any) -> dict[str, Any]:
    return {"episode": {"episode_id": f"d/{i:03d}", "map": "demo", **ep}, "arm": {"name": "k1"}}


@pytest.mark.parametrize(("workers", "sig"), [(1, signal.SIGSEGV), (2, signal.SIGKILL)])
def test_the_pool_restarts_and_the_dead_task_is_an_error_row_naming_the_signal(
        workers: int, sig: signal.Signals, tmp_path: Path) -> None:
    mark = str(tmp_path / "killed")
    tasks = [_task(0), _task(1, kill=int(sig), mark=mark), _task(2, wait_for=mark), _task(3),
             _task(4)]
    with Pool([], workers, task_fn=_fake_task, max_restarts=1) as ex:
        rows = list(ex.run(tasks))
        assert ex.restarts == 1
    done = sorted(r["episode_id"] for r in rows if r["status"] == "done")
    died = [r for r in rows if r["status"] == "error"]
    assert done == ["d/000", "d/002", "d/003", "d/004"]  # each once: cut-off tasks ran again
    assert [r["episode_id"] for r in died] == ["d/001"]
    assert f"signal {int(sig)} ({sig.name})" in died[0]["error"]


def test_past_the_restart_limit_the_tasks_left_are_error_rows_and_named(tmp_path: Path) -> None:
    tasks = [_task(0, kill=int(signal.SIGKILL)), _task(1, kill=int(signal.SIGKILL)), _task(2)]
    rows: list[dict[str, Any]] = []
    with Pool([], 1, task_fn=_fake_task, max_restarts=1) as ex, \
            pytest.raises(WorkerDiedError) as err:
        rows.extend(ex.run(tasks))
    assert [r["status"] for r in rows] == ["error"] * 3
    assert all("signal 9 (SIGKILL)" in r["error"] for r in rows[:2])
    assert "not run" in rows[2]["error"] and rows[2]["episode_id"] == "d/002"
    assert "k1 d/002" in str(err.value) and "--out" in str(err.value)


_CRASH_IN_PROCESS = """
import os, signal, sys
from pathlib import Path
from worlds_flow.eval import workers
workers._run_task = lambda t: os.kill(os.getpid(), signal.SIGSEGV)
ex = workers.InProcess([])
ex.in_flight = Path(sys.argv[1])
list(ex.run([{"episode": {"episode_id": "d/007", "map": "demo"}, "arm": {"name": "k1"}}]))
"""


def test_an_in_process_run_killed_by_a_signal_is_named_by_the_next_run(tmp_path) -> None:
    """With one worker the driver dies with its task; the next run says which task it was."""
    import subprocess
    import sys

    from worlds_flow.eval.suite import IN_FLIGHT_FILE, report_died

    p = subprocess.run([sys.executable, "-c", _CRASH_IN_PROCESS, str(tmp_path / IN_FLIGHT_FILE)],
                       capture_output=True, timeout=120, check=False)
    assert p.returncode == -signal.SIGSEGV
    msg = report_died(tmp_path)
    assert msg is not None and "k1 d/007" in msg and "runs again" in msg
    assert report_died(tmp_path) is None  # said once
