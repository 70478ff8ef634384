"""The suite: paired tasks, results.jsonl, skip of finished tasks, resume of an interrupted flow
run (killed mid-tour), the Ray executor, and the CLI end to end on tiny demo episodes."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from worlds_flow.eval.arms import ARMS, run_id_for
from worlds_flow.eval.episodes import Episode, EpisodeSet, save_episode_set
from worlds_flow.eval.report import read_results
from worlds_flow.eval.suite import load_bench_config, plan_tasks, run_suite
from worlds_flow.paths import REPO_ROOT
from worlds_flow.records import Pose

# Two tiny demo episodes: a building and a vehicle, starts ~150 m from the target.
_EPISODES = [
    Episode(
        episode_id="tiny/0",
        instruction="the building with a white roof next to Ateneum",
        map="demo",
        scene_seed=1,
        start=Pose(x=0.0, y=0.0, z=50.0, yaw_deg=0.0),
        target_xy=(60.0, 120.0),
        target_kind="building",
    ),
    Episode(
        episode_id="tiny/1",
        instruction="a red car parked near Kiasma",
        map="demo",
        scene_seed=1,
        start=Pose(x=-100.0, y=50.0, z=50.0, yaw_deg=90.0),
        target_xy=(-150.0, 180.0),
        target_kind="vehicle",
    ),
]


def _bench(tmp_path: Path, arms: list[str], **extra) -> Path:
    save_episode_set(
        EpisodeSet(name="tiny", map="demo", episodes=tuple(_EPISODES)), tmp_path / "tiny.json"
    )
    doc = {
        "name": "tiny",
        "episodes": ["tiny.json"],
        "arms": arms,
        "budgets": [200, 100],
        "out": str(tmp_path / "out"),
        "mission": {"flow": {"seed": 0}},
        **extra,
    }
    p = tmp_path / "bench.yaml"
    p.write_text(yaml.safe_dump(doc))
    return p


def test_run_ids_derive_from_episode_and_arm() -> None:
    ids = {run_id_for("b", a, e) for a in ARMS for e in _EPISODES}
    assert len(ids) == len(ARMS) * len(_EPISODES)
    assert run_id_for("b", "k4", _EPISODES[0]) == "b.k4.tiny_0"


def test_suite_writes_rows_and_skips_finished(tmp_path: Path) -> None:
    cfg, base = load_bench_config(_bench(tmp_path, ["nearest_match", "commit_first"]))
    s = run_suite(cfg, base, progress=False)
    assert s["ran"] == 4 and s["errors"] == 0, read_results(Path(s["results"]))
    rows = read_results(Path(s["results"]))
    assert {(r["episode_id"], r["arm"]) for r in rows} == {
        (e.episode_id, a) for e in _EPISODES for a in ("nearest_match", "commit_first")
    }
    for r in rows:
        assert r["status"] == "done" and set(r["scores"]) == {"200", "100"}
        assert (Path(s["out"]) / "runs" / r["run_id"] / "outcome.json").is_file()
    cf = [r for r in rows if r["arm"] == "commit_first"]
    assert all(r["stops"] == 1 for r in cf if r["committed"])
    again = run_suite(cfg, base, progress=False)
    assert again["ran"] == 0 and again["skipped"] == 4
    # A lost row (or an error row) runs again; nothing else does.
    lines = Path(s["results"]).read_text().splitlines()
    Path(s["results"]).write_text("\n".join(lines[1:]) + "\n")
    third = run_suite(cfg, base, progress=False)
    assert third["ran"] == 1 and third["skipped"] == 3
    # Rescoring replays the recorded outcomes under other budgets; no policy runs.
    from worlds_flow.eval.suite import rescore

    r = rescore(cfg, base, budgets=[50])
    assert r["rescored"] == 4
    assert all(set(x["scores"]) == {"50"} for x in read_results(Path(s["results"])))
    tasks, skipped = plan_tasks(
        "tiny",
        _EPISODES,
        [ARMS["control"]],
        Path(s["results"]),
        budgets=[200],
        mission={},
        runs_dir=tmp_path,
    )
    assert len(tasks) == 2 and skipped == 0


def test_interrupted_flow_run_resumes(tmp_path: Path) -> None:
    """Kill a k1 task at its first stop; the rerun resumes that thread, no stage runs twice."""
    cfg, base = load_bench_config(_bench(tmp_path, ["k1"]))
    tasks, _ = plan_tasks(
        cfg.name,
        _EPISODES[:1],
        [ARMS["k1"]],
        tmp_path / "none.jsonl",
        budgets=[200],
        mission=cfg.mission,
        runs_dir=tmp_path / "out" / "runs",
    )
    code = (
        "import json, sys; from worlds_flow.eval.suite import run_task; "
        "run_task(json.loads(sys.argv[1]))"
    )
    env = {**os.environ, "WORLDS_KILL_AT_STOP": "0"}
    proc = subprocess.run(
        [sys.executable, "-c", code, json.dumps(tasks[0])],
        env=env,
        cwd=REPO_ROOT,
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert proc.returncode == -9, proc.stderr[-2000:]
    run_root = tmp_path / "out" / "runs" / run_id_for("tiny", "k1", _EPISODES[0])
    assert not (run_root / "result.json").exists()
    s = run_suite(cfg, base, episodes_limit=1, progress=False)
    assert s["ran"] == 1 and s["errors"] == 0, read_results(Path(s["results"]))
    manifest = json.loads((run_root / "run.json").read_text())
    assert "resumed" in manifest
    trace = [json.loads(ln) for ln in (run_root / "trace.jsonl").read_text().splitlines()]
    reason_calls = [t for t in trace if t["node"] == "reason"]
    assert len(reason_calls) == 1  # the Reasoner finished before the kill and did not re-run


def test_executors_decide_alike_and_warm_each_worker_once(tmp_path: Path) -> None:
    """A 2-process pool and 2 local Ray actors run the same tasks to the same rows; every worker
    builds its services (prior, scene, renderer, segmenter) before its first task, so no task
    builds any."""
    ray = pytest.importorskip("ray", reason="ray is not installed (pip install 'worlds-flow[ray]')")
    from worlds_flow.eval.suite import decision_fields
    from worlds_flow.services import service_builds

    cfg, base = load_bench_config(_bench(tmp_path, ["k1", "nearest_match"]))
    rows: dict[str, dict[tuple[str, str], dict]] = {}
    for kind, n in (("local", 2), ("ray", 2)):
        builds = service_builds()
        s = run_suite(cfg, base, executor=kind, workers=n, out_dir=tmp_path / f"{kind}-{n}",
                      progress=False)  # type: ignore[arg-type]
        got = read_results(Path(s["results"]))
        assert s["ran"] == 4 and all(r["status"] == "done" for r in got), got
        assert s["setup_s"] > 0 and s["steady_tasks_per_min"] >= s["tasks_per_min"]
        assert all(r["service_builds"] == 0 for r in got), [r["service_builds"] for r in got]
        assert all(r["pid"] != os.getpid() for r in got)  # ran in the workers
        # The driver loads no map, scene or SWS of its own: scoring happens in the workers.
        assert service_builds() == builds
        # Each worker runs one native thread per library (OpenCV, both OpenBLAS copies).
        assert len(s["worker_threads"]) == n
        for th in s["worker_threads"]:
            assert th["cv2"] == 1 and len(th) >= 2 and set(th.values()) == {1}, th
        assert {w["tasks"] for w in s["per_worker"]} <= {1, 2, 3, 4}
        assert sum(w["tasks"] for w in s["per_worker"]) == 4
        assert all(r["t_end"] >= r["t_start"] >= s["ready_at"] for r in got)
        assert all(r["task_blocked_s"] >= 0 and r["task_runq_s"] >= 0 for r in got)
        assert s["process_cpu_s"]["workers"] > 0
        assert "ray::IDLE" not in s["process_cpu_s"]  # no idle task workers beside the actors
        rows[f"{kind}-{n}"] = {(r["episode_id"], r["arm"]): decision_fields(r) for r in got}
    assert not ray.is_initialized()
    assert rows["ray-2"] == rows["local-2"]


def test_services_are_built_once_per_process(tmp_path: Path) -> None:
    """Two runs in one worker share the prior, the scene, the observer (its renderer rasterises
    the whole map) and the segmenter; each gets its own agents (usage is per run)."""
    from worlds_flow.config import config_from_dict
    from worlds_flow.eval.arms import mission_doc
    from worlds_flow.runfolder import RunFolder
    from worlds_flow.services import build_context, service_builds, warm_services

    cfg = config_from_dict(mission_doc(_EPISODES[0], ARMS["k1"], {}), source="test")
    warm_services(cfg)
    n = service_builds()
    a = build_context(cfg, RunFolder("a", tmp_path))
    b = build_context(cfg.model_copy(), RunFolder("b", tmp_path))
    assert service_builds() == n
    assert a.prior is b.prior and a.scene is b.scene
    assert a.observer is b.observer and a.segmenter is b.segmenter
    assert a.agents is not b.agents


def test_cli_bench_run_and_eval_score(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    from worlds_flow.cli import main

    cfg = _bench(tmp_path, ["k1", "nearest_match"])
    assert main(["bench", "run", str(cfg), "--episodes", "1", "-q"]) == 0
    out = capsys.readouterr().out
    assert "| K=1 | 1 |" in out and "Nearest map match" in out
    assert (tmp_path / "out" / "sr_by_arm.png").is_file()
    monkeypatch.setenv("WORLDS_RUNS", str(tmp_path / "out" / "runs"))
    rid = run_id_for("tiny", "k1", _EPISODES[0])
    assert main(["eval", "score", rid, "--budget", "200", "--budget", "50", "--json"]) == 0
    res = json.loads(capsys.readouterr().out)
    row = next(r for r in read_results(tmp_path / "out" / "results.jsonl") if r["arm"] == "k1")
    assert res["scores"]["200"] == row["scores"]["200"]
    assert res["scores"]["50"]["actions"] <= 50
    assert main(["eval", "score", "no-such-run"]) == 2


def test_worker_setup_error_reaches_the_driver_as_itself(tmp_path: Path) -> None:
    """A worker that cannot set up (a map missing on that machine) fails the benchmark with the
    error itself (what / where / fix), not a broken-pool traceback."""
    from worlds_flow.errors import WorldsError

    bad = _EPISODES[0].model_copy(update={"map": str(tmp_path / "gone.osm.pbf")})
    save_episode_set(EpisodeSet(name="bad", map="demo", episodes=(bad,)), tmp_path / "bad.json")
    p = tmp_path / "bad.yaml"
    p.write_text(yaml.safe_dump({"name": "bad", "episodes": ["bad.json"], "arms": ["k1"],
                                 "out": str(tmp_path / "out")}))
    cfg, base = load_bench_config(p)
    with pytest.raises(WorldsError, match="gone.osm.pbf' not found"):
        run_suite(cfg, base, executor="local", workers=2, progress=False)


def test_cli_bench_scaling_reports_ratios_ceiling_and_identical_decisions(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """`worlds bench scaling`: one worker in this process and a 2-process pool on the same tasks,
    the table (steady rate, CPU per episode in workers and driver, gaps, tail), the machine's
    own 2-process ceiling, the ratios, and the same decisions from both set-ups."""
    import re

    from worlds_flow.cli import main

    cfg = _bench(tmp_path, ["k1"])
    # This process already holds the episodes' services (as after an earlier repeat): the
    # one-worker baseline is still a fresh worker that pays its start-up, like the pool's.
    c, base = load_bench_config(cfg)
    run_suite(c, base, arms=["nearest_match"], out_dir=tmp_path / "warm", progress=False)
    assert main(["bench", "scaling", str(cfg), "--episodes", "2", "--repeats", "1",
                 "--executors", "local", "--out", str(tmp_path / "sc")]) == 0
    out = capsys.readouterr().out
    setup = re.search(r"repeat 1 local-1 +2 tasks: set-up ([0-9.]+) s", out)
    assert setup is not None and float(setup.group(1)) > 0.0, out
    rows = read_results(tmp_path / "sc" / "local-1" / "results.jsonl")
    assert rows and all(r["pid"] != os.getpid() for r in rows)  # not this driver
    assert "| local-1 |" in out and "| local-2 |" in out, out
    assert "| worker start-up s | start-up share of the wall |" in out
    share = re.search(r"\| local-2 \| [0-9.]+ \| ([0-9]+) % \|", out)
    assert share is not None and 0 < int(share.group(1)) < 100, out
    assert "machine ceiling, python loop: 2 processes / 1 = x" in out
    assert "machine ceiling, numpy kernel: 2 processes / 1 = x" in out
    assert "local: 2 workers / 1 worker = x" in out and "FIFO bound" in out
    assert "on an idle machine the same tasks' CPU + blocked time predict x" in out
    assert "predict x-" not in out  # both set-ups had the per-task split
    assert "decisions identical across set-ups: yes (2 tasks each, 0 errors)" in out
    assert "'cv2': 1" in out
    assert "| set-up | worker CPU | worker blocked | waiting for a CPU |" in out
    assert "machine load: workers waited" in out
