"""What a pool worker's death leaves behind, so a bench run can carry on after it.

A worker that dies by a signal (a native crash, the OOM killer, a kill) breaks the whole
`ProcessPoolExecutor`: every unfinished future fails alike with `BrokenProcessPool`, and the pool
then ends its other workers with SIGTERM. To tell the task that died from the ones that were only
cut off or still queued, each worker names the task it runs in a file of its own (`tracked`,
``<pid>.json`` in a folder of the pool's); after the break the workers' exit codes say which of
them died first (`culprits`): its task becomes an error row naming the signal (`died_row`), the
others run again on a new pool.
"""

from __future__ import annotations

import json
import os
import signal
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

from worlds_flow.errors import WorldsError
from worlds_flow.fileio import atomic_write_text

POOL_ENDED = -signal.SIGTERM  # how the pool itself ends the workers it leaves after a break


def tracked(task_fn: Callable[[dict[str, Any]], dict[str, Any]], folder: str, index: int,
            task: dict[str, Any]) -> dict[str, Any]:
    """Run one task in a pool worker with its index in ``folder/<pid>.json`` while it runs."""
    path = Path(folder) / f"{os.getpid()}.json"
    atomic_write_text(path, json.dumps({"index": index}), sync=False)
    try:
        return task_fn(task)
    finally:
        path.unlink(missing_ok=True)


def running(folder: Path) -> dict[int, int]:
    """pid -> index of the task each worker was running when the pool broke (files left)."""
    out: dict[int, int] = {}
    for p in folder.glob("*.json"):
        try:
            out[int(p.stem)] = int(json.loads(p.read_text(encoding="utf-8"))["index"])
        except (OSError, ValueError, KeyError, TypeError):  # cut mid-write by the kill
            continue
        p.unlink(missing_ok=True)
    return out


def how_it_ended(exitcode: int | None) -> str:
    """A worker's end in words: the signal's number and name, or the exit code."""
    if exitcode is None:
        return "an unknown end"
    if exitcode < 0:
        try:
            name = signal.Signals(-exitcode).name
        except ValueError:
            name = "an unknown signal"
        return f"signal {-exitcode} ({name})"
    return f"exit code {exitcode}"


def culprits(codes: dict[int, int | None], running_at: dict[int, int]) -> dict[int, int | None]:
    """index -> exit code of the tasks whose worker died under them: a worker that ended other
    than by the pool's own SIGTERM. Tasks of workers the pool ended were only cut off."""
    return {i: codes.get(pid) for pid, i in running_at.items()
            if codes.get(pid) != POOL_ENDED}


def died_row(task: dict[str, Any], why: str) -> dict[str, Any]:
    """The results.jsonl row of a task whose worker process died under it (or that the pool left
    unrun): an error row, so a rerun with the same --out runs it again."""
    ep = task["episode"]
    return {"episode_id": ep["episode_id"], "arm": task["arm"]["name"], "map": ep.get("map"),
            "target_kind": ep.get("target_kind"), "status": "error", "error": why}


def died_why(exitcode: int | None, pid: int) -> str:
    return (f"worker process {pid} died by {how_it_ended(exitcode)} during this task (a native "
            f"crash, the OOM killer or a kill; faulthandler wrote its stack to stderr)")


class WorkerDiedError(WorldsError):
    """Pool workers died more often than the pool restarts (`Pool.max_restarts`); the tasks the
    last broken pool left are recorded as errors in results.jsonl, the finished ones kept."""

    def __init__(self, tasks: Sequence[dict[str, Any]], restarts: int) -> None:
        names = ", ".join(f"{t['arm']['name']} {t['episode']['episode_id']}" for t in tasks[:8])
        more = f" (+{len(tasks) - 8} more)" if len(tasks) > 8 else ""
        super().__init__(
            f"a worker process died by a signal (a native crash or a kill) after {restarts} pool "
            f"restart(s), the limit; these tasks were left unrun: {names}{more}",
            where="worlds bench run (local process pool)",
            fix="rerun the same command with the same --out: finished tasks in results.jsonl "
                "are skipped, the ones recorded as errors run again",
        )
