"""Where a benchmark's wall time went, from its rows' start/finish stamps (epoch seconds, one
host's clock): per worker, how long it worked, idled between tasks and waited at the end; and the
*steady* rate, measured only while every worker had work.

Why a window: with N workers the last tasks run with fewer than N busy (the tail), and one long
episode at the end of a short list costs the whole run a large share of its wall time; and the
start-up (process start, imports, map load) is paid once per worker. Neither says how fast the
workers turn episodes over, which is what a long benchmark converges to. The window runs from the
moment every worker is warm (`ready_at`) to the moment the first worker runs out of work (its
last finish); tasks cut by either end count by the fraction of their wall time inside it, so
dispatch gaps and driver delays inside the window are paid in full.

`fifo_bound` is the other half of the story: what a perfect N-core machine would give for the
same tasks in the same order (list scheduling of one worker's task times), i.e. the best ratio
the *overall* figure can reach with this many episodes.
"""

from __future__ import annotations

import heapq
from collections.abc import Sequence
from typing import Any


def _span(r: dict[str, Any]) -> tuple[float, float] | None:
    a, b = r.get("t_start"), r.get("t_end")
    if isinstance(a, int | float) and isinstance(b, int | float) and b >= a:
        return float(a), float(b)
    return None


def timeline(rows: Sequence[dict[str, Any]], ready_at: float, workers: int) -> dict[str, Any]:
    """Steady rate, tail and per-worker busy/idle seconds of one executor run's rows."""
    spans = [(r, s) for r in rows if (s := _span(r)) is not None]
    by_worker: dict[str, list[tuple[dict[str, Any], tuple[float, float]]]] = {}
    for r, s in spans:
        key = f"{r.get('ray_node') or ''}:{r.get('pid')}"
        by_worker.setdefault(key, []).append((r, s))
    out: dict[str, Any] = {"workers_seen": len(by_worker), "steady_tasks_per_min": None,
                           "window_s": None, "tail_s": None, "per_worker": []}
    if not spans:
        return out
    end = max(s[1] for _, s in spans)
    lasts = {k: max(s[1] for _, s in v) for k, v in by_worker.items()}
    # Every worker must have had work for the window to mean "all busy".
    w_end = min(lasts.values()) if len(by_worker) >= workers else ready_at
    window = w_end - ready_at
    if window > 0:
        work = 0.0
        for _, (a, b) in spans:
            lo, hi = max(a, ready_at), min(b, w_end)
            if hi > lo:
                work += (hi - lo) / (b - a) if b > a else 1.0
        out["steady_tasks_per_min"] = round(work / window * 60.0, 2)
        out["window_s"] = round(window, 3)
    out["tail_s"] = round(end - w_end, 3) if window > 0 else None
    for k, v in sorted(by_worker.items(), key=lambda kv: min(s[0] for _, s in kv[1])):
        busy = sum(b - a for _, (a, b) in v)
        cpu = sum(float(r.get("task_cpu_s") or 0.0) for r, _ in v)
        last = lasts[k]
        out["per_worker"].append({
            "worker": k.lstrip(":"),
            "tasks": len(v),
            "busy_s": round(busy, 3),
            "cpu_s": round(cpu, 3),
            "cpu_per_task_s": round(cpu / len(v), 3),
            # Idle between its first task's dispatch and its last finish: waits for the driver.
            "gaps_s": round(max(0.0, last - ready_at - busy), 3),
            "idle_at_end_s": round(end - last, 3),
        })
    return out


def fifo_bound(durations: Sequence[float], workers: int) -> float | None:
    """Sum of task times over the makespan of first-come first-served list scheduling on
    ``workers`` identical cores (tasks taken in the given order by whichever core is free)."""
    if not durations or workers < 1:
        return None
    free = [0.0] * workers
    heapq.heapify(free)
    for d in durations:
        heapq.heappush(free, heapq.heappop(free) + max(0.0, float(d)))
    makespan = max(free)
    return round(sum(durations) / makespan, 3) if makespan > 0 else None


def tree_cpu(root_pid: int) -> dict[int, tuple[str, float]]:
    """CPU seconds (user + system) so far of ``root_pid`` and every live descendant, by pid, with
    each process's name: the benchmark's whole footprint (driver, workers, a local Ray's raylet
    and GCS). Linux /proc only; empty elsewhere."""
    import os

    tick = os.sysconf("SC_CLK_TCK") if hasattr(os, "sysconf") else 100
    procs: dict[int, tuple[int, str, float]] = {}
    try:
        entries = os.listdir("/proc")
    except OSError:
        return {}
    for e in entries:
        if not e.isdigit():
            continue
        try:
            with open(f"/proc/{e}/stat", encoding="utf-8", errors="replace") as f:
                stat = f.read()
        except OSError:
            continue
        name = stat[stat.find("(") + 1: stat.rfind(")")]
        rest = stat[stat.rfind(")") + 2:].split()
        procs[int(e)] = (int(rest[1]), name, (int(rest[11]) + int(rest[12])) / tick)
    keep = {root_pid}
    grew = True
    while grew:
        grew = False
        for pid, (ppid, _, _) in procs.items():
            if ppid in keep and pid not in keep:
                keep.add(pid)
                grew = True
    return {p: (procs[p][1], procs[p][2]) for p in keep if p in procs}


def footprint(before: dict[int, tuple[str, float]], after: dict[int, tuple[str, float]],
              driver: int, workers: set[int]) -> dict[str, float]:
    """CPU seconds between two `tree_cpu` snapshots: the driver, the workers (pids that ran
    tasks) and every other process of the tree by name (a local Ray's raylet, gcs_server, its
    idle workers...). Processes that started in between count from zero; ones that ended are
    lost, so take the second snapshot before the executor shuts down."""
    out: dict[str, float] = {"driver": 0.0, "workers": 0.0}
    for pid, (name, cpu) in after.items():
        prev = before.get(pid)
        d = max(0.0, cpu - (prev[1] if prev and prev[0] == name else 0.0))
        key = "driver" if pid == driver else "workers" if pid in workers else name
        out[key] = round(out.get(key, 0.0) + d, 3)
    return out


def process_started_at() -> float | None:
    """Epoch second this process started (Linux /proc, to 1/100 s; None elsewhere): whether a
    worker's process was there before its work was asked for (a local Ray's prestarted ones)."""
    import os
    import time

    try:
        with open("/proc/self/stat", encoding="utf-8", errors="replace") as f:
            stat = f.read()
        with open("/proc/uptime", encoding="ascii") as f:
            uptime = float(f.read().split()[0])
        now = time.time()
        start_ticks = int(stat[stat.rfind(")") + 2:].split()[19])  # field 22, starttime
    except (OSError, ValueError, IndexError):
        return None
    tick = os.sysconf("SC_CLK_TCK") if hasattr(os, "sysconf") else 100
    return round(now - (uptime - start_ticks / tick), 2)


def thread_sched() -> tuple[float, float] | None:
    """(seconds on a CPU, seconds runnable but waiting for one) of the calling thread so far,
    from /proc/thread-self/schedstat (Linux). Over a task: wall - on CPU - waiting = blocked
    (I/O, fsync, locks, sleeps), and the waiting part is other processes' load on the machine."""
    try:
        with open("/proc/thread-self/schedstat", encoding="ascii") as f:
            on, wait, _ = f.read().split()
    except (OSError, ValueError):
        return None
    return int(on) / 1e9, int(wait) / 1e9
