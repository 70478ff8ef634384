"""The set-cover and ordering solvers against known answers, brute force and baselines."""

from __future__ import annotations

import numpy as np
import pytest
from ortools.sat.python import cp_model

from worlds_flow.planning import cover as cover_mod
from worlds_flow.planning.cover import greedy_cover, solve_cover
from worlds_flow.planning.order import (
    brute_force_order,
    held_karp,
    nearest_neighbour_order,
    path_length,
    routing_order,
    solve_open_path,
)


def _trap() -> tuple[list[np.ndarray], np.ndarray]:
    """Greedy's classic trap: a 4-target view first, then two singletons; optimum is 2 views."""
    covers = [np.array(c) for c in ([0, 1, 2], [3, 4, 5], [1, 2, 3, 4], [0], [5])]
    alt = np.array([50.0, 50.0, 50.0, 10.0, 10.0])
    return covers, alt


def test_cp_sat_beats_greedy_on_its_trap_and_proves_it() -> None:
    covers, alt = _trap()
    assert len(greedy_cover(covers, 6, alt)) == 3
    res = solve_cover(covers, 6, alt)
    assert res.chosen == (0, 1) and res.optimal and res.solver == "cp-sat"


def test_tie_break_prefers_lower_views() -> None:
    covers = [np.array([0, 1]), np.array([0, 1]), np.array([0]), np.array([1])]
    alt = np.array([80.0, 30.0, 10.0, 10.0])
    res = solve_cover(covers, 2, alt)
    assert res.chosen == (1,)  # one view beats two lower ones; of the single views, the lower


def test_greedy_is_the_fallback_when_cp_sat_has_no_solution(monkeypatch) -> None:
    covers, alt = _trap()

    class NoSolution(cp_model.CpSolver):
        def solve(self, model, callback=None):  # noqa: ANN001 - the real signature
            super().solve(cp_model.CpModel())  # a response to read the work from, no solution
            return cp_model.UNKNOWN

    monkeypatch.setattr(cover_mod.cp_model, "CpSolver", NoSolution)
    res = solve_cover(covers, 6, alt)
    assert res.solver == "greedy" and not res.optimal and res.status == "UNKNOWN"
    assert res.ended == "work"  # not proven, and well inside the wall-clock safety net
    assert res.chosen == tuple(sorted(greedy_cover(covers, 6, alt)))


@pytest.mark.parametrize("seed", range(6))
def test_held_karp_matches_brute_force(seed: int) -> None:
    rng = np.random.default_rng(seed)
    n = 3 + seed  # 3..8 stops
    pts = np.column_stack([rng.uniform(-500, 500, (n, 2)), rng.uniform(10, 120, n)])
    start = (0.0, 0.0, 0.0)
    exact = path_length(start, pts, held_karp(start, pts))
    assert exact == pytest.approx(path_length(start, pts, brute_force_order(start, pts)), abs=1e-9)
    assert exact <= path_length(start, pts, nearest_neighbour_order(start, pts)) + 1e-9


def test_routing_handles_larger_tours_as_an_open_path() -> None:
    rng = np.random.default_rng(7)
    pts = np.column_stack([rng.uniform(0, 2000, (30, 2)), np.full(30, 50.0)])
    start = (0.0, 0.0, 0.0)
    res = solve_open_path(start, pts)
    assert res.method == "routing-gls" and sorted(res.order) == list(range(30))
    assert res.length_m <= path_length(start, pts, nearest_neighbour_order(start, pts)) + 1e-6
    # On a small instance routing finds the exact optimum too (the open-path model is right).
    small = pts[:7]
    assert path_length(start, small, routing_order(start, small)[0]) == pytest.approx(
        path_length(start, small, held_karp(start, small)), rel=1e-4
    )


def test_open_path_does_not_return_to_start() -> None:
    """Points on a line heading away: a closed tour would come back, an open path must not."""
    pts = np.array([[100.0, 0, 0], [200.0, 0, 0], [300.0, 0, 0]])
    res = solve_open_path((0.0, 0.0, 0.0), pts)
    assert res.order == (0, 1, 2) and res.length_m == pytest.approx(300.0)
