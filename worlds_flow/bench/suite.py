"""`worlds bench scaling`: benchmark throughput of the suite's executors, 1 and N workers, process
pool and Ray, each on fresh run folders (nothing skipped), medians of several repeats in one
invocation, with the ratios the targets name (two workers vs one; Ray vs the pool at the same
worker count), the machine's own ceiling for N processes measured in the same run, and a check
that every executor decided every task the same way.

Two rates per set-up: *overall* (wall clock including worker start-up: process or Ray start,
imports, map, scene and renderer, paid once per worker, its share of the wall shown; the tail
where the last episodes run with fewer than N workers busy; the teardown) and *steady*
(`eval.throughput.timeline`: episodes per minute while every worker had work, i.e. what a long
benchmark converges to). The *FIFO bound* says how far the overall ratio can go for these
episodes in this order on a perfect machine (one long episode near the end of a short list
leaves a worker idle; more episodes shrink that, as they shrink the start-up's share:
configs/bench/throughput-long.yaml lists 139).

Per process CPU: each worker's CPU seconds per episode (load-independent; equal across set-ups
means no set-up pays per-episode work the others do not) and the driver's own CPU per episode
(result writing, dispatch), which competes with the workers for the same cores. Each worker is
pinned to one native thread per library (`eval.workers.pin_threads`).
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


def _med(xs: Sequence[float | None]) -> float | None:
    vals = [x for x in xs if x is not None]
    return statistics.median(vals) if vals else None


def _f(x: float | None, fmt: str = ".2f") -> str:
    return "-" if x is None else format(x, fmt)


def _load() -> str:
    try:
        return "/".join(f"{v:.1f}" for v in os.getloadavg())
    except OSError:
        return "?"


def scaling(
    config: str,
    *,
    episodes: int,
    arms: Sequence[str],
    out: str,
    repeats: int = 3,
    workers: Sequence[int] = (1, 2),
    executors: Sequence[str] = ("local", "ray"),
    ceiling: bool = True,
) -> Iterator[str]:
    from worlds_flow.bench.ceiling import ceiling as machine_ceiling
    from worlds_flow.eval.report import read_results
    from worlds_flow.eval.suite import decision_fields, load_bench_config, run_suite
    from worlds_flow.eval.throughput import fifo_bound

    cfg, base = load_bench_config(config)
    root = Path(out)
    setups = _setups(workers, executors)
    base_key = f"{executors[0]}-{workers[0]}"
    runs: dict[str, list[dict[str, Any]]] = {}
    task: dict[str, dict[str, list[float]]] = {}  # per set-up: per-task field -> values
    bounds: dict[str, list[float]] = {}
    idle_est: dict[str, list[float]] = {}  # the ratio an idle machine would give (`_idle_rate`)
    decisions: dict[str, dict[tuple[str, str], Any]] = {}
    threads: dict[str, Any] = {}
    errors = 0
    yield (f"[scaling] {cfg.name}: first {episodes} episode(s) of each set x arms "
           f"{','.join(arms)}; {repeats} repeat(s) of {', '.join(f'{k}-{n}' for k, n in setups)}"
           f" on {os.cpu_count()} CPU(s); load average {_load()} (1/5/15 min)")
    for rep in range(repeats):
        # Rotate the order each repeat so a change in machine load does not favour one set-up.
        order = setups[rep % len(setups):] + setups[: rep % len(setups)]
        for kind, n in order:
            key = f"{kind}-{n}"
            d = root / key
            if d.exists():
                shutil.rmtree(d)
            # spawn: one local worker is a fresh pool process too (not this driver, whose
            # services stay warm between repeats and whose heap holds every earlier run), so
            # 1 vs N compares like with like and every repeat pays its worker start-up.
            s = run_suite(cfg, base, arms=list(arms), episodes_limit=episodes, workers=n,
                          executor=kind, out_dir=d, progress=False,  # type: ignore[arg-type]
                          spawn=True)
            errors += s["errors"]
            runs.setdefault(key, []).append(s)
            rows = read_results(Path(s["results"]))
            for f in ("task_cpu_s", "task_blocked_s", "task_runq_s"):
                task.setdefault(key, {}).setdefault(f, []).extend(r[f] for r in rows if f in r)
            decisions.setdefault(key, {}).update(
                {(r["episode_id"], r["arm"]): decision_fields(r) for r in rows})
            threads[key] = s.get("worker_threads")
            yield (f"  repeat {rep + 1} {key:8s} {s['ran']} tasks: set-up {s['setup_s']:.1f} s, "
                   f"{_f(s['tasks_per_min'])}/min overall, {_f(s['steady_tasks_per_min'])}/min "
                   f"steady over {_f(s['window_s'], '.1f')} s, tail {_f(s['tail_s'], '.1f')} s, "
                   f"driver CPU {s['driver_cpu_s']:.2f} s ({s['errors']} errors)")
        # One worker's task times (in the order the tasks were dispatched) bound the overall ratio.
        base_walls = _dispatch_order(root / base_key, read_results)
        base_own = _own_time(root / base_key, read_results)
        base_rate = _idle_rate(base_own, set(base_own), workers[0], runs[base_key][-1])
        for kind, n in setups:
            b = fifo_bound(base_walls, n)
            if b is not None:
                bounds.setdefault(f"{kind}-{n}", []).append(b)
            own = _own_time(root / f"{kind}-{n}", read_results)
            common = set(own) & set(base_own)
            rate = _idle_rate(own, common, n, runs[f"{kind}-{n}"][-1])
            ref = _idle_rate(base_own, common, workers[0], runs[base_key][-1]) or base_rate
            if rate and ref:
                idle_est.setdefault(f"{kind}-{n}", []).append(rate / ref)
    ceil = machine_ceiling(max(workers), repeats=max(1, min(repeats, 3))) if (
        ceiling and max(workers) > 1) else {}
    yield from _report(setups, runs, task, {"bound": bounds, "idle": idle_est}, base_key,
                       workers, executors, ceil)
    yield _load_verdict(task)
    yield f"worker native threads (per library, each worker): {threads.get(base_key)}"
    ref = decisions.get(base_key, {})
    differ = sorted(
        f"{k}: {t[0]} {t[1]}" for k, d in decisions.items() for t, v in d.items()
        if ref.get(t) != v
    )
    yield (f"decisions identical across set-ups: {'yes' if not differ else 'NO'} "
           f"({len(ref)} tasks each, {errors} errors)" + (f"; differ: {differ[:5]}" if differ
                                                            else ""))
    yield f"load average at the end {_load()}"


def _load_verdict(task: dict[str, dict[str, list[float]]]) -> str:
    """How much of the workers' task time went waiting for a CPU other processes held."""
    wait = sum(sum(c.get("task_runq_s", [])) for c in task.values())
    total = wait + sum(sum(c.get("task_cpu_s", [])) + sum(c.get("task_blocked_s", []))
                       for c in task.values())
    if total <= 0:
        return "machine load: not measured (no /proc schedstat)"
    share = wait / total
    verdict = ("quiet enough to compare wall-clock rates" if share < 0.05 else
               "busy: other processes held the CPUs, so the wall-clock ratios above measure "
               "the machine's load as much as the benchmark (the CPU columns do not)")
    return (f"machine load: workers waited {100 * share:.0f} % of their task time for a CPU; "
            f"{verdict}")


