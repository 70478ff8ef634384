"""How the benchmark's workers start and end (`eval.workers`): a local Ray instance hands its
actors the worker processes its raylet prestarted, which already imported the flow, with the
variables in their inherited environment (no runtime_env), and is stopped without waiting on its
autoscaler monitor; a warm worker's tasks import nothing of the flow; a pool worker ends without
the interpreter's teardown of its warm heap."""

from __future__ import annotations

import os
import sys
from pathlib import Path
from typing import Any

import pytest

from worlds_flow.eval.arms import ARMS
from worlds_flow.eval.episodes import Episode
from worlds_flow.eval.ray_actors import RayActors
from worlds_flow.eval.suite import plan_tasks
from worlds_flow.eval.workers import WORKER_MODULES, Pool, setup_keys
from worlds_flow.records import Pose


class _Stop(Exception):
    pass


def test_local_ray_prestarts_preloading_workers_that_inherit_the_variables(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    """What `RayActors` asks a local ray.init for: one CPU per worker, no dashboard, no logs to
    the driver, prestarted workers that import the flow, and no runtime_env (a job's runtime_env
    keeps prestarted workers from matching); the WORLDS_* and thread variables are in the
    environment the raylet is spawned with, and only while it is."""
    ray = pytest.importorskip("ray", reason="ray is not installed (pip install 'worlds-flow[ray]')")
    monkeypatch.setenv("WORLDS_PROBE", "seen")
    monkeypatch.delenv("OMP_NUM_THREADS", raising=False)
    monkeypatch.delenv("RAY_ADDRESS", raising=False)
    seen: dict[str, Any] = {}

    def init(**kw: Any) -> None:
        seen.update(kw=kw, env={k: os.environ.get(k) for k in ("WORLDS_PROBE", "OMP_NUM_THREADS")})
        raise _Stop

    monkeypatch.setattr(ray, "is_initialized", lambda: False)
    monkeypatch.setattr(ray, "init", init)
    with pytest.raises(_Stop):
        RayActors([], 2).__enter__()
    kw = seen["kw"]
    assert "runtime_env" not in kw and "address" not in kw, kw
    assert kw["num_cpus"] == 2 and kw["include_dashboard"] is False
    assert kw["log_to_driver"] is False
    cfg = kw["_system_config"]
    assert cfg["enable_worker_prestart"] is True
    assert set(cfg["preload_python_modules"]) == set(WORKER_MODULES)
    assert seen["env"] == {"WORLDS_PROBE": "seen", "OMP_NUM_THREADS": "1"}
    assert "OMP_NUM_THREADS" not in os.environ  # restored once the raylet is spawned


def test_ray_actors_run_in_prestarted_workers_and_stop_without_the_monitor(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    """A real local instance: each actor runs in a process that was there before the actors
    were asked for and had imported the flow, and sees the driver's variables; on exit the
    autoscaler monitor is already gone when ray.shutdown runs (else shutdown stops the GCS first
    and then waits out the monitor's grace), and nothing of Ray is left."""
    ray = pytest.importorskip("ray", reason="ray is not installed (pip install 'worlds-flow[ray]')")
    monkeypatch.delenv("RAY_ADDRESS", raising=False)
    monkeypatch.setenv("WORLDS_PROBE", "seen")
    at_shutdown: list[bool] = []
    shutdown = ray.shutdown

    def recording_shutdown(**kw: Any) -> None:
        node = ray._private.worker._global_node
        at_shutdown.extend(i.process.poll() is None for i in node.all_processes["monitor"])
        shutdown(**kw)

    monkeypatch.setattr(ray, "shutdown", recording_shutdown)
    with RayActors([], 2) as ex:
        assert len(ex.info) == 2 and len({i["pid"] for i in ex.info}) == 2
        for info in ex.info:
            assert info["preloaded"] is True, info
            assert info["started_at"] is not None and info["started_at"] < ex.requested_at, (
                info, ex.requested_at)
        probe = ray.remote(num_cpus=0)(lambda: os.environ.get("WORLDS_PROBE"))
        assert ray.get(probe.remote()) == "seen"
        monitor = ray._private.worker._global_node.all_processes["monitor"][0].process
    assert at_shutdown == [False]  # the monitor was stopped before ray.shutdown ran
    assert monitor.poll() is not None
    assert not ray.is_initialized()


class _AtTeardown:
    """Writes its file when the interpreter's teardown frees it."""

    def __init__(self, path: str) -> None:
        self.path = path

    def __del__(self) -> None:
        Path(self.path).write_text("torn down", encoding="utf-8")


_HELD: list[_AtTeardown] = []


def _hold_until_exit(path: str) -> int:
    _HELD.append(_AtTeardown(path))
    print("written by the worker, unflushed", end="")
    return os.getpid()


def test_pool_workers_end_without_tearing_down_their_heap(
    tmp_path: Path, capfd: pytest.CaptureFixture[str]
) -> None:
    """A pool worker's heap is left to the OS: an object it holds is never finalised, while
    what the worker printed is still flushed."""
    marker = tmp_path / "torn-down"
    with Pool([], 1) as ex:
        assert ex._pool is not None
        pid = ex._pool.submit(_hold_until_exit, str(marker)).result(timeout=120)
    assert pid != os.getpid()
    assert "written by the worker, unflushed" in capfd.readouterr().out
    assert not marker.exists()



def _flow_modules_a_task_imports(task: dict[str, Any]) -> list[str]:
    from worlds_flow.eval.workers import _run_task

    before = set(sys.modules)
    row = _run_task(task)
    assert row["status"] == "done", row
    return sorted(m for m in set(sys.modules) - before if m.startswith("worlds_flow"))


def test_a_warm_workers_first_task_imports_nothing_of_the_flow(tmp_path: Path) -> None:
    """The warm-up imports the runner and the agents too, so a worker's first episode pays only
    its own work (and a local Ray's preload takes those imports off the actors' start-up)."""
    ep = Episode(episode_id="w/0", instruction="the building with a white roof next to Ateneum",
                 map="demo", scene_seed=1, start=Pose(x=0.0, y=0.0, z=50.0, yaw_deg=0.0),
                 target_xy=(60.0, 120.0), target_kind="building")
    (tmp_path / "runs").mkdir()
    tasks, _ = plan_tasks("w", [ep], [ARMS["k1"]], tmp_path / "results.jsonl", budgets=[200],
                          mission={"flow": {"seed": 0}}, runs_dir=tmp_path / "runs")
    with Pool(setup_keys(tasks), 1) as ex:
        assert ex._pool is not None
        new = ex._pool.submit(_flow_modules_a_task_imports, tasks[0]).result(timeout=300)
    assert new == [], new
