"""A fixed seed and config give one tour: the solves are bounded by deterministic work, not by the
wall clock, so a slow or loaded machine plans what a quiet one plans, and the plan records which
bound ended each solve (a wall-clock end, the safety net, marks a plan that may not repeat)."""

from __future__ import annotations

import threading
from collections.abc import Iterator
from types import SimpleNamespace

import numpy as np
import pytest
from pydantic import ValidationError
from tour_world import house, world

from worlds_flow.planning import cover as cover_mod
from worlds_flow.planning.contract import Contract, ObservationGeometry
from worlds_flow.planning.cover import solve_cover
from worlds_flow.planning.limits import SolveLimits
from worlds_flow.planning.order import EXACT_MAX, solve_open_path
from worlds_flow.planning.tour import TourPlan, plan_tour
from worlds_flow.records import Pose, Request


def _req(rid: str, oid: str) -> Request:
    return Request(request_id=rid, reasoner_id="r0", object_id=oid, question=f"red car at {oid}?",
                   kind="visual")


def _three_houses() -> tuple[list[Request], object, Contract]:
    """test_tour_route's case: two equal-count covers that only the path solve tells apart."""
    k = Contract(observation=ObservationGeometry(alt_max_m=25.0))
    sws = world([house("h0", 0, 0), house("h1", 30, 0), house("h2", 50, 0)])
    return [_req(f"q{i}", f"h{i}") for i in range(3)], sws, k


def _stops(plan: TourPlan) -> list[tuple[float, float, float, tuple[str, ...]]]:
    return [(s.view.x, s.view.y, s.view.alt, s.request_ids) for s in plan.stops]


@pytest.fixture
def busy() -> Iterator[None]:
    """A thread that spins Python bytecode (it competes for the GIL and a core) while planning."""
    stop = threading.Event()

    def spin() -> None:
        n = 0
        while not stop.is_set():
            n += 1

    t = threading.Thread(target=spin, daemon=True)
    t.start()
    yield
    stop.set()
    t.join()


def test_a_slow_wall_clock_leaves_the_path_solve_its_share(monkeypatch) -> None:
    """The path solve's share of the bound is what the cover solve left of the work, not of the
    seconds: with a clock that jumps 100 s per reading, the plan is the one a fast clock gives
    (before: "no time left", the path solve skipped, the lowest pair flown instead)."""
    reqs, sws, k = _three_houses()
    quiet = plan_tour(reqs, sws, k, Pose(x=500, y=4, z=15))
    now = [0.0]

    def slow() -> float:
        now[0] += 100.0
        return now[0]

    monkeypatch.setattr(cover_mod, "time", SimpleNamespace(perf_counter=slow))
    loaded = plan_tour(reqs, sws, k, Pose(x=500, y=4, z=15))
    assert _stops(loaded) == _stops(quiet)
    assert ("q0",) not in [tuple(sorted(s.request_ids)) for s in loaded.stops]
    assert loaded.cover_ended == quiet.cover_ended == "proven"


def test_a_busy_machine_plans_the_same_tour(busy) -> None:
    reqs, sws, k = _three_houses()
    limits = SolveLimits()
    first = plan_tour(reqs, sws, k, Pose(x=500, y=4, z=15), limits=limits)
    again = plan_tour(reqs, sws, k, Pose(x=500, y=4, z=15), limits=limits)
    assert _stops(first) == _stops(again) and first.cover_work == again.cover_work


def _hard_cover(seed: int = 3) -> tuple[list[np.ndarray], int, np.ndarray]:
    """A random set cover that takes CP-SAT seconds to prove: a small work bound ends it."""
    rng = np.random.default_rng(seed)
    t = 120
    covers = [np.unique(rng.integers(0, t, rng.integers(1, 8))) for _ in range(300)]
    covers += [np.array([i]) for i in range(t)]
    return covers, t, rng.uniform(10, 60, len(covers))


def test_the_work_bound_ends_a_hard_solve_the_same_way_each_time(busy) -> None:
    covers, t, alt = _hard_cover()
    limits = SolveLimits(cover_work=0.05)
    a = solve_cover(covers, t, alt, limits=limits)
    b = solve_cover(covers, t, alt, limits=limits)
    assert a.ended == "work" and not a.optimal
    assert a.chosen == b.chosen and a.work == b.work
    covered = np.zeros(t, dtype=bool)
    for c in a.chosen:
        covered[covers[c]] = True
    assert covered.all()


def test_the_plan_records_which_bound_ended_each_solve() -> None:
    reqs, sws, k = _three_houses()
    plan = plan_tour(reqs, sws, k, Pose(x=500, y=4, z=15))
    assert plan.cover_ended == "proven" and plan.order_ended == "exact" and plan.cover_work > 0
    # A bound too small for the cover solve to find a cover: the greedy cover, and "work" says
    # the work bound ended it (not the wall clock, not a proof).
    covers, t, alt = _hard_cover()
    res = solve_cover(covers, t, alt, limits=SolveLimits(cover_work=1e-6))
    assert res.solver == "greedy" and res.ended == "work"
    again = TourPlan.model_validate_json(plan.model_dump_json())
    assert again.cover_ended == "proven"


def test_routing_is_bounded_by_a_solution_count(busy) -> None:
    """More stops than the exact method takes: guided local search stops after its solutions,
    so the order is the same under load, and the record says the work bound ended it."""
    rng = np.random.default_rng(11)
    n = EXACT_MAX + 18
    pts = np.column_stack([rng.uniform(0, 1500, (n, 2)), rng.uniform(20, 60, n)])
    limits = SolveLimits(order_solutions=150)
    a = solve_open_path((0.0, 0.0, 50.0), pts, limits=limits)
    b = solve_open_path((0.0, 0.0, 50.0), pts, limits=limits)
    assert a.method == "routing-gls" and a.ended == "work"
    assert a.order == b.order and sorted(a.order) == list(range(n))


def test_the_wall_clock_safety_net_is_named_when_it_ends_a_solve(monkeypatch) -> None:
    """The safety net is recognised from the solver's own wall time (no timing here: a stand-in
    solver reports that it used its whole wall limit)."""
    covers, t, alt = _hard_cover()
    real = cover_mod.cp_model.CpSolver

    class OutOfTime(real):
        @property
        def wall_time(self) -> float:
            return self.parameters.max_time_in_seconds

    monkeypatch.setattr(cover_mod.cp_model, "CpSolver", OutOfTime)
    res = solve_cover(covers, t, alt, limits=SolveLimits(cover_work=0.05))
    assert res.ended == "wall"


def test_old_configs_with_a_time_limit_still_load() -> None:
    """`time_limit_s` was a wall-clock bound: it is read as the safety net."""
    old = SolveLimits.model_validate({"time_limit_s": 3.0})
    assert old.wall_s == 3.0 and old.cover_work == SolveLimits().cover_work
    with pytest.raises(ValidationError, match="not both"):
        SolveLimits.model_validate({"time_limit_s": 3.0, "wall_s": 4.0})


def test_the_repeatable_plan_does_not_wait_for_the_clock() -> None:
    """The proven solves stop on proof, far inside the default bounds (no timed assertion: the
    work they used is a property of the problem)."""
    reqs, sws, k = _three_houses()
    plan = plan_tour(reqs, sws, k, Pose(x=500, y=4, z=15))
    assert plan.cover_work < SolveLimits().cover_work / 10
