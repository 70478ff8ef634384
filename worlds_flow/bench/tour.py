"""`worlds bench tour`: tour synthesis on random request sets of a real map.

For each size n (requested objects) and seed, two request sets are drawn from the map's objects
(line classes excluded: roads, railways and waterways are rarely what a Reasoner asks about):
``clustered`` — n of the 3n objects nearest a random anchor, as Reasoners' requests around one
grounded place look — and ``uniform`` — n objects anywhere on the map. The start pose is the map
centre at 50 m (CityNav starts at ground + 50 m). Per set:

- cover: CP-SAT's cover size against the greedy cover on the *same* candidate views (ratio
  CP-SAT / greedy; < 1 means CP-SAT saved views), and whether CP-SAT proved optimality;
- time: total `plan_tour` wall time (targets, candidates, CP-SAT, ordering), ``repeats`` runs
  per set; p50 / p99 over all runs of that size;
- path: the tour's 3D length against nearest-neighbour order of the same stops (ratio), and,
  for tours of <= 8 stops, against brute force over all orders (must be equal).
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable, Sequence
from typing import Any

import numpy as np

from worlds_flow.planning.contract import Contract
from worlds_flow.planning.cover import greedy_cover
from worlds_flow.planning.limits import SolveLimits
from worlds_flow.planning.order import brute_force_order, nearest_neighbour_order, path_length
from worlds_flow.planning.tour import plan_tour, prepare
from worlds_flow.records import Pose, Request

LINE_CLASSES = ("road", "railway", "waterway")
TARGETS = {"p50_ms_10": 100.0, "p50_ms_100": 1000.0}


def _load(map_spec: str, log: Callable[[str], None]) -> tuple[Any, str]:
    from worlds_flow import paths
    from worlds_flow.sws import StructuredWorldState, load_prior

    p = paths.resolve_map(map_spec)
    name = map_spec
    if not p.exists():
        log(f"map {map_spec!r} is absent (no ../shared/data/osm here): using the demo map instead")
        p, name = paths.demo_map(), "demo (helsinki_centre)"
    t0 = time.perf_counter()
    sws = StructuredWorldState(load_prior(p))
    log(f"loaded {name}: {len(sws.prior)} objects in {time.perf_counter() - t0:.2f} s")
    return sws, name


def _pool(sws: Any) -> tuple[list[str], np.ndarray]:
    from worlds_flow.planning.views import map_area_of

    area = map_area_of(sws.prior)
    ids, cents = [], []
    for o in sws.prior:
        if o.cls in LINE_CLASSES or o.footprint.is_empty:
            continue
        c = o.centroid
        if area is not None and not area.contains(_pt(c)):
            continue
        ids.append(o.id)
        cents.append(c)
    return ids, np.asarray(cents, dtype=float)


def _pt(c: tuple[float, float]) -> Any:
    from shapely.geometry import Point

    return Point(c)


def _draw(
    rng: np.random.Generator, ids: list[str], cents: np.ndarray, n: int, mode: str
) -> list[str]:
    if mode == "uniform":
        pick = rng.choice(len(ids), size=n, replace=False)
    else:
        a = cents[rng.integers(len(ids))]
        near = np.argsort(np.hypot(*(cents - a).T))[: 3 * n]
        pick = rng.choice(near, size=n, replace=False)
    return [ids[i] for i in pick]


def _pct(xs: Sequence[float], q: float) -> float:
    return float(np.percentile(np.asarray(xs, dtype=float), q)) if len(xs) else math.nan


def run_tour_bench(
    map_spec: str = "london_city",
    sizes: Sequence[int] = (2, 5, 10, 20, 50, 100),
    *,
    seeds: int = 5,
    repeats: int = 3,
    limits: SolveLimits = SolveLimits(),
    modes: Sequence[str] = ("clustered", "uniform"),
    log: Callable[[str], None] = lambda m: None,
) -> dict[str, Any]:
    sws, name = _load(map_spec, log)
    contract = Contract().with_frame(sws.frame)
    ids, cents = _pool(sws)
    start = Pose(x=0.0, y=0.0, z=50.0)
    rows = []
    bound_hit = False
    for n in sizes:
        if n > len(ids):
            log(f"skipping size {n}: the map has only {len(ids)} eligible objects")
            continue
        times: list[float] = []
        per_mode: dict[str, dict[str, list[float]]] = {}
        for mode in modes:
            acc: dict[str, list[float]] = {
                k: []
                for k in (
                    "cp",
                    "greedy",
                    "ratio",
                    "optimal",
                    "stops",
                    "nn_ratio",
                    "bf_match",
                    "cands",
                    "work",
                )
            }
            for seed in range(seeds):
                rng = np.random.default_rng(1000 * n + seed + (0 if mode == "clustered" else 7))
                oids = _draw(rng, ids, cents, n, mode)
                reqs = [
                    Request(request_id=f"q{i}", reasoner_id=f"r{i % 3}", object_id=o, question="?")
                    for i, o in enumerate(oids)
                ]
                runs = []
                for _ in range(repeats):
                    tour = plan_tour(reqs, sws, contract, start, limits=limits)
                    runs.append(tour.solve_ms)
                times += runs
                prep = prepare(reqs, sws, contract)
                g = greedy_cover(prep.candidates.covers, len(prep.targets), prep.candidates.alt)
                acc["cp"].append(tour.cover_size)
                acc["greedy"].append(len(g))
                acc["ratio"].append(tour.cover_size / max(1, len(g)))
                acc["optimal"].append(float(tour.cover_optimal))
                acc["stops"].append(len(tour.stops))
                acc["cands"].append(tour.candidates)
                acc["work"].append(tour.cover_work)
                bound_hit |= tour.cover_ended in ("work", "wall") or tour.order_ended == "wall"
                pts = np.array([[s.view.x, s.view.y, s.view.alt] for s in tour.stops])
                s0 = (start.x, start.y, start.z)
                if len(pts):
                    nn = path_length(s0, pts, nearest_neighbour_order(s0, pts))
                    acc["nn_ratio"].append(tour.length_m / nn if nn > 0 else 1.0)
                if 0 < len(pts) <= 8:
                    bf = path_length(s0, pts, brute_force_order(s0, pts))
                    acc["bf_match"].append(float(abs(tour.length_m - bf) <= 1e-3 + 1e-9 * bf))
            per_mode[mode] = acc
        for mode, acc in per_mode.items():
            rows.append(
                {
                    "size": n,
                    "mode": mode,
                    "sets": seeds,
                    "candidates": float(np.mean(acc["cands"])),
                    "stops": float(np.mean(acc["stops"])),
                    "cover_cp_sat": float(np.mean(acc["cp"])),
                    "cover_greedy": float(np.mean(acc["greedy"])),
                    "cover_ratio": float(np.mean(acc["ratio"])),
                    "cover_ratio_min": float(np.min(acc["ratio"])),
                    "optimal_frac": float(np.mean(acc["optimal"])),
                    "path_vs_nn": float(np.mean(acc["nn_ratio"])) if acc["nn_ratio"] else math.nan,
                    "bf_checked": len(acc["bf_match"]),
                    "bf_equal": int(sum(acc["bf_match"])),
                    "work_max": float(np.max(acc["work"])),
                }
            )
        rows_n = [r for r in rows if r["size"] == n]
        for r in rows_n:
            r["plan_ms_p50"] = _pct(times, 50)
            r["plan_ms_p99"] = _pct(times, 99)
        log(f"size {n}: p50 {_pct(times, 50):.1f} ms, p99 {_pct(times, 99):.1f} ms")
    return {
        "map": name,
        "seeds": seeds,
        "repeats": repeats,
        "cover_work": limits.cover_work,
        "wall_s": limits.wall_s,
        "bound_hit": bound_hit,
        "rows": rows,
        "targets": _check_targets(rows),
    }


def _check_targets(rows: list[dict[str, Any]]) -> dict[str, Any]:
    def p50(n: int) -> float | None:
        r = [x["plan_ms_p50"] for x in rows if x["size"] == n]
        return r[0] if r else None

    opt = [x["optimal_frac"] for x in rows if x["size"] <= 50]
    bf = [(x["bf_equal"], x["bf_checked"]) for x in rows]
    return {
        "p50_10_le_100ms": None if p50(10) is None else p50(10) <= TARGETS["p50_ms_10"],
        "p50_100_le_1s": None if p50(100) is None else p50(100) <= TARGETS["p50_ms_100"],
        "optimal_proven_le_50": bool(opt) and all(v == 1.0 for v in opt),
        "path_equals_brute_force": all(e == c for e, c in bf),
        "brute_force_instances": sum(c for _e, c in bf),
    }


def format_table(res: dict[str, Any]) -> str:
    head = (
        f"{'n':>4} {'mode':<9} {'cand':>6} {'CP-SAT':>7} {'greedy':>7} {'ratio':>6} {'min':>5} "
        f"{'opt%':>5} {'p50 ms':>8} {'p99 ms':>8} {'path/NN':>8} {'=BF':>6} {'work':>7}"
    )
    lines = [
        f"tour synthesis on {res['map']}: {res['seeds']} sets per row, {res['repeats']} timed "
        f"runs per set, CP-SAT work bound {res['cover_work']:g} (deterministic s; wall safety "
        f"net {res['wall_s']:g} s; a bound ended some solve: {res['bound_hit']}), times per "
        "size, both modes; work: the most deterministic time a set's solves used",
        head,
        "-" * len(head),
    ]
    for r in res["rows"]:
        bf = f"{r['bf_equal']}/{r['bf_checked']}" if r["bf_checked"] else "-"
        lines.append(
            f"{r['size']:>4} {r['mode']:<9} {r['candidates']:>6.0f} {r['cover_cp_sat']:>7.1f} "
            f"{r['cover_greedy']:>7.1f} {r['cover_ratio']:>6.3f} {r['cover_ratio_min']:>5.2f} "
            f"{100 * r['optimal_frac']:>5.0f} {r['plan_ms_p50']:>8.1f} {r['plan_ms_p99']:>8.1f} "
            f"{r['path_vs_nn']:>8.3f} {bf:>6} {r['work_max']:>7.3f}"
        )
    t = res["targets"]
    lines += [
        "",
        "targets: "
        f"p50 <= 100 ms at n=10: {t['p50_10_le_100ms']}; "
        f"p50 <= 1 s at n=100: {t['p50_100_le_1s']}; "
        f"optimal proven for n <= 50: {t['optimal_proven_le_50']}; path == brute force on all "
        f"{t['brute_force_instances']} tours of <= 8 stops: {t['path_equals_brute_force']}",
        "ratio = CP-SAT cover / greedy cover on the same candidates (mean; min over sets); "
        "path/NN = tour length / nearest-neighbour order of the same stops (mean)",
        "Map data (c) OpenStreetMap contributors, ODbL 1.0.",
    ]
    return "\n".join(lines)
