"""The machine's own ceiling for N-process throughput: the same fixed CPU work (a pure-Python
loop; a NumPy image kernel, no BLAS) in 1 process, then in N processes started together. On
virtual CPUs (hyper-threads of one physical core, a busy host) N processes may give well under
N times one; a benchmark's N-vs-1 ratio is read beside this figure, not instead of fixing its
own overheads.
"""

from __future__ import annotations

import statistics
import time
from multiprocessing import get_context
from typing import Any

PY_LOOP_N = 8_000_000  # ~0.4-1 s of one core
NUMPY_IMAGE_PX = 1024  # an observation-sized RGB float image
NUMPY_ROUNDS = 20


def _python_work() -> None:
    s = 0
    for i in range(PY_LOOP_N):
        s += (i * i) % 7


def _numpy_work() -> None:
    import numpy as np

    a = np.random.default_rng(0).random((NUMPY_IMAGE_PX, NUMPY_IMAGE_PX, 3), dtype=np.float32)
    for _ in range(NUMPY_ROUNDS):
        g = a.mean(axis=2)
        m = np.abs(np.diff(g, axis=0)).sum() + np.sqrt(a * a + 1.0).sum()
        a = np.clip(a * 0.999 + (m * 1e-12), 0.0, 1.0)


_KERNELS = {"python loop": _python_work, "numpy kernel": _numpy_work}


def _child(kernel: str, barrier: Any, out: Any) -> None:
    import numpy  # noqa: F401  (imported before the clock starts)

    fn = _KERNELS[kernel]
    barrier.wait(60.0)
    a, c = time.time(), time.process_time()
    fn()
    out.put((a, time.time(), time.process_time() - c))


def _run(kernel: str, n: int) -> tuple[float, float]:
    """Wall seconds for ``n`` processes to each do the kernel once, started together, and the
    mean CPU seconds each took for it."""
    from worlds_flow.eval.workers import spawn_env, thread_env

    ctx = get_context("spawn")
    barrier, out = ctx.Barrier(n), ctx.Queue()
    procs = [ctx.Process(target=_child, args=(kernel, barrier, out), daemon=True)
             for _ in range(n)]
    with spawn_env(thread_env()):  # one thread each, as the benchmark's workers
        for p in procs:
            p.start()
    try:
        spans = [out.get(timeout=120.0) for _ in range(n)]
    finally:
        for p in procs:
            p.join(timeout=30.0)
            if p.is_alive():
                p.kill()
    wall = max(b for _, b, _ in spans) - min(a for a, _, _ in spans)
    return wall, sum(c for _, _, c in spans) / n


def ceiling(workers: int = 2, repeats: int = 3) -> dict[str, dict[str, float]]:
    """Per kernel: median seconds for 1 process and ``workers`` processes, the throughput ratio
    ``workers * t1 / tN`` (``workers`` on a machine with that many free cores), and how much more
    CPU the same work took when the processes ran together."""
    res: dict[str, dict[str, float]] = {}
    for kernel in _KERNELS:
        one, many = [], []
        for _ in range(repeats):
            one.append(_run(kernel, 1))
            many.append(_run(kernel, workers))
        t1, tn = statistics.median(w for w, _ in one), statistics.median(w for w, _ in many)
        c1, cn = statistics.median(c for _, c in one), statistics.median(c for _, c in many)
        res[kernel] = {"t1_s": round(t1, 3), f"t{workers}_s": round(tn, 3),
                       "ratio": round(workers * t1 / tn, 3) if tn > 0 else 0.0,
                       # CPU per unit of work together vs alone: shared caches, memory
                       # bandwidth, sibling hyper-threads (other processes' load aside).
                       "cpu_inflation": round(cn / c1, 3) if c1 > 0 else 0.0}
    return res
