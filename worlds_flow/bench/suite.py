"""`worlds bench scaling`: benchmark throughput of the suite's executors, 1 and N workers, process
pool and Ray, each on fresh run folders (nothing skipped), medians of several repeats in one
invocation, with the ratios the targets name (two workers vs one; Ray vs the pool at the same
worker count) and a check that every executor decided every task the same way.

Two rates per set-up: *overall* (wall clock including worker start-up: process or Ray start,
imports, map, scene and renderer, paid once per worker) and *steady* (tasks over the time after
every worker is warm: what a long benchmark converges to). Each episode is independent (its own
LangGraph thread and run folder), so steady throughput scales with workers until the CPUs (or,
with an LLM backend, the model server) saturate. The worker CPU seconds per episode do not depend
on how loaded the machine is: equal across set-ups means no set-up pays per-episode overhead the
others do not, and a quiet machine with C free cores then runs about C times one worker's rate.
"""

from __future__ import annotations

import os
import shutil
import statistics
from collections.abc import Iterator, Sequence
from pathlib import Path
from typing import Any


def _setups(workers: Sequence[int], executors: Sequence[str]) -> list[tuple[str, int]]:
    return [(k, n) for k in executors for n in workers]


def scaling(
    config: str,
    *,
    episodes: int,
    arms: Sequence[str],
    out: str,
    repeats: int = 3,
    workers: Sequence[int] = (1, 2),
    executors: Sequence[str] = ("local", "ray"),
) -> Iterator[str]:
    from worlds_flow.eval.report import read_results
    from worlds_flow.eval.suite import decision_fields, load_bench_config, run_suite

    cfg, base = load_bench_config(config)
    root = Path(out)
    setups = _setups(workers, executors)
    overall: dict[str, list[float]] = {}
    steady: dict[str, list[float]] = {}
    setup_s: dict[str, list[float]] = {}
    cpu_s: dict[str, list[float]] = {}
    decisions: dict[str, dict[tuple[str, str], Any]] = {}
    errors = 0
    yield (f"[scaling] {cfg.name}: first {episodes} episode(s) of each set x arms "
           f"{','.join(arms)}; {repeats} repeat(s) of {', '.join(f'{k}-{n}' for k, n in setups)}"
           f" on {os.cpu_count()} CPU(s)")
    for rep in range(repeats):
        # Rotate the order each repeat so a change in machine load does not favour one set-up.
        order = setups[rep % len(setups):] + setups[: rep % len(setups)]
        for kind, n in order:
            key = f"{kind}-{n}"
            d = root / key
            if d.exists():
                shutil.rmtree(d)
            s = run_suite(cfg, base, arms=list(arms), episodes_limit=episodes, workers=n,
                          executor=kind, out_dir=d, progress=False)  # type: ignore[arg-type]
            errors += s["errors"]
            overall.setdefault(key, []).append(s["tasks_per_min"] or 0.0)
            steady.setdefault(key, []).append(s["steady_tasks_per_min"] or 0.0)
            setup_s.setdefault(key, []).append(s["setup_s"])
            rows = read_results(Path(s["results"]))
            cpu_s.setdefault(key, []).extend(r["task_cpu_s"] for r in rows if "task_cpu_s" in r)
            decisions.setdefault(key, {}).update(
                {(r["episode_id"], r["arm"]): decision_fields(r) for r in rows})
            yield (f"  repeat {rep + 1} {key:8s} {s['ran']} tasks: set-up {s['setup_s']:.1f} s, "
                   f"{s['tasks_per_min']:.2f}/min overall, {s['steady_tasks_per_min']:.2f}/min "
                   f"steady ({s['errors']} errors)")
    med = {k: statistics.median(v) for k, v in steady.items()}
    med_all = {k: statistics.median(v) for k, v in overall.items()}
    base_key = f"{executors[0]}-{workers[0]}"
    yield ""
    yield ("| set-up | worker start-up s | episodes/min overall | episodes/min steady | x vs "
           f"{base_key} (steady) | worker CPU s per episode (median) |")
    yield "|---|---|---|---|---|---|"
    for kind, n in setups:
        k = f"{kind}-{n}"
        cpu = f"{statistics.median(cpu_s[k]):.2f}" if cpu_s.get(k) else "-"
        ratio = f"x{med[k] / med[base_key]:.2f}" if med[base_key] else "-"
        yield (f"| {k} | {statistics.median(setup_s[k]):.1f} | {med_all[k]:.2f} | {med[k]:.2f} "
               f"| {ratio} | {cpu} |")
    yield ""
    lo, hi = min(workers), max(workers)
    for kind in executors:
        a, b = med.get(f"{kind}-{lo}"), med.get(f"{kind}-{hi}")
        if a and b and hi != lo:
            yield (f"{kind}: {hi} workers / {lo} worker = x{b / a:.2f} steady "
                   f"(x{med_all[f'{kind}-{hi}'] / med_all[f'{kind}-{lo}']:.2f} overall; "
                   f"target >= x1.8 for 2 vs 1)")
    if "ray" in executors and "local" in executors:
        for n in workers:
            r, p = med.get(f"ray-{n}"), med.get(f"local-{n}")
            if r and p:
                yield (f"ray-{n} / local-{n} = {r / p:.2f} steady "
                       f"({med_all[f'ray-{n}'] / med_all[f'local-{n}']:.2f} overall; "
                       "target within 10 %)")
    ref = decisions.get(base_key, {})
    differ = sorted(
        f"{k}: {t[0]} {t[1]}" for k, d in decisions.items() for t, v in d.items()
        if ref.get(t) != v
    )
    yield (f"decisions identical across set-ups: {'yes' if not differ else 'NO'} "
           f"({len(ref)} tasks each, {errors} errors)" + (f"; differ: {differ[:5]}" if differ
                                                            else ""))
