"""Which benchmark executor a run gets: the factory over the backends in `eval.workers`
(in-process, process pool) and `eval.ray_actors` (Ray), kept apart from both so that neither
backend module imports the other's."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

from worlds_flow.eval.ray_actors import RayActors
from worlds_flow.eval.workers import InProcess, Pool


def make_executor(
    kind: str, samples: Sequence[dict[str, Any]], workers: int, address: str | None = None,
    *, spawn: bool = False,
) -> InProcess | Pool | RayActors:
    """``spawn``: a pool even for one worker (a fresh process like every N-worker one; a
    throughput baseline), where `worlds bench run` runs a single worker in the driver."""
    if kind == "ray":
        return RayActors(samples, workers, address)
    if workers <= 1 and not spawn:
        return InProcess(samples)
    return Pool(samples, workers)

