"""CityNav-faithful positional metrics (paper §IV-A; ../shared/data/README.md).

- NE  navigation error: planar distance from the final pose to the target.
- SR  success: NE <= 20 m (a horizontal 20 m radius around the annotated target).
- OSR oracle success: any pose of the trajectory (start included) within 20 m, planar.
- SPL success × d(start, target) / max(path length, d(start, target)), planar distances
      (as GeoNav's and FlightGPT's evaluators compute it).

These are positional metrics, not object-identity accuracy. An episode without a commitment stays
in every denominator, scored at the pose it reached (its start pose if it never took off).
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence

from pydantic import BaseModel, ConfigDict

from worlds_flow.eval.executor import ExecPose, Trajectory

SUCCESS_RADIUS_M = 20.0


class EpisodeScore(BaseModel):
    """One scored trajectory."""

    model_config = ConfigDict(frozen=True, extra="forbid")

    budget: int
    success: bool
    oracle_success: bool
    spl: float
    ne_m: float
    start_distance_m: float
    path_length_m: float
    actions: int
    budget_exhausted: bool
    exhausted_during: str | None = None
    final_xy: tuple[float, float]


def score_poses(
    poses: Sequence[ExecPose],
    target_xy: tuple[float, float],
    *,
    radius_m: float = SUCCESS_RADIUS_M,
) -> tuple[bool, bool, float, float, float, float]:
    """(success, oracle_success, spl, ne, d_start, path) for a planar pose sequence."""
    tx, ty = target_xy
    dists = [math.hypot(p.x - tx, p.y - ty) for p in poses]
    path = sum(math.hypot(b.x - a.x, b.y - a.y) for a, b in zip(poses, poses[1:], strict=False))
    ne = dists[-1]
    d0 = dists[0]
    success = ne <= radius_m
    oracle = min(dists) <= radius_m
    denom = max(path, d0)
    spl = (d0 / denom if denom > 0 else 1.0) if success else 0.0
    return success, oracle, spl, ne, d0, path


def score(
    traj: Trajectory, target_xy: tuple[float, float], *, radius_m: float = SUCCESS_RADIUS_M
) -> EpisodeScore:
    success, oracle, spl, ne, d0, path = score_poses(traj.poses, target_xy, radius_m=radius_m)
    f = traj.final
    return EpisodeScore(
        budget=traj.budget,
        success=success,
        oracle_success=oracle,
        spl=spl,
        ne_m=ne,
        start_distance_m=d0,
        path_length_m=path,
        actions=len(traj.actions),
        budget_exhausted=traj.budget_exhausted,
        exhausted_during=traj.exhausted_during,
        final_xy=(f.x, f.y),
    )


class Aggregate(BaseModel):
    """SR / OSR (percent), SPL (fraction) and mean / median NE over n episodes."""

    model_config = ConfigDict(frozen=True, extra="forbid")

    n: int
    sr: float
    osr: float
    spl: float
    ne_mean_m: float
    ne_median_m: float


def aggregate(scores: Iterable[EpisodeScore]) -> Aggregate:
    s = list(scores)
    n = len(s)
    if n == 0:
        return Aggregate(n=0, sr=0.0, osr=0.0, spl=0.0, ne_mean_m=math.nan, ne_median_m=math.nan)
    ne = sorted(x.ne_m for x in s)
    mid = n // 2
    med = ne[mid] if n % 2 else (ne[mid - 1] + ne[mid]) / 2.0
    return Aggregate(
        n=n,
        sr=100.0 * sum(x.success for x in s) / n,
        osr=100.0 * sum(x.oracle_success for x in s) / n,
        spl=sum(x.spl for x in s) / n,
        ne_mean_m=sum(ne) / n,
        ne_median_m=med,
    )