def _own_time(folder: Path, read_results: Any) -> dict[tuple[str, str], tuple[float, float]]:
    """Each task's own time in a run folder: (CPU, blocked), no run-queue wait."""
    return {(r["episode_id"], r["arm"]): (float(r["task_cpu_s"]), float(r["task_blocked_s"]))
            for r in read_results(folder / "results.jsonl")
            if r.get("task_cpu_s") is not None and r.get("task_blocked_s") is not None}


def _idle_rate(own: dict[tuple[str, str], tuple[float, float]], tasks: set[tuple[str, str]],
               workers: int, summary: dict[str, Any]) -> float | None:
    """Episodes per second these tasks would run at on an otherwise idle machine: each worker
    takes an episode's CPU + blocked time, and all of them, the driver and the benchmark's
    other processes (Ray's daemons) share the machine's cores."""
    if not tasks:
        return None
    cpu = sum(own[t][0] for t in tasks) / len(tasks)
    blocked = sum(own[t][1] for t in tasks) / len(tasks)
    ran = max(1, int(summary.get("ran") or 1))
    extra = (float(summary.get("driver_cpu_s") or 0.0) + sum(
        v for k, v in (summary.get("process_cpu_s") or {}).items()
        if k not in ("driver", "workers"))) / ran
    cores = os.cpu_count() or workers
    if cpu + blocked <= 0:
        return None
    return min(workers / (cpu + blocked), cores / (cpu + extra))


def _dispatch_order(folder: Path, read_results: Any) -> list[float]:
    """Task wall times of a one-worker run in the order its tasks ran."""
    rows = [r for r in read_results(folder / "results.jsonl") if r.get("task_wall_s") is not None]
    rows.sort(key=lambda r: r.get("t_start") or 0.0)
    return [float(r["task_wall_s"]) for r in rows]


