"""The coverage rule holds on a real map: every covered request's object lies inside the views
that list it (on the shared london_city extract; skipped when ../shared is absent)."""

from __future__ import annotations

import numpy as np
from shapely.ops import unary_union

from worlds_flow.planning.contract import Contract
from worlds_flow.planning.tour import plan_tour, prepare
from worlds_flow.planning.views import coverage_geometry, map_area_of
from worlds_flow.records import Pose, Request


def test_real_map_tours_cover_what_they_claim(london_map) -> None:
    from worlds_flow.sws import StructuredWorldState, load_prior

    sws = StructuredWorldState(load_prior(london_map))
    k = Contract().with_frame(sws.frame)
    rng = np.random.default_rng(3)
    pool = [o for o in sws.prior if o.cls in ("building", "parking", "park", "poi", "tree")]
    anchor = np.asarray(pool[int(rng.integers(len(pool)))].centroid)
    near = sorted(pool, key=lambda o: float(np.hypot(*(np.asarray(o.centroid) - anchor))))[:60]
    picks = [near[i] for i in rng.choice(60, size=20, replace=False)]
    reqs = [
        Request(request_id=f"q{i}", reasoner_id="r0", object_id=o.id, question="?")
        for i, o in enumerate(picks)
    ]
    tour = plan_tour(reqs, sws, k, Pose(x=0, y=0, z=50))
    assert tour.cover_optimal and tour.solver == "cp-sat"
    area = map_area_of(sws.prior)
    uncovered = {u.request_id for u in tour.uncovered}
    for r, o in zip(reqs, picks, strict=True):
        if r.request_id in uncovered:
            continue
        stops = [s for s in tour.stops if r.request_id in s.request_ids]
        assert stops, f"{r.request_id} neither covered nor reported"
        g = coverage_geometry(o, k)[0].intersection(area)
        union = unary_union([s.view.footprint() for s in stops])
        assert union.buffer(1e-6).contains(g)
        assert all(k.observation.alt_min_m <= s.view.alt <= k.observation.alt_max_m for s in stops)
    # Fewer views than objects: merged views really hold several requests.
    assert tour.cover_size < len(reqs)
    # The cover is no larger than greedy's on the same candidates.
    from worlds_flow.planning.cover import greedy_cover

    prep = prepare(reqs, sws, k)
    assert tour.cover_size <= len(
        greedy_cover(prep.candidates.covers, len(prep.targets), prep.candidates.alt)
    )
