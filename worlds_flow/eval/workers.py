"""Long-lived benchmark workers: each pays its set-up once (process start, imports, map/prior load,
scene, observer/renderer, segmenter) and then runs many (episode, arm) tasks.

- `InProcess`: one worker, the driver itself (warmed up like the others, so 1 vs N compares
  like with like);
- `Pool`: N ``spawn`` processes of a `ProcessPoolExecutor` whose initializer warms each worker,
  then waits at a barrier until all N are warm, so the start-up phase ends at one measured moment;
  a worker ends without the interpreter's teardown of its heap (`end_without_teardown`);
- `eval.ray_actors.RayActors`: N Ray actors warmed the same way (`warm_up`, `_run_task`); which
  executor a run gets is `eval.executors.make_executor`.

Every executor is a context manager: entering starts and warms the workers (`setup_s` is how
long that took, `ready_at` the epoch second when the last one was warm), `run(tasks)` yields
result rows as they finish, in any order.

Each worker is one CPU: its native thread pools (OpenCV's parallel_for, OpenBLAS/OpenMP, torch)
are pinned to `WORKER_THREADS` before its first task (`pin_threads`), so N workers use N cores
and the one-worker baseline does not borrow a second core (OpenCV's pool spins with sched_yield
on every core it has). CP-SAT already runs one search worker (`planning.cover`).
"""

from __future__ import annotations

import importlib
import os
import shutil
import sys
import tempfile
import time
from collections.abc import Callable, Iterator, Sequence
from concurrent.futures import FIRST_COMPLETED, Future, ProcessPoolExecutor, wait
from concurrent.futures.process import BrokenProcessPool
from contextlib import contextmanager, suppress
from multiprocessing import get_context
from pathlib import Path
from typing import Any

from worlds_flow.errors import WorldsError
from worlds_flow.eval.worker_death import (
    POOL_ENDED,
    WorkerDiedError,
    culprits,
    died_row,
    died_why,
    how_it_ended,
    running,
    tracked,
)
from worlds_flow.fileio import atomic_write_text, dumps_json

WARM_LIMIT = 2  # distinct mission set-ups (map, scene, perception) warmed per worker
BARRIER_TIMEOUT_S = 900.0
MAX_POOL_RESTARTS = 3  # new pools after a worker's death, per run: a crash on every task stops
WORKER_THREADS = 1  # native threads per worker: one worker, one CPU
# Read by the native libraries when they load: set in a spawned worker's environment before it
# imports numpy/cv2 (and re-applied at run time by `pin_threads` for libraries already loaded).
THREAD_ENV = ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS",
              "NUMEXPR_NUM_THREADS", "VECLIB_MAXIMUM_THREADS", "OPENCV_FOR_THREADS_NUM")
_WORKER: dict[str, Any] = {}  # this process's worker record (pid, warm-up seconds, threads)
# What `warm_up` imports: the services, the task function, the runner and the heuristic agents
# (every backend's fallback), so no task imports any of the flow. A local Ray's workers import
# these while they wait for their actor, off the actors' start-up path.
WORKER_MODULES = ("worlds_flow.services", "worlds_flow.eval.suite", "worlds_flow.runner",
                  "worlds_flow.agents.heuristic")


def thread_env(n: int = WORKER_THREADS) -> dict[str, str]:
    """The environment that gives a new worker process ``n`` native threads per library."""
    return {k: str(n) for k in THREAD_ENV}


@contextmanager
def spawn_env(env: dict[str, str]) -> Iterator[None]:
    """``env`` in os.environ while worker processes are spawned (they copy it), then restored."""
    old = {k: os.environ.get(k) for k in env}
    os.environ.update(env)
    try:
        yield
    finally:
        for k, v in old.items():
            if v is None:
                os.environ.pop(k, None)
            else:
                os.environ[k] = v


def pin_threads(n: int = WORKER_THREADS) -> dict[str, Any]:
    """Limit this process's native thread pools to ``n`` threads; returns what each now has.
    Only libraries already imported are touched (torch is never imported for this)."""
    import cv2
    from threadpoolctl import threadpool_info, threadpool_limits

    cv2.setNumThreads(n)
    threadpool_limits(n)  # OpenBLAS / OpenMP / MKL loaded so far (numpy's, OpenCV's own)
    got: dict[str, Any] = {"cv2": cv2.getNumThreads()}
    for lib in threadpool_info():
        got[f"{lib['internal_api']}:{Path(lib['filepath']).name}"] = lib["num_threads"]
    torch = sys.modules.get("torch")
    if torch is not None:
        torch.set_num_threads(n)
        got["torch"] = torch.get_num_threads()
    return got


