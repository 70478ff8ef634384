"""`worlds bench run --ray-address` on a real two-node Ray cluster (tests/scale/ray_cluster.py):
runs written to one shared folder, checkpoints to the real PostgreSQL server; the driver killed
mid-benchmark and started again resumes (finished tasks are not re-run) and the results equal the
process pool's, task for task."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from collections.abc import Iterator
from pathlib import Path

import pytest
import yaml

from tests.scale.ray_cluster import RayCluster, ray_cli, start_cluster
from worlds_flow.eval.report import read_results
from worlds_flow.eval.suite import decision_fields, load_bench_config, run_suite
from worlds_flow.paths import REPO_ROOT

pytest.importorskip("ray", reason="ray is not installed (pip install 'worlds-flow[ray]')")
pytest.importorskip(
    "langgraph.checkpoint.postgres",
    reason="langgraph-checkpoint-postgres is not installed (pip install 'worlds-flow[postgres]')",
)
if ray_cli() is None:
    pytest.skip("the `ray` command is absent", allow_module_level=True)

EPISODES = 3
ARMS = ["k1", "nearest_match"]
TASKS = EPISODES * len(ARMS)


@pytest.fixture(scope="module")
def cluster() -> Iterator[RayCluster]:
    c = start_cluster(dict(os.environ))
    try:
        yield c
    finally:
        c.stop()
    assert not c.pids(), "ray processes outlived the cluster"


def _bench(path: Path, out: Path, mission: dict) -> Path:
    doc = {
        "name": "cluster",
        "episodes": [str(REPO_ROOT / "configs/bench/episodes/demo-v1.json")],
        "episodes_per_set": EPISODES,
        "arms": ARMS,
        "budgets": [200],
        "out": str(out),
        "mission": mission,
    }
    path.write_text(yaml.safe_dump(doc))
    return path


def _driver(cfg: Path, cluster: RayCluster) -> subprocess.Popen[str]:
    return subprocess.Popen(
        [sys.executable, "-m", "worlds_flow", "bench", "run", str(cfg), "--executor", "ray",
         "--workers", "2", "--ray-address", cluster.address, "-q"],
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=dict(os.environ))


def _actor_pids(cluster: RayCluster) -> list[int]:
    out = []
    for pid in cluster.pids():
        try:
            if b"ray::_Actor" in Path(f"/proc/{pid}/cmdline").read_bytes():
                out.append(pid)
        except OSError:
            pass
    return out


def test_cluster_bench_resumes_after_driver_kill_and_matches_the_pool(
    cluster: RayCluster, pg_dsn: str, tmp_path: Path
) -> None:
    shared = tmp_path / "shared"
    cfg = _bench(tmp_path / "bench.yaml", shared,
                 {"flow": {"seed": 0}, "checkpoint": {"dsn": pg_dsn}})
    results = shared / "results.jsonl"

    first = _driver(cfg, cluster)
    deadline = time.monotonic() + 300
    while len(read_results(results)) < 2:
        assert first.poll() is None, first.communicate()[1][-3000:]
        assert time.monotonic() < deadline, cluster.log_tail()
        time.sleep(0.2)
    first.send_signal(signal.SIGKILL)
    first.communicate(timeout=30)
    before = {(r["episode_id"], r["arm"]): r for r in read_results(results)}
    assert 2 <= len(before) < TASKS
    marks = {r["run_id"]: (shared / "runs" / r["run_id"] / "trace.jsonl").stat().st_mtime_ns
             for r in before.values()}
    deadline = time.monotonic() + 90  # Ray ends the dead driver's actors
    while _actor_pids(cluster):
        assert time.monotonic() < deadline, "actors of the killed driver still run"
        time.sleep(0.5)

    second = _driver(cfg, cluster)
    out, err = second.communicate(timeout=600)
    assert second.returncode == 0, err[-3000:]
    assert f"({len(before)} skipped as done, 0 errors)" in out, out[-2000:]
    rows = read_results(results)
    assert len(rows) == TASKS and all(r["status"] == "done" for r in rows), rows
    assert len({r["ray_node"] for r in rows}) == 2  # both nodes ran tasks
    for rid, mtime in marks.items():  # finished tasks were not touched again
        assert (shared / "runs" / rid / "trace.jsonl").stat().st_mtime_ns == mtime, rid
    assert not list(shared.rglob("*.sqlite"))

    import psycopg

    with psycopg.connect(pg_dsn) as conn:
        threads = {t for (t,) in conn.execute("SELECT DISTINCT thread_id FROM checkpoints")}
    assert {r["run_id"] for r in rows if r["arm"] == "k1"} <= threads

    pool_cfg, base = load_bench_config(_bench(tmp_path / "pool.yaml", tmp_path / "pool",
                                              {"flow": {"seed": 0}}))
    s = run_suite(pool_cfg, base, executor="local", workers=2, progress=False)
    pool = read_results(Path(s["results"]))
    key = lambda r: (r["episode_id"], r["arm"])  # noqa: E731
    assert {key(r): decision_fields(r) for r in rows} == {key(r): decision_fields(r) for r in pool}
