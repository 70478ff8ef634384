"""A pool worker that dies by a signal (a native crash) does not cut a bench run short silently:
the finished tasks' rows come back, the tasks the broken pool left are recorded as errors (so a
rerun with the same --out runs them again) and the driver gets a `WorkerDiedError` naming them."""

from __future__ import annotations

import os
import signal
from typing import Any

import pytest

from worlds_flow.eval.workers import Pool, WorkerDiedError


def _fake_task(task: dict[str, Any]) -> dict[str, Any]:
    """A task runner the pool imports: an episode marked ``crash`` segfaults its worker."""
    ep = task["episode"]
    if ep.get("crash"):
        os.kill(os.getpid(), signal.SIGSEGV)
    return {"episode_id": ep["episode_id"], "arm": task["arm"]["name"], "status": "done"}


def _task(i: int, *, crash: bool = False) -> dict[str, Any]:
    return {"episode": {"episode_id": f"d/{i:03d}", "map": "demo", "crash": crash},
            "arm": {"name": "k1"}}


@pytest.mark.parametrize("workers", [1, 2])
def test_a_worker_killed_by_a_signal_records_its_task_and_names_it(workers: int) -> None:
    tasks = [_task(0), _task(1), _task(2, crash=True)]
    rows: list[dict[str, Any]] = []
    with Pool([], workers, task_fn=_fake_task) as ex, pytest.raises(WorkerDiedError) as err:
        # the first two finish before the crashing task is submitted
        rows.extend(ex.run(tasks[:2]))
        rows.extend(ex.run(tasks[2:]))
    done = [r["episode_id"] for r in rows if r["status"] == "done"]
    died = [r for r in rows if r["status"] == "error"]
    assert sorted(done) == ["d/000", "d/001"]
    assert [r["episode_id"] for r in died] == ["d/002"]
    assert "died" in died[0]["error"]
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
