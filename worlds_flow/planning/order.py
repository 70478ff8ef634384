"""Open-path ordering of a tour's stops: start at the current pose, visit every view once, end
anywhere; minimise 3D travel (straight legs between (x, y, height above ground)). When the route
goes on to a known goal after the last stop (the commitment leg's expected end), each stop's leg
to it is added as its end cost (`end_costs`: planar, since that leg keeps the altitude reached).

Which solver runs:
- n <= ``EXACT_MAX`` (12) stops: exact Held–Karp dynamic programme over subsets, vectorised per
  subset size with numpy (proven optimal, a few milliseconds).
- larger n: OR-Tools routing (one vehicle from the start node to a dummy end node that every stop
  reaches at zero cost, which turns the closed routing model into an open path), first solution by
  PATH_CHEAPEST_ARC, improved by guided local search until it has generated
  ``SolveLimits.order_solutions`` solutions (a deterministic bound: the same stops give the same
  order on any machine; not proven optimal), with the wall-clock safety net ``wall_s``.
Nearest-neighbour and brute force are here too as the benchmark's baseline and reference.
"""

from __future__ import annotations

import itertools
import math
import time
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from worlds_flow.planning.limits import Ended, SolveLimits

EXACT_MAX = 12


@dataclass(frozen=True)
class OrderResult:
    order: tuple[int, ...]  # indices into the points
    length_m: float
    method: str  # "trivial" | "held-karp" | "routing-gls"
    optimal: bool
    ended: Ended = "exact"  # which bound ended the search ("work": the solution limit)