def setup_keys(tasks: Sequence[dict[str, Any]], limit: int = WARM_LIMIT) -> list[dict[str, Any]]:
    """The first ``limit`` tasks with distinct set-ups (tasks come grouped by episode set, so
    these are the maps a worker meets first; later maps load once, on first use)."""
    from worlds_flow.eval.arms import ArmSpec, mission_doc
    from worlds_flow.eval.episodes import Episode

    seen: set[str] = set()
    out: list[dict[str, Any]] = []
    for t in tasks:
        doc = mission_doc(Episode.model_validate(t["episode"]), ArmSpec.model_validate(t["arm"]),
                          t.get("mission"))
        m = doc["mission"]
        key = repr((m["map"], m.get("bbox"), m["scene_seed"], doc.get("perception"),
                    doc.get("contract")))
        if key not in seen:
            seen.add(key)
            out.append(t)
        if len(out) >= limit:
            break
    return out


def warm_up(samples: Sequence[dict[str, Any]]) -> dict[str, Any]:
    """Import the flow (`WORKER_MODULES`) and build the memoised services of each sample task's
    mission."""
    preloaded = all(m in sys.modules for m in WORKER_MODULES)  # imported before we were called
    for m in WORKER_MODULES:
        importlib.import_module(m)
    from worlds_flow import services
    from worlds_flow.config import config_from_dict
    from worlds_flow.eval.arms import ArmSpec, mission_doc
    from worlds_flow.eval.episodes import Episode
    from worlds_flow.eval.throughput import process_started_at

    t0 = time.perf_counter()
    for t in samples:
        os.environ["WORLDS_RUNS"] = t["runs_dir"]
        doc = mission_doc(Episode.model_validate(t["episode"]), ArmSpec.model_validate(t["arm"]),
                          t.get("mission"))
        services.warm_services(config_from_dict(doc, source="bench warm-up"))
    # After the warm-up: the segmenter may have loaded torch, the renderer OpenCV's pools.
    threads = pin_threads()
    _WORKER.update(pid=os.getpid(), warm_s=round(time.perf_counter() - t0, 3), threads=threads,
                   preloaded=preloaded, started_at=process_started_at())
    return dict(_WORKER)


def worker_info() -> dict[str, Any]:
    """This process's worker record (empty before `warm_up`)."""
    return dict(_WORKER)


def _run_task(task: dict[str, Any]) -> dict[str, Any]:
    from worlds_flow.eval.suite import run_task

    return run_task(task)


class InProcess:
    """One worker: the driver process. A native crash ends the driver with its task, so the task
    in flight is written to ``in_flight`` (when set) before it runs and removed after: the next
    run names the task that died (`eval.suite.report_died`)."""

    def __init__(self, samples: Sequence[dict[str, Any]]) -> None:
        self.samples = list(samples)
        self.in_flight: Path | None = None
        self.setup_s = 0.0
        self.ready_at = 0.0
        self.info: list[dict[str, Any]] = []

    def __enter__(self) -> InProcess:
        t0 = time.perf_counter()
        self.info = [warm_up(self.samples)]
        self.setup_s = time.perf_counter() - t0
        self.ready_at = time.time()
        return self

    def __exit__(self, *exc: object) -> None:
        return None

    def run(self, tasks: Sequence[dict[str, Any]]) -> Iterator[dict[str, Any]]:
        for t in tasks:
            if self.in_flight is not None:
                ep = t["episode"]
                atomic_write_text(self.in_flight, dumps_json(
                    {"episode_id": ep["episode_id"], "arm": t["arm"]["name"], "pid": os.getpid()}))
            row = _run_task(t)
            if self.in_flight is not None:
                self.in_flight.unlink(missing_ok=True)
            yield row


def end_without_teardown() -> None:
    """An atexit handler for a pool worker: flush what it wrote and end the process there, after
    the exit handlers registered later (they run first), without the interpreter's teardown.
    That teardown garbage-collects the whole warm heap (priors, scenes, renderers: 0.6 s on a quiet
    machine, seconds on a busy one) while `Pool.__exit__` waits for it, at the end of every run.
    The worker has sent its last result by then; a Ray actor is ended by a kill and pays none."""
    import logging

    logging.shutdown()
    for stream in (sys.stdout, sys.stderr):
        with suppress(OSError, ValueError):
            stream.flush()
    os._exit(0)


def _pool_init(samples: list[dict[str, Any]], barrier: Any) -> None:
    import atexit
    import faulthandler

    faulthandler.enable()  # a native crash prints this worker's Python stacks to its stderr
    atexit.register(end_without_teardown)
    try:
        warm_up(samples)
    except WorldsError as e:  # reported by the first ping, as the driver's own error
        _WORKER["error"] = e
    barrier.wait(BARRIER_TIMEOUT_S)


