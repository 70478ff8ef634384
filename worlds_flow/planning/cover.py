"""Set cover over candidate views: OR-Tools CP-SAT (exact, bounded by deterministic work), greedy.

The cover is chosen in this order: fewest views, then (when the start pose is given) the shortest
tour from the start, then the lowest total altitude. Two CP-SAT solves share the work bound
(`limits.SolveLimits.cover_work`, CP-SAT's deterministic time, one worker): the second gets what
the first left, as the solver counts it, so the result does not depend on the machine's load.
Each solve also has the wall-clock safety net ``wall_s``; a solve it ends is not repeatable, and
the result says which bound ended each solve (`limits.Ended`):

1. Count: ``W · Σx + Σ alt_dm · x`` with W larger than any possible altitude sum, which is
   exactly the lexicographic order (count, altitude). ``optimal`` is True only when the solver
   reports OPTIMAL here (the fewest views are proven over the candidate set).
2. Path (when ``start`` and the views' centres are given, the first solve found k views and the
   problem is small: k <= ``order.EXACT_MAX`` stops, at most ``PATH_MAX_CANDIDATES`` candidates):
   the same cover constraints with at most k views, plus an open path from the start through the
   chosen views (``add_circuit`` over the start and the candidates, an unchosen candidate on its
   self-loop, the leg back to the start free, or the planar leg to the goal when the route goes
   on to one: `order.end_costs`), minimising the path's 3D length in decimetres (the order's
   metric, `order.distance_matrix`) and then the total altitude (one view: a direct pick among
   the candidates that cover everything alone, no model; no other cover that few: nothing to
   solve). The first solve's
   cover in its best order is the hint, so the result is never longer than it; equal-count
   covers differ only in where the views are, and an SPL episode flies the shorter one.

The greedy cover (largest number of newly covered targets per view, lower altitude on ties, then
a pass that drops views made redundant by later picks) seeds CP-SAT as a hint, is the fallback
when CP-SAT finds no solution within its bounds, and is the benchmark's baseline.
"""

from __future__ import annotations

import time
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from ortools.sat.python import cp_model

from worlds_flow.errors import PlanningError
from worlds_flow.planning.limits import Ended, SolveLimits
from worlds_flow.planning.order import EXACT_MAX, distance_matrix, end_costs, held_karp

# The path solve has one arc literal per ordered pair of candidates: bound the model it builds.
PATH_MAX_CANDIDATES = 150


@dataclass(frozen=True)
class CoverResult:
    chosen: tuple[int, ...]  # candidate indices, sorted
    optimal: bool
    solver: str  # "cp-sat" | "greedy" | "none"
    status: str
    solve_ms: float
    path_status: str = "not run"  # the second (path) solve's status, or why it did not run
    ended: Ended = "not run"  # which bound ended the cover solve
    path_ended: Ended = "not run"  # which bound ended the path solves (the worse of the two)
    work: float = 0.0  # CP-SAT deterministic time used by all solves


def greedy_cover(covers: Sequence[np.ndarray], n_targets: int, alt: np.ndarray) -> list[int]:
    """Classic greedy set cover plus a reverse redundancy pass; raises on an uncoverable target."""
    if n_targets == 0:
        return []
    uncovered = np.ones(n_targets, dtype=bool)
    chosen: list[int] = []
    lens = np.array([len(c) for c in covers], dtype=int)
    ci = np.repeat(np.arange(len(covers)), lens)
    ti = np.concatenate(list(covers)) if len(covers) else np.zeros(0, dtype=int)
    while uncovered.any():
        gain = np.bincount(ci, weights=uncovered[ti], minlength=len(covers))
        if len(covers) == 0 or gain.max() <= 0:
            missing = np.flatnonzero(uncovered).tolist()
            raise PlanningError(
                f"no candidate view covers targets {missing[:5]}",
                where="planning.cover",
                fix="this is a planner bug; report it",
            )
        # Most new targets; ties by lower altitude.
        best = int(np.lexsort((alt, -gain))[0])
        chosen.append(best)
        uncovered[covers[best]] = False
    # Drop views whose targets are all covered by the others (latest picks cover the most rarely).
    count = np.zeros(n_targets, dtype=int)
    for c in chosen:
        count[covers[c]] += 1
    for c in sorted(chosen, key=lambda k: -alt[k]):
        if (count[covers[c]] > 1).all():
            count[covers[c]] -= 1
            chosen.remove(c)
    return sorted(chosen)


