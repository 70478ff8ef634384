"""The Ray backend of the benchmark workers (`eval.workers` holds the in-process one and the
process pool): N one-CPU actors warmed in their constructor, fed one task at a time (the next task
goes to whichever actor is free); ``address`` joins a running cluster. A local instance is started
for the actors' start-up (`LOCAL_RAY_CONFIG`, `local_ray_env`) and stopped without Ray's one-second
wait on its autoscaler monitor (`stop_local_ray`). Ray is an optional extra, imported only here
and only when this backend is entered."""

from __future__ import annotations

import os
import time
from collections.abc import Iterator, Sequence
from typing import Any

from worlds_flow.errors import ConfigError, WorldsError
from worlds_flow.eval.workers import (
    BARRIER_TIMEOUT_S,
    WORKER_MODULES,
    _run_task,
    spawn_env,
    thread_env,
    warm_up,
)

# A local Ray instance's raylet starts one worker process per CPU with itself (prestart), while
# ray.init still waits for its agents and the dashboard head; the actors then take those
# processes instead of each waiting for one of its own. They can only because the actors need
# no runtime_env (`local_ray_env`): a job's runtime_env gives its workers their own environment,
# so prestarted ones never match. Prestarting for the first driver is a second pool (off).
LOCAL_RAY_CONFIG: dict[str, Any] = {
    "enable_worker_prestart": True,
    "prestart_worker_first_driver": False,
    "preload_python_modules": list(WORKER_MODULES),
}


class _Actor:
    """The Ray actor body: warm at construction, then one task per call."""

    def __init__(self, samples: list[dict[str, Any]]) -> None:
        self.error: WorldsError | None = None
        try:
            self.info = warm_up(samples)
        except WorldsError as e:  # raised by ready(), so the driver gets the error itself
            self.error = e

    def ready(self) -> dict[str, Any]:
        if self.error is not None:
            raise self.error
        return self.info

    def run(self, task: dict[str, Any]) -> dict[str, Any]:
        import ray

        row = _run_task(task)
        row["ray_node"] = ray.get_runtime_context().get_node_id()  # where it ran, on a cluster
        return row


def local_ray_env() -> dict[str, str]:
    """The variables every Ray worker needs: the driver's WORLDS_* (runs folder, cache,
    checkpoint DSN) and one native thread per library. A local instance's workers are its
    raylet's children and inherit its environment, so `RayActors` sets these while ray.init
    spawns the raylet; a cluster's get them as the job's runtime_env."""
    env = {k: v for k, v in os.environ.items() if k.startswith("WORLDS_")}
    env.update(thread_env())
    return env


def stop_local_ray(ray: Any) -> None:
    """``ray.shutdown()`` of the instance this process started, its autoscaler monitor killed
    first. Shutdown stops the GCS before the monitor, whose SIGTERM handler then reports its own
    exit to the stopped GCS until Ray gives up after a one-second grace: a second of idle wall
    time at the end of every run. A local instance has nothing for the monitor to report."""
    node = getattr(getattr(getattr(ray, "_private", None), "worker", None), "_global_node", None)
    procs = getattr(node, "all_processes", None)
    for info in (procs.get("monitor", []) if isinstance(procs, dict) else []):
        proc = getattr(info, "process", None)
        if proc is not None and proc.poll() is None:
            proc.kill()
            proc.wait(timeout=10)
    ray.shutdown()


def _import_ray() -> Any:
    try:
        import ray
    except ImportError as e:
        raise ConfigError(
            "--executor ray needs the ray package",
            where="--executor",
            fix="pip install 'worlds-flow[ray]'",
        ) from e
    return ray


class RayActors:
    """N one-CPU actors on a local Ray instance (``address`` None) or a cluster. The driver's
    WORLDS_* variables travel to every worker (runs folder, cache, checkpoint DSN)."""

    def __init__(self, samples: Sequence[dict[str, Any]], workers: int,
                 address: str | None = None) -> None:
        self.samples = list(samples)
        self.workers = workers
        self.address = address or os.environ.get("RAY_ADDRESS")
        self.setup_s = 0.0
        self.ready_at = 0.0
        self.requested_at = 0.0  # epoch second the actors were asked for (Ray up by then)
        self.info: list[dict[str, Any]] = []
        self._started = False
        self._actors: list[Any] = []

    def __enter__(self) -> RayActors:
        ray = _import_ray()
        t0 = time.perf_counter()
        if not ray.is_initialized():
            if self.address:  # a cluster's workers get the variables through the job
                ray.init(address=self.address, log_to_driver=False,
                         runtime_env={"env_vars": local_ray_env()})
            else:
                with spawn_env(local_ray_env()):
                    ray.init(num_cpus=self.workers, include_dashboard=False, log_to_driver=False,
                             _system_config=LOCAL_RAY_CONFIG)
            self._started = True
        try:
            actor = ray.remote(num_cpus=1, max_restarts=1, max_task_retries=1)(_Actor)
            self.requested_at = time.time()
            self._actors = [actor.remote(self.samples) for _ in range(self.workers)]
            self.info = ray.get([a.ready.remote() for a in self._actors],
                                timeout=BARRIER_TIMEOUT_S)
        except ray.exceptions.GetTimeoutError:
            self.__exit__()
            cpus = ray.cluster_resources().get("CPU", 0) if ray.is_initialized() else "?"
            raise ConfigError(
                f"{self.workers} Ray workers (one CPU each) did not start in "
                f"{BARRIER_TIMEOUT_S:.0f} s; the cluster has {cpus} CPUs",
                where="--workers",
                fix="ask for at most as many workers as the cluster has CPUs, or add nodes",
            ) from None
        except ray.exceptions.RayError as e:
            self.__exit__()
            cause = getattr(e, "cause", None)
            if isinstance(cause, WorldsError):  # e.g. a map missing on a node
                raise cause from None
            raise
        except BaseException:
            self.__exit__()
            raise
        self.setup_s = time.perf_counter() - t0
        self.ready_at = time.time()
        return self

    def __exit__(self, *exc: object) -> None:
        ray = _import_ray()
        for a in self._actors:
            ray.kill(a)
        self._actors = []
        if self._started and ray.is_initialized():
            if self.address:
                ray.shutdown()  # only disconnects: the cluster keeps running
            else:
                stop_local_ray(ray)
        self._started = False

    def run(self, tasks: Sequence[dict[str, Any]]) -> Iterator[dict[str, Any]]:
        ray = _import_ray()
        queue = list(reversed(tasks))
        busy: dict[Any, Any] = {}  # object ref -> actor
        for a in self._actors:
            if queue:
                busy[a.run.remote(queue.pop())] = a
        while busy:
            ready, _ = ray.wait(list(busy), num_returns=1)
            for ref in ready:
                a = busy.pop(ref)
                if queue:
                    busy[a.run.remote(queue.pop())] = a
                yield ray.get(ref)
