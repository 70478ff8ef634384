"""SR / OSR / SPL / NE against hand-computed trajectories."""

from __future__ import annotations

import math

import pytest

from worlds_flow.eval.executor import ExecPose, execute
from worlds_flow.eval.metrics import aggregate, score, score_poses


def _poses(*xy: tuple[float, float]) -> list[ExecPose]:
    return [ExecPose(x, y, 50.0) for x, y in xy]


def test_success_with_detour_spl() -> None:
    # start (0,0) -> (0,40) -> (30,40); target (30,35): NE 5, path 70, d0 = sqrt(30²+35²)
    s, o, spl, ne, d0, path = score_poses(_poses((0, 0), (0, 40), (30, 40)), (30, 35))
    assert s and o
    assert ne == pytest.approx(5.0)
    assert path == pytest.approx(70.0)
    assert d0 == pytest.approx(math.hypot(30, 35))
    assert spl == pytest.approx(math.hypot(30, 35) / 70.0)


def test_enter_and_leave_is_oracle_success_only() -> None:
    s, o, spl, ne, _, _ = score_poses(_poses((0, 0), (30, 0), (30, 40)), (30, 10))
    assert not s and o and spl == 0.0 and ne == pytest.approx(30.0)


def test_never_enters() -> None:
    s, o, spl, _, _, _ = score_poses(_poses((0, 0), (0, 30), (40, 30)), (40, 0))
    assert not s and not o and spl == 0.0


def test_spl_capped_at_one_when_path_shorter_than_direct_distance() -> None:
    # stops within 20 m of the target: path 90 < d0 100, SPL = 100 / max(90, 100) = 1
    s, _, spl, ne, d0, path = score_poses(_poses((0, 0), (90, 0)), (100, 0))
    assert s and ne == pytest.approx(10.0) and path == 90.0 and spl == pytest.approx(1.0)


def test_radius_boundary_is_inclusive() -> None:
    s, o, *_ = score_poses(_poses((0, 0), (80, 0)), (100, 0))
    assert s and o


def test_budget_exhausted_during_sensing_scored_at_reached_pose() -> None:
    t = execute(ExecPose(0, 0, 50), [(50, 0, 50)], commitment_xy=(100, 0), budget=5)
    sc = score(t, (100, 0))
    assert sc.final_xy == pytest.approx((25.0, 0.0))
    assert sc.ne_m == pytest.approx(75.0) and not sc.success and not sc.oracle_success
    assert sc.budget_exhausted and sc.exhausted_during == "sensing"


def test_budget_exhausted_during_commitment_vs_full_budget() -> None:
    short = score(
        execute(ExecPose(0, 0, 50), [(20, 0, 50)], commitment_xy=(60, 0), budget=6), (60, 0)
    )
    full = score(
        execute(ExecPose(0, 0, 50), [(20, 0, 50)], commitment_xy=(60, 0), budget=200), (60, 0)
    )
    assert short.ne_m == pytest.approx(30.0) and not short.success
    assert short.exhausted_during == "commitment"
    assert (
        full.success
        and full.spl == pytest.approx(1.0)
        and full.path_length_m == pytest.approx(60.0)
    )
    assert full.actions == 13  # 12 forwards + STOP


def test_no_commitment_stays_in_denominator_at_start() -> None:
    start = ExecPose(0, 0, 50)
    none = score(execute(start, []), (200, 0))
    assert none.final_xy == (0.0, 0.0) and none.ne_m == 200.0 and not none.oracle_success
    hit = score(execute(start, [], commitment_xy=(200, 0)), (200, 0))
    agg = aggregate([none, hit])
    assert agg.n == 2 and agg.sr == 50.0 and agg.osr == 50.0
    assert agg.spl == pytest.approx(0.5)
    assert agg.ne_median_m == pytest.approx(100.0)


def test_empty_aggregate() -> None:
    assert aggregate([]).n == 0
