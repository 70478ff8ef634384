"""`worlds bench flow`: one demo mission end to end, several times.

Figures: total wall per run (p50) against the 15 s target, wall per stage (p50 over runs; a stage's
time is its steps' node work plus the checkpoint write), checkpoint rows and bytes per run against
the 2 MB target, and resume latency: a run is killed (SIGKILL, in a subprocess) at its second stop,
then `resume` is timed: setup (map, scene, agents, checkpoint load) and the rest of the run.

Set-up (prior, scene, renderer, agents: everything before the first stage) is measured against an
empty cache (the first run: it builds and caches the prior, scene and renderer primitives) and a
warm one (the other runs, each with the in-process memo cleared, as a fresh `worlds run` sees it),
against the 0.3 s target. map.png is not drawn by runs; `worlds map` draws it on request, timed
here once.
"""

from __future__ import annotations

import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

TARGET_WALL_S = 15.0
TARGET_BYTES = 2 * 1024 * 1024
TARGET_SETUP_S = 0.3


def _p50(xs: list[float]) -> float:
    return float(statistics.median(xs)) if xs else float("nan")


def bench_flow(config: str | Path, *, runs: int = 3) -> dict[str, Any]:
    from worlds_flow.checkpoint import checkpoint_stats, open_saver
    from worlds_flow.config import load_config
    from worlds_flow.context import KILL_AT_STOP_ENV
    from worlds_flow.runner import resume, run_mission
    from worlds_flow.runs import draw_run_map
    from worlds_flow.services import clear_memo

    cfg = load_config(config)
    old = os.environ.get("WORLDS_RUNS")
    old_cache = os.environ.get("WORLDS_CACHE")
    tmp = tempfile.mkdtemp(prefix="worlds-bench-flow-")
    os.environ["WORLDS_RUNS"] = tmp
    os.environ["WORLDS_CACHE"] = str(Path(tmp) / "cache")  # the first run starts cold
    runs = max(runs, 2)
    try:
        walls: list[float] = []
        stages: dict[str, list[float]] = {}
        rows: list[int] = []
        nbytes: list[int] = []
        results = []
        for i in range(runs):
            clear_memo()  # each run builds its services as a fresh `worlds run` does
            t0 = time.perf_counter()
            r = run_mission(cfg, f"bench-{i}")
            walls.append(time.perf_counter() - t0)
            results.append((r.status, r.target_id))
            stages.setdefault("setup", []).append(r.setup_s)
            for k, v in r.stage_s.items():
                stages.setdefault(k, []).append(v)
            with open_saver(cfg.checkpoint) as saver:
                st = checkpoint_stats(saver, r.run_id)
            rows.append(st["checkpoint_rows"] + st["write_rows"])
            nbytes.append(st["bytes"])
        t0 = time.perf_counter()
        draw_run_map("bench-0")
        map_s = time.perf_counter() - t0
        # A cold `worlds run` in a fresh process (imports, map cache load, scene, graph).
        t0 = time.perf_counter()
        cold = subprocess.run([sys.executable, "-m", "worlds_flow", "run", str(config),
                               "--run-id", "bench-cold", "--quiet"],
                              env={**os.environ, "WORLDS_RUNS": tmp}, capture_output=True,
                              text=True, timeout=300)
        cold_s = time.perf_counter() - t0
        # Resume latency: SIGKILL at stop 1 in a subprocess, then resume here.
        clear_memo()
        env = {**os.environ, KILL_AT_STOP_ENV: "1", "WORLDS_RUNS": tmp}
        proc = subprocess.run(
            [
                sys.executable,
                "-m",
                "worlds_flow",
                "run",
                str(config),
                "--run-id",
                "bench-killed",
                "--quiet",
            ],
            env=env,
            capture_output=True,
            text=True,
            timeout=300,
        )
        t0 = time.perf_counter()
        rr = resume("bench-killed")
        resume_total = time.perf_counter() - t0
        same = (rr.status, rr.target_id) == results[0]
    finally:
        for k, v in (("WORLDS_RUNS", old), ("WORLDS_CACHE", old_cache)):
            if v is None:
                os.environ.pop(k, None)
            else:
                os.environ[k] = v
    setups = stages["setup"]
    return {
        "config": str(config),
        "runs": runs,
        "wall_s": [round(w, 3) for w in walls],
        "wall_p50_s": round(_p50(walls), 3),
        "wall_target_s": TARGET_WALL_S,
        "stage_p50_s": {k: round(_p50(v), 4) for k, v in stages.items()},
        "setup_cold_cache_s": round(setups[0], 4),
        "setup_warm_cache_p50_s": round(_p50(setups[1:]), 4),
        "setup_target_s": TARGET_SETUP_S,
        "map_png_on_request_s": round(map_s, 3),
        "checkpoint_rows_p50": _p50([float(x) for x in rows]),
        "checkpoint_bytes_p50": _p50([float(x) for x in nbytes]),
        "checkpoint_bytes_target": TARGET_BYTES,
        "cold_cli_s": round(cold_s, 3),
        "cold_cli_rc": cold.returncode,
        "killed_rc": proc.returncode,
        "resume_setup_s": round(rr.setup_s, 3),
        "resume_total_s": round(resume_total, 3),
        "resume_same_result": same,
        "results": results,
        "stops": rr.stops,
    }


def print_report(rep: dict[str, Any]) -> None:
    w, tw = rep["wall_p50_s"], rep["wall_target_s"]
    b, tb = rep["checkpoint_bytes_p50"], rep["checkpoint_bytes_target"]
    print(f"worlds bench flow: {rep['config']} ({rep['runs']} runs, {rep['stops']} stops)")
    print(
        f"  wall per run   p50 {w:7.2f} s   target <= {tw:.0f} s: "
        f"{'met' if w <= tw else 'NOT met'}  (runs: {', '.join(f'{x:.2f}' for x in rep['wall_s'])})"
    )
    print(f"  cold `worlds run` in a fresh process (imports included): {rep['cold_cli_s']:.2f} s"
          f" (rc {rep['cold_cli_rc']})")
    sw, sc = rep["setup_warm_cache_p50_s"], rep["setup_cold_cache_s"]
    print(
        f"  set-up         warm cache p50 {sw:.3f} s   target <= {rep['setup_target_s']} s: "
        f"{'met' if sw <= rep['setup_target_s'] else 'NOT met'}  (cold cache {sc:.3f} s: "
        f"warm/cold {sw / sc:.2f}; {100 * sw / w:.1f} % of a run)"
    )
    print(
        f"  map.png        not drawn by runs; `worlds map` on request: "
        f"{rep['map_png_on_request_s']:.2f} s"
    )
    print("  wall per stage p50 (node work + checkpoint write; setup over all runs):")
    for k, v in sorted(rep["stage_p50_s"].items(), key=lambda kv: -kv[1]):
        print(f"    {k:<10} {v:8.3f} s  ({100 * v / w:4.1f} % of the run)")
    print(
        f"  checkpoints    p50 {rep['checkpoint_rows_p50']:.0f} rows, {b / 1024:.0f} KiB per run"
        f"   target <= {tb / 1024 / 1024:.0f} MB: {'met' if b <= tb else 'NOT met'}"
        f"  (ratio {b / tb:.2f} of the budget)"
    )
    print(
        f"  resume after kill -9 at stop 1 (rc {rep['killed_rc']}): setup "
        f"{rep['resume_setup_s']:.2f} s, total {rep['resume_total_s']:.2f} s; same result as "
        f"uninterrupted: {rep['resume_same_result']}"
    )
