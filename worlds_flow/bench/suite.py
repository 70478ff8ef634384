"""`worlds bench scaling`: episodes per minute of the benchmark suite with one local worker, two
local workers and Ray's local mode, each on fresh run folders (nothing skipped), with the ratio to
one local worker measured in the same invocation.

Each episode is independent (its own LangGraph thread and run folder), so throughput scales with
workers until the CPU (or, with an LLM backend, the model server) saturates; on a Ray cluster the
same tasks spread over every node's CPUs, given a shared runs folder and a PostgreSQL checkpointer.
"""

from __future__ import annotations

import shutil
from collections.abc import Iterator, Sequence
from pathlib import Path


def scaling(config: str, *, episodes: int, arms: Sequence[str], out: str) -> Iterator[str]:
    from worlds_flow.eval.suite import load_bench_config, run_suite

    cfg, base = load_bench_config(config)
    root = Path(out)
    setups = (("local", 1), ("local", 2), ("ray", 2))
    rates: dict[str, float] = {}
    for kind, workers in setups:
        key = f"{kind}-{workers}"
        d = root / key
        if d.exists():
            shutil.rmtree(d)
        s = run_suite(
            cfg,
            base,
            arms=list(arms),
            episodes_limit=episodes,
            workers=workers,
            executor=kind,
            out_dir=d,
            progress=False,
        )  # type: ignore[arg-type]
        per_min = s["ran"] / s["wall_s"] * 60.0 if s["wall_s"] > 0 else 0.0
        rates[key] = per_min
        base_rate = rates.get("local-1") or per_min
        yield (
            f"{key:8s} {s['ran']} episode-arm tasks in {s['wall_s']:.1f} s = {per_min:.2f} "
            f"per min ({s['errors']} errors), x{per_min / base_rate:.2f} vs local-1"
        )