def _as_arrays(start: Sequence[float], pts: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    p = np.asarray(pts, dtype=float).reshape(-1, 3)
    s = np.asarray(start, dtype=float).reshape(3)
    return s, p


def distance_matrix(start: Sequence[float], pts: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(d0, D): 3D distances from the start to each point, and between points."""
    s, p = _as_arrays(start, pts)
    d0 = np.linalg.norm(p - s, axis=1)
    dm = np.linalg.norm(p[:, None, :] - p[None, :, :], axis=2)
    return d0, dm


def end_costs(pts: np.ndarray, goal: Sequence[float] | None) -> np.ndarray | None:
    """Per stop, the planar leg from it to ``goal`` (x, y); None without a goal."""
    if goal is None:
        return None
    p = np.asarray(pts, dtype=float).reshape(-1, 3)
    return np.hypot(p[:, 0] - float(goal[0]), p[:, 1] - float(goal[1]))


def path_length(start: Sequence[float], pts: np.ndarray, order: Sequence[int]) -> float:
    s, p = _as_arrays(start, pts)
    if len(order) == 0:
        return 0.0
    seq = np.vstack([s, p[list(order)]])
    return float(np.linalg.norm(np.diff(seq, axis=0), axis=1).sum())


def nearest_neighbour_order(start: Sequence[float], pts: np.ndarray) -> tuple[int, ...]:
    d0, dm = distance_matrix(start, pts)
    n = len(d0)
    left = np.ones(n, dtype=bool)
    order: list[int] = []
    cur = d0
    for _ in range(n):
        k = int(np.argmin(np.where(left, cur, np.inf)))
        order.append(k)
        left[k] = False
        cur = dm[k]
    return tuple(order)


def brute_force_order(start: Sequence[float], pts: np.ndarray) -> tuple[int, ...]:
    """Every permutation (reference for small n only)."""
    d0, dm = distance_matrix(start, pts)
    n = len(d0)
    if n > 9:
        raise ValueError("brute force is for n <= 9")
    best, best_len = (), math.inf
    for perm in itertools.permutations(range(n)):
        length = d0[perm[0]] + sum(dm[a, b] for a, b in itertools.pairwise(perm)) if n else 0.0
        if length < best_len - 1e-12:
            best, best_len = perm, length
    return tuple(best)


def held_karp(
    start: Sequence[float], pts: np.ndarray, end: np.ndarray | None = None
) -> tuple[int, ...]:
    """Exact open path by DP over subsets: dp[S, j] = shortest start→…→j visiting exactly S; the
    last stop minimises dp[all, j] + end[j] (``end``: `end_costs`, zero without a goal)."""
    d0, dm = distance_matrix(start, pts)
    n = len(d0)
    if n == 0:
        return ()
    full = 1 << n
    dp = np.full((full, n), np.inf)
    parent = np.full((full, n), -1, dtype=np.int16)
    for j in range(n):
        dp[1 << j, j] = d0[j]
    masks = np.arange(full)
    popcount = np.zeros(full, dtype=np.int64)
    for b in range(n):
        popcount += (masks >> b) & 1
    bits = 1 << np.arange(n)
    dmt = dm.T  # dmt[j, i] = D[i, j]
    for k in range(2, n + 1):
        layer = masks[popcount == k]
        prev = layer[:, None] ^ bits[None, :]  # (m, n_j): S without j (bigger if j not in S)
        has_j = (layer[:, None] & bits[None, :]) != 0
        prev = np.where(has_j, prev, 0)
        vals = dp[prev] + dmt[None, :, :]  # (m, n_j, n_i)
        vals[:, np.arange(n), np.arange(n)] = np.inf
        best_i = np.argmin(vals, axis=2)
        best = np.take_along_axis(vals, best_i[..., None], axis=2)[..., 0]
        best = np.where(has_j, best, np.inf)
        dp[layer] = best
        parent[layer] = np.where(has_j, best_i, -1)
    mask = full - 1
    j = int(np.argmin(dp[mask] + (0.0 if end is None else np.asarray(end, dtype=float))))
    order = [j]
    while True:
        i = int(parent[mask, j])
        if i < 0:
            break
        mask ^= 1 << j
        j = i
        order.append(j)
    return tuple(reversed(order))


def routing_order(
    start: Sequence[float],
    pts: np.ndarray,
    limits: SolveLimits = SolveLimits(),
    end: np.ndarray | None = None,
) -> tuple[tuple[int, ...], Ended]:
    """OR-Tools routing, start node 0, stops 1..n, dummy end n+1 reachable from every stop at its
    end cost (0 without a goal). Returns the order and which bound ended the search."""
    from ortools.constraint_solver import pywrapcp, routing_enums_pb2

    d0, dm = distance_matrix(start, pts)
    n = len(d0)
    size = n + 2
    big = 10**9
    cost = np.full((size, size), big, dtype=np.int64)
    cost[0, 1 : n + 1] = np.round(d0 * 100.0)  # centimetres
    cost[1 : n + 1, 1 : n + 1] = np.round(dm * 100.0)
    cost[1 : n + 1, n + 1] = 0 if end is None else np.round(np.asarray(end) * 100.0)
    cost[0, n + 1] = big  # the path must visit the stops
    np.fill_diagonal(cost, 0)
    manager = pywrapcp.RoutingIndexManager(size, 1, [0], [n + 1])
    routing = pywrapcp.RoutingModel(manager)
    # The matrix, not a Python callback: the search runs in C++ without taking the GIL per arc
    # (about four times the solutions per second).
    cb = routing.RegisterTransitMatrix(cost.tolist())
    routing.SetArcCostEvaluatorOfAllVehicles(cb)
    params = pywrapcp.DefaultRoutingSearchParameters()
    params.first_solution_strategy = routing_enums_pb2.FirstSolutionStrategy.PATH_CHEAPEST_ARC
    params.local_search_metaheuristic = (
        routing_enums_pb2.LocalSearchMetaheuristic.GUIDED_LOCAL_SEARCH
    )
    params.solution_limit = int(limits.order_solutions)
    params.time_limit.FromMilliseconds(max(10, int(limits.wall_s * 1000)))  # the safety net
    t0 = time.perf_counter()
    sol = routing.SolveWithParameters(params)
    ended: Ended = "wall" if time.perf_counter() - t0 >= 0.99 * limits.wall_s else "work"
    if sol is None:  # pragma: no cover - a complete graph always has a path
        return nearest_neighbour_order(start, pts), ended
    order: list[int] = []
    idx = routing.Start(0)
    while not routing.IsEnd(idx):
        node = manager.IndexToNode(idx)
        if 1 <= node <= n:
            order.append(node - 1)
        idx = sol.Value(routing.NextVar(idx))
    return tuple(order), ended


def solve_open_path(
    start: Sequence[float],
    pts: np.ndarray,
    *,
    limits: SolveLimits = SolveLimits(),
    exact_max: int = EXACT_MAX,
    goal: Sequence[float] | None = None,
) -> OrderResult:
    """The order of the stops; ``goal`` (x, y): the route goes on there after the last stop.
    ``length_m`` is the path through the stops (without the leg to the goal)."""
    s, p = _as_arrays(start, pts)
    n = len(p)
    end = end_costs(p, goal)
    if n <= 1:
        order: tuple[int, ...] = tuple(range(n))
        return OrderResult(order, path_length(s, p, order), "trivial", True)
    if n <= exact_max:
        order = held_karp(s, p, end)
        return OrderResult(order, path_length(s, p, order), "held-karp", True)
    order, ended = routing_order(s, p, limits, end)
    return OrderResult(order, path_length(s, p, order), "routing-gls", False, ended)