def _solver(work: float, wall_s: float, num_workers: int) -> cp_model.CpSolver:
    solver = cp_model.CpSolver()
    solver.parameters.max_deterministic_time = max(1e-3, float(work))
    solver.parameters.max_time_in_seconds = max(0.01, float(wall_s))  # the safety net only
    solver.parameters.num_workers = max(1, int(num_workers))
    # One worker is deterministic (more are not: keep 1 for repeatable tours); full LP
    # relaxation (level 2) gives it the set-cover bound that proves optimality in milliseconds
    # (level 1 stalls for seconds on 100-object sets).
    solver.parameters.linearization_level = 2
    # CP-SAT's own SIGINT catcher resets SIGINT to SIG_DFL when the solve ends, so a Ctrl-C
    # after any tour killed the process outright instead of reaching the caller's handler (a
    # flight's "send the vehicle home first"). The bounds end the solve anyway.
    solver.parameters.catch_sigint_signal = False
    return solver


def _ended(solver: cp_model.CpSolver, status: int) -> Ended:
    """Which bound ended a solve: proven, else the safety net when its wall time reached it,
    else the work bound."""
    if status in (cp_model.OPTIMAL, cp_model.INFEASIBLE):
        return "proven"
    if solver.wall_time >= 0.99 * solver.parameters.max_time_in_seconds:
        return "wall"
    return "work"


_RANK: dict[Ended, int] = {"not run": 0, "exact": 1, "proven": 2, "work": 3, "wall": 4}


def worse(a: Ended, b: Ended) -> Ended:
    """The bound that says less of two solves' results (a wall end over a work end over proof)."""
    return a if _RANK[a] >= _RANK[b] else b


def _cover_model(
    covers: Sequence[np.ndarray], n_targets: int
) -> tuple[cp_model.CpModel, list[cp_model.IntVar]]:
    """One boolean per candidate and one "some chosen view covers it" clause per target."""
    model = cp_model.CpModel()
    x = [model.new_bool_var(f"v{i}") for i in range(len(covers))]
    by_target: list[list[int]] = [[] for _ in range(n_targets)]
    for i, c in enumerate(covers):
        for t in c.tolist():
            by_target[t].append(i)
    for t, cands in enumerate(by_target):
        if not cands:
            raise PlanningError(
                f"target {t} has no candidate view",
                where="planning.cover",
                fix="this is a planner bug; report it",
            )
        model.add_bool_or([x[i] for i in cands])
    return model, x


def _another_cover(
    covers: Sequence[np.ndarray],
    n_targets: int,
    first: tuple[int, ...],
    work: float,
    limits: SolveLimits,
    num_workers: int,
) -> tuple[bool, float, Ended]:
    """Whether some other cover of at most len(first) views exists (else the path solve has
    nothing to choose from: spread-out requests often have one cover only); the work it used
    and which bound ended it."""
    model, x = _cover_model(covers, n_targets)
    model.add(sum(x) <= len(first))
    chosen = set(first)
    model.add_bool_or([~x[i] if i in chosen else x[i] for i in range(len(x))])
    solver = _solver(work, limits.wall_s, num_workers)
    status = solver.solve(model)
    found = status in (cp_model.OPTIMAL, cp_model.FEASIBLE)
    return found, solver.deterministic_time, "proven" if found else _ended(solver, status)


