"""Set cover over candidate views: OR-Tools CP-SAT (exact, with a time limit) and greedy.

CP-SAT minimises the number of views first and the total altitude second, as one weighted
objective: ``W · Σx + Σ alt_dm · x`` with W larger than any possible altitude sum, which is exactly
the lexicographic order. ``optimal`` is True only when the solver reports OPTIMAL (the minimum is
proven over the candidate set). The greedy cover (largest number of newly covered targets per
view, lower altitude on ties, then a pass that drops views made redundant by later picks) seeds
CP-SAT as a hint, is the fallback when CP-SAT finds no solution within the limit, and is the
benchmark's baseline.
"""

from __future__ import annotations

import time
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from ortools.sat.python import cp_model

from worlds_flow.errors import PlanningError


@dataclass(frozen=True)
class CoverResult:
    chosen: tuple[int, ...]  # candidate indices, sorted
    optimal: bool
    solver: str  # "cp-sat" | "greedy" | "none"
    status: str
    solve_ms: float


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


def solve_cover(
    covers: Sequence[np.ndarray],
    n_targets: int,
    alt: np.ndarray,
    *,
    time_limit_s: float = 2.0,
    num_workers: int = 1,
) -> CoverResult:
    """Minimum-cardinality (then minimum total altitude) cover of all targets."""
    t0 = time.perf_counter()
    if n_targets == 0:
        return CoverResult((), True, "none", "EMPTY", 0.0)
    hint = greedy_cover(covers, n_targets, alt)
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
    cost = np.maximum(1, np.round(np.asarray(alt) * 10.0)).astype(np.int64)
    weight = int(cost.sum()) + 1
    model.minimize(sum(weight * x[i] + int(cost[i]) * x[i] for i in range(len(x))))
    hint_set = set(hint)
    for i, v in enumerate(x):
        model.add_hint(v, i in hint_set)
    solver = cp_model.CpSolver()
    solver.parameters.max_time_in_seconds = max(0.01, float(time_limit_s))
    solver.parameters.num_workers = max(1, int(num_workers))
    # One worker is deterministic; full LP relaxation (level 2) gives it the set-cover bound that
    # proves optimality in milliseconds (level 1 stalls for seconds on 100-object sets).
    solver.parameters.linearization_level = 2
    # CP-SAT's own SIGINT catcher resets SIGINT to SIG_DFL when the solve ends, so a Ctrl-C
    # after any tour killed the process outright instead of reaching the caller's handler (a
    # flight's "send the vehicle home first"). The time limit bounds the solve anyway.
    solver.parameters.catch_sigint_signal = False
    status = solver.solve(model)
    name = solver.status_name(status)
    ms = (time.perf_counter() - t0) * 1000.0
    if status in (cp_model.OPTIMAL, cp_model.FEASIBLE):
        chosen = tuple(i for i, v in enumerate(x) if solver.boolean_value(v))
        return CoverResult(chosen, status == cp_model.OPTIMAL, "cp-sat", name, ms)
    return CoverResult(tuple(hint), False, "greedy", name, ms)