def _ping() -> dict[str, Any]:
    if "error" in _WORKER:
        raise _WORKER["error"]
    return worker_info()


class Pool:
    """N spawned worker processes (no forked threads or sqlite handles), warmed by the
    initializer; entering returns once every worker is warm. ``task_fn`` (module level, so a
    worker can import it) runs one task; tests pass a fake one."""

    def __init__(self, samples: Sequence[dict[str, Any]], workers: int,
                 task_fn: Callable[[dict[str, Any]], dict[str, Any]] = _run_task,
                 max_restarts: int = MAX_POOL_RESTARTS) -> None:
        self.samples = list(samples)
        self.workers = workers
        self.task_fn = task_fn
        self.max_restarts = max_restarts
        self.restarts = 0  # pools started after a break, over this executor's life
        self.setup_s = 0.0
        self.ready_at = 0.0
        self.info: list[dict[str, Any]] = []
        self._pool: ProcessPoolExecutor | None = None
        self._track: Path | None = None  # the workers' running-task files (`tracked`)

    def __enter__(self) -> Pool:
        t0 = time.perf_counter()
        self._track = Path(tempfile.mkdtemp(prefix="worlds-pool-"))
        self._start()
        self.setup_s = time.perf_counter() - t0
        self.ready_at = time.time()
        return self

    def _start(self) -> None:
        """A new executor whose workers are all warm (at entry, and after each break)."""
        ctx = get_context("spawn")
        barrier = ctx.Barrier(self.workers)
        self._pool = ProcessPoolExecutor(
            max_workers=self.workers, mp_context=ctx, initializer=_pool_init,
            initargs=(self.samples, barrier),
        )
        # Each worker passes the barrier only when all are warm, so one ping answered means all
        # are (and submitting `workers` pings makes the pool start all of its processes, here,
        # while the thread limits are in the environment they copy).
        with spawn_env(thread_env()):
            pings = [self._pool.submit(_ping) for _ in range(self.workers)]
        self.info = [p.result(timeout=BARRIER_TIMEOUT_S) for p in pings]

    def __exit__(self, *exc: object) -> None:
        if self._pool is not None:
            self._pool.shutdown(wait=True, cancel_futures=True)
            self._pool = None
        if self._track is not None:
            shutil.rmtree(self._track, ignore_errors=True)
            self._track = None

    def _broken(self) -> dict[int, int | None]:
        """Shut the broken executor down (it has ended and joined its workers); pid -> exit
        code of each of its workers."""
        assert self._pool is not None
        procs = dict(getattr(self._pool, "_processes", None) or {})  # no public accessor
        self._pool.shutdown(wait=True, cancel_futures=True)
        self._pool = None
        return {pid: p.exitcode for pid, p in procs.items()}

    def run(self, tasks: Sequence[dict[str, Any]]) -> Iterator[dict[str, Any]]:
        """Yield each task's row. When a worker dies the pool breaks: its task becomes an error
        row naming the signal, a new pool is started (at most `max_restarts` times in all, each
        logged on stderr) and the tasks the break cut off or left queued run on it."""
        assert self._pool is not None and self._track is not None, "use Pool as a context manager"
        left = list(range(len(tasks)))
        while left:
            track = str(self._track)
            fut: dict[Future[dict[str, Any]], int] = {
                self._pool.submit(tracked, self.task_fn, track, i, tasks[i]): i for i in left}
            pending = set(fut)
            cut: list[int] = []
            while pending:
                finished, pending = wait(pending, return_when=FIRST_COMPLETED)
                for f in finished:
                    if isinstance(f.exception(), BrokenProcessPool):
                        cut.append(fut[f])
                    else:
                        yield f.result()
            if not cut:
                return
            codes = self._broken()
            at = running(self._track)
            dead = culprits(codes, at)
            pid_of = {i: pid for pid, i in at.items()}
            for i, code in sorted(dead.items()):
                yield died_row(tasks[i], died_why(code, pid_of[i]))
            left = sorted(set(cut) - set(dead))
            ends = ", ".join(f"pid {pid} {how_it_ended(c)}" for pid, c in sorted(codes.items())
                             if c != POOL_ENDED) or "no worker but by the pool's SIGTERM"
            if self.restarts >= self.max_restarts:
                why = (f"not run: the worker pool broke {self.restarts + 1} times, over the "
                       f"limit of {self.max_restarts} restarts ({ends})")
                yield from (died_row(tasks[i], why) for i in left)
                raise WorkerDiedError([tasks[i] for i in sorted(set(cut))], self.restarts)
            self.restarts += 1
            print(f"[bench] a worker died ({ends}); restarting the pool ({self.restarts} of at "
                  f"most {self.max_restarts}) for the {len(left)} task(s) it left",
                  file=sys.stderr, flush=True)
            self._start()