def _shortest_tour_cover(
    covers: Sequence[np.ndarray],
    n_targets: int,
    cost: np.ndarray,
    points: np.ndarray,
    start: Sequence[float],
    first: tuple[int, ...],
    work: float,
    limits: SolveLimits,
    num_workers: int,
    goal: Sequence[float] | None,
) -> tuple[tuple[int, ...], str, float, Ended]:
    """Solve 2 of the module docstring: at most len(first) views, the shortest open path from the
    start, then the lowest altitude, within ``work``. Returns (chosen, status, work used, which
    bound ended it); ``first`` when nothing is found."""
    d0, dm = distance_matrix(start, points)
    end = end_costs(points, goal)
    d0_dm = np.round(d0 * 10.0).astype(np.int64)  # decimetres: ties below 10 cm go to altitude
    dm_dm = np.round(dm * 10.0).astype(np.int64)
    m = len(covers)
    end_dm = np.zeros(m, dtype=np.int64) if end is None else np.round(end * 10.0).astype(np.int64)
    if len(first) == 1:
        # One view: the tour is one leg; the candidates that cover everything alone are known.
        whole = [i for i, c in enumerate(covers) if len(c) == n_targets]
        best = min(whole, key=lambda i: (int(d0_dm[i] + end_dm[i]), int(cost[i]), i))
        return (best,), "OPTIMAL", 0.0, "exact"
    another, used, ended = _another_cover(covers, n_targets, first, work, limits, num_workers)
    if not another:
        return first, "OPTIMAL" if ended == "proven" else "NO OTHER COVER FOUND", used, ended
    if work - used <= 0.0:
        return first, "no work left", used, "work"
    model, x = _cover_model(covers, n_targets)
    model.add(sum(x) <= len(first))
    # Node 0 is the start, node i + 1 candidate i; the leg back to the start closes the circuit
    # at no cost, which makes the circuit an open path from the start.
    arcs: list[tuple[int, int, cp_model.IntVar]] = []
    legs: list[tuple[int, cp_model.IntVar]] = []
    out = [model.new_bool_var(f"s{i}") for i in range(m)]
    back = [model.new_bool_var(f"e{i}") for i in range(m)]
    lit: dict[tuple[int, int], cp_model.IntVar] = {}
    for i in range(m):
        arcs.append((i + 1, i + 1, ~x[i]))
        arcs.append((0, i + 1, out[i]))
        arcs.append((i + 1, 0, back[i]))
        legs.append((int(d0_dm[i]), out[i]))
        legs.append((int(end_dm[i]), back[i]))
        for j in range(m):
            if i != j:
                a = model.new_bool_var(f"a{i}_{j}")
                lit[i, j] = a
                arcs.append((i + 1, j + 1, a))
                legs.append((int(dm_dm[i, j]), a))
    model.add_circuit(arcs)
    weight = int(np.sort(cost)[::-1][: len(first)].sum()) + 1  # above any altitude sum of <= k
    model.minimize(
        sum(weight * c * v for c, v in legs) + sum(int(cost[i]) * x[i] for i in range(m))
    )
    # Hint: the first cover in its best order.
    order = [first[k] for k in held_karp(start, points[list(first)], end_costs(
        points[list(first)], goal))]
    chosen_hint = set(first)
    nxt = dict(zip([-1, *order], order, strict=False))
    for i in range(m):
        model.add_hint(x[i], i in chosen_hint)
        model.add_hint(out[i], nxt.get(-1) == i)
        model.add_hint(back[i], bool(order) and order[-1] == i)
    for (i, j), a in lit.items():
        model.add_hint(a, nxt.get(i) == j)
    solver = _solver(work - used, limits.wall_s, num_workers)
    status = solver.solve(model)
    name = solver.status_name(status)
    used += solver.deterministic_time
    ended = worse(ended, _ended(solver, status))
    if status in (cp_model.OPTIMAL, cp_model.FEASIBLE):
        return tuple(i for i, v in enumerate(x) if solver.boolean_value(v)), name, used, ended
    return first, name, used, ended


def solve_cover(
    covers: Sequence[np.ndarray],
    n_targets: int,
    alt: np.ndarray,
    *,
    limits: SolveLimits = SolveLimits(),
    num_workers: int = 1,
    xy: np.ndarray | None = None,
    start: Sequence[float] | None = None,
    goal: Sequence[float] | None = None,
) -> CoverResult:
    """Fewest views covering all targets; then, given the start pose (x, y, z) and the views'
    centres ``xy``, the shortest tour from the start (on to ``goal`` (x, y) when given) among
    covers that few; then lowest altitude. ``limits.cover_work`` bounds all solves together."""
    t0 = time.perf_counter()
    if n_targets == 0:
        return CoverResult((), True, "none", "EMPTY", 0.0)
    hint = greedy_cover(covers, n_targets, alt)
    model, x = _cover_model(covers, n_targets)
    cost = np.maximum(1, np.round(np.asarray(alt) * 10.0)).astype(np.int64)
    weight = int(cost.sum()) + 1
    model.minimize(sum(weight * x[i] + int(cost[i]) * x[i] for i in range(len(x))))
    hint_set = set(hint)
    for i, v in enumerate(x):
        model.add_hint(v, i in hint_set)
    solver = _solver(limits.cover_work, limits.wall_s, num_workers)
    status = solver.solve(model)
    name = solver.status_name(status)
    work = solver.deterministic_time
    ended = _ended(solver, status)
    if status not in (cp_model.OPTIMAL, cp_model.FEASIBLE):
        ms = (time.perf_counter() - t0) * 1000.0
        return CoverResult(tuple(hint), False, "greedy", name, ms, ended=ended, work=work)
    chosen = tuple(i for i, v in enumerate(x) if solver.boolean_value(v))
    path_status, path_ended = "no start", "not run"
    if start is not None and xy is not None:
        # What the cover solve left of the work bound, as the solver counts it: never elapsed
        # time, which would make the path solve's share depend on the machine's load.
        left = float(limits.cover_work) - work
        if len(chosen) > EXACT_MAX or len(x) > PATH_MAX_CANDIDATES:
            path_status = "too large"
        elif len(x) == 1:
            path_status = "one candidate"
        elif left <= 0.0:
            path_status, path_ended = "no work left", "work"
        else:
            points = np.column_stack([np.asarray(xy, dtype=float), np.asarray(alt, dtype=float)])
            chosen, path_status, used, path_ended = _shortest_tour_cover(
                covers, n_targets, cost, points, start, chosen, left, limits, num_workers, goal
            )
            work += used
    ms = (time.perf_counter() - t0) * 1000.0
    return CoverResult(
        chosen, status == cp_model.OPTIMAL, "cp-sat", name, ms, path_status, ended, path_ended,
        work,
    )