def _report(
    setups: Sequence[tuple[str, int]],
    runs: dict[str, list[dict[str, Any]]],
    task: dict[str, dict[str, list[float]]],
    refs: dict[str, dict[str, list[float]]],
    base_key: str,
    workers: Sequence[int],
    executors: Sequence[str],
    ceil: dict[str, dict[str, float]],
) -> Iterator[str]:
    def med(key: str, field: str) -> float | None:
        return _med([s.get(field) for s in runs.get(key, [])])

    def per_task(key: str, field: str) -> float | None:
        return _med([s[field] / s["ran"] for s in runs.get(key, []) if s.get("ran")])

    def gaps(key: str) -> float | None:
        return _med([sum(w["gaps_s"] for w in s["per_worker"]) for s in runs.get(key, [])])

    def others(key: str) -> float | None:
        """CPU of the benchmark's other processes (a local Ray's daemons) per episode."""
        return _med([sum(v for n, v in s["process_cpu_s"].items()
                         if n not in ("driver", "workers")) / s["ran"]
                     for s in runs.get(key, []) if s.get("ran") and s.get("process_cpu_s")])

    steady = {f"{k}-{n}": med(f"{k}-{n}", "steady_tasks_per_min") for k, n in setups}
    overall = {f"{k}-{n}": med(f"{k}-{n}", "tasks_per_min") for k, n in setups}
    yield ""
    yield ("| set-up | worker start-up s | start-up share of the wall | episodes/min overall | "
           f"episodes/min steady | x vs {base_key} (steady) | tail s |")
    yield "|---|---|---|---|---|---|---|"
    for kind, n in setups:
        k = f"{kind}-{n}"
        ratio = (f"x{steady[k] / steady[base_key]:.2f}" if steady[k] and steady[base_key]
                 else "-")
        share = _med([s["setup_s"] / s["wall_s"] for s in runs.get(k, []) if s.get("wall_s")])
        yield (f"| {k} | {_f(med(k, 'setup_s'), '.1f')} | {_f(share and 100 * share, '.0f')} % "
               f"| {_f(overall[k])} | {_f(steady[k])} | {ratio} | {_f(med(k, 'tail_s'), '.1f')} |")
    yield ""
    yield ("Where an episode's time went (medians, seconds per episode): a worker's CPU, its "
           "blocked time (I/O, fsync, locks) and its wait for a CPU (other processes' load), "
           "the driver's CPU, the benchmark's other processes' CPU (a local Ray's daemons); "
           "and the workers' idle gaps waiting for work (seconds per run).")
    yield ("| set-up | worker CPU | worker blocked | waiting for a CPU | driver CPU | other "
           "processes CPU | worker gaps s |")
    yield "|---|---|---|---|---|---|---|"
    for kind, n in setups:
        k = f"{kind}-{n}"
        col = task.get(k, {})
        yield (f"| {k} | {_f(_med(col.get('task_cpu_s', [])))} "
               f"| {_f(_med(col.get('task_blocked_s', [])))} "
               f"| {_f(_med(col.get('task_runq_s', [])))} "
               f"| {_f(per_task(k, 'driver_cpu_s'), '.3f')} | {_f(others(k), '.3f')} "
               f"| {_f(gaps(k))} |")
    yield ""
    lo, hi = min(workers), max(workers)
    for kernel, c in ceil.items():
        yield (f"machine ceiling, {kernel}: {hi} processes / 1 = x{c['ratio']:.2f} "
               f"(1 process {c['t1_s']:.2f} s, {hi} together {c[f't{hi}_s']:.2f} s)")
    cap = min((c["ratio"] for c in ceil.values()), default=None)
    for kind in executors:
        a, b = steady.get(f"{kind}-{lo}"), steady.get(f"{kind}-{hi}")
        oa, ob = overall.get(f"{kind}-{lo}"), overall.get(f"{kind}-{hi}")
        if a and b and oa and ob and hi != lo:
            bound = _med(refs["bound"].get(f"{kind}-{hi}", []))
            est = _med(refs["idle"].get(f"{kind}-{hi}", []))
            yield (f"{kind}: {hi} workers / {lo} worker = x{b / a:.2f} steady "
                   f"(target >= x1.8 for 2 vs 1"
                   + (f"; this machine's ceiling x{cap:.2f}" if cap is not None else "")
                   + f"), x{ob / oa:.2f} overall (FIFO bound for these episodes in this order "
                   f"x{_f(bound)}); on an idle machine the same tasks' CPU + blocked time "
                   f"predict x{_f(est)} steady (with the driver's and Ray's CPU on the cores)")
    if "ray" in executors and "local" in executors:
        for n in workers:
            r, p = steady.get(f"ray-{n}"), steady.get(f"local-{n}")
            ro, po = overall.get(f"ray-{n}"), overall.get(f"local-{n}")
            er = _med(refs["idle"].get(f"ray-{n}", []))
            ep = _med(refs["idle"].get(f"local-{n}", []))
            if r and p and ro and po:
                yield (f"ray-{n} / local-{n} = {r / p:.2f} steady ({ro / po:.2f} overall; "
                       "target within 10 %)" + (f"; predicted on an idle machine {er / ep:.2f}"
                                                if er and ep else ""))
