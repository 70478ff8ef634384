"""What a request needs decides its coverage, and the route decides where the views go: seen-only
(geometric) requests take one view at the object's representative point, equal-count covers are
told apart by the tour from the start, views slide toward the route, and the order ends near the
goal when one is known."""

from __future__ import annotations

import itertools
import math

import numpy as np
import pytest
from shapely.geometry import Point, box
from tour_world import house, obj, world

from worlds_flow.planning.contract import Contract, ObservationGeometry
from worlds_flow.planning.order import path_length
from worlds_flow.planning.tour import plan_tour
from worlds_flow.records import Pose, Request

K = Contract()


def _req(rid: str, oid: str, kind: str = "geometric") -> Request:
    q = f"Is {oid} inside the park? [geo:inside x]" if kind == "geometric" else f"red car at {oid}?"
    return Request(request_id=rid, reasoner_id="r0", object_id=oid, question=q, kind=kind)


def test_a_map_question_on_a_large_lake_takes_one_view_at_its_point() -> None:
    """A 400 × 200 m lake (tiled into 2 × 1 cells when its whole footprint is needed): a question
    only the map answers needs the lake seen, so one view holds its representative point, the point
    the flow's observed rule tests; a visual question on it keeps every tile."""
    lake = obj("lake", box(1000, 0, 1400, 200), cls="water")
    sws = world([lake])
    seen = plan_tour([_req("q1", "lake")], sws, K, Pose(x=0, y=0, z=50))
    assert len(seen.stops) == 1
    fp = seen.stops[0].view.footprint()
    x, y = sws.get("lake").centroid
    assert fp.buffer(-K.coverage.margin_m + 1e-3).contains(Point(x, y))
    whole = plan_tour(
        [_req("q1", "lake"), _req("q2", "lake", "visual")], sws, K, Pose(x=0, y=0, z=50),
    )
    assert len(whole.stops) >= 2
    union = whole.stops[0].view.footprint().union(whole.stops[1].view.footprint())
    for s in whole.stops[2:]:
        union = union.union(s.view.footprint())
    assert union.contains(lake.footprint)
    assert all(set(s.request_ids) == {"q1", "q2"} for s in whole.stops)


def test_seen_points_of_two_large_parks_share_one_merged_view() -> None:
    """Two adjacent 150 m parks: their footprints together need four tiles, but their two points
    (150 m apart) fit one view, which only forms when merging works on point targets."""
    a = obj("a", box(0, 0, 150, 150), cls="park")
    b = obj("b", box(150, 0, 300, 150), cls="park")
    sws = world([a, b])
    tour = plan_tour([_req("q1", "a"), _req("q2", "b")], sws, K, Pose(x=-300, y=75, z=50))
    assert len(tour.stops) == 1 and set(tour.stops[0].request_ids) == {"q1", "q2"}
    fp = tour.stops[0].view.footprint()
    for o in ("a", "b"):
        assert fp.contains(Point(*sws.get(o).centroid))


def test_equal_count_covers_are_told_apart_by_the_tour_from_the_start() -> None:
    """Houses at x = 0, 30 and 50, views capped at 25 m (no view holds all three): {h0} + {h1, h2}
    is the lowest pair (10 + 16 m), but from a start far east a pair whose western view holds h0
    and h1 is the shorter tour (the lone h0 view would be a 40 m dead end)."""
    k = Contract(observation=ObservationGeometry(alt_max_m=25.0))
    sws = world([house("h0", 0, 0), house("h1", 30, 0), house("h2", 50, 0)])
    reqs = [_req(f"q{i}", f"h{i}", "visual") for i in range(3)]
    tour = plan_tour(reqs, sws, k, Pose(x=500, y=4, z=15))
    assert tour.cover_size == 2
    served = sorted(tuple(sorted(s.request_ids)) for s in tour.stops)
    assert ("q0",) not in served and ("q0", "q1") in served
    assert tour.stops[-1].request_ids[0] == "q0"  # flown east to west
    # Without a start to measure from, altitude alone decides: the lowest pair.
    from worlds_flow.planning.cover import solve_cover
    from worlds_flow.planning.tour import prepare

    prep = prepare(reqs, sws, k)
    low = solve_cover(prep.candidates.covers, len(prep.targets), prep.candidates.alt)
    cov = prep.candidates.covers
    owners = sorted(tuple(sorted({prep.targets.owner[t] for t in cov[c]})) for c in low.chosen)
    assert owners == [("h0",), ("h1", "h2")]


def test_a_view_slides_within_its_slack_toward_the_route() -> None:
    """An 8 m house seen at 10 m (20 m footprint, 2 m margin): its centre may move 4 m. With the
    route running south of it to a goal, the view moves onto the route's side and still holds the
    house with the margin."""
    h = house("h", 0, 0)
    sws = world([h])
    tour = plan_tour([_req("q", "h", "visual")], sws, K, Pose(x=100, y=-10, z=10), goal=(-100, -10))
    v = tour.stops[0].view
    assert v.alt == pytest.approx(10.0)
    assert v.y == pytest.approx(0.001, abs=1e-6)  # 4 m south, 1 mm inset
    assert v.footprint().buffer(-K.coverage.margin_m + 1e-6).contains(h.footprint)
    # No goal: the single view moves toward the start instead.
    alone = plan_tour([_req("q", "h", "visual")], sws, K, Pose(x=100, y=4, z=10))
    assert alone.stops[0].view.x == pytest.approx(7.999, abs=1e-6)


@pytest.mark.parametrize("seed", range(4))
def test_order_with_a_goal_matches_brute_force(seed: int) -> None:
    from worlds_flow.planning.order import end_costs, held_karp

    rng = np.random.default_rng(seed)
    n = 3 + seed
    pts = np.column_stack([rng.uniform(-500, 500, (n, 2)), rng.uniform(10, 120, n)])
    start, goal = (0.0, 0.0, 50.0), (float(rng.uniform(-500, 500)), float(rng.uniform(-500, 500)))
    end = end_costs(pts, goal)
    assert end is not None

    def route(order: tuple[int, ...]) -> float:
        return path_length(start, pts, order) + float(end[order[-1]])

    best = min(itertools.permutations(range(n)), key=route)
    assert route(held_karp(start, pts, end)) == pytest.approx(route(best), abs=1e-9)
    assert end[0] == pytest.approx(math.hypot(pts[0, 0] - goal[0], pts[0, 1] - goal[1]))


def test_placing_recorded_stops_again_keeps_every_served_point() -> None:
    """After the budget drops stops the kept ones are placed again from their recorded (mm-rounded)
    views: a merged view whose two points sit exactly at its margin must still hold both, however
    far the new route pulls it (it lost one when the rounding dropped a point from its box)."""
    from worlds_flow.planning.tour import place_tour

    sws = world([house("a", 0, 0), house("b", 40.4729, 19.0093)])
    reqs = [_req("q1", "a"), _req("q2", "b")]
    start = Pose(x=-400, y=300, z=50)
    tour = plan_tour(reqs, sws, K, start)
    assert len(tour.stops) == 1
    for goal in ((900.0, -700.0), (-900.0, 700.0), (0.0, 900.0), (900.0, 700.0)):
        (s,) = place_tour(tour.stops, reqs, sws, K, start, goal)
        inner = s.view.footprint().buffer(-K.coverage.margin_m + 1e-2)
        assert all(inner.contains(Point(*sws.get(o).centroid)) for o in ("a", "b")), goal


def _planar(start: Pose, stops: list[tuple[float, float]], goal: tuple[float, float]) -> float:
    pts = [(start.x, start.y), *stops, goal]
    return sum(math.dist(a, b) for a, b in itertools.pairwise(pts))


def test_a_seen_point_is_viewed_from_the_altitude_flown_not_descended_to() -> None:
    """A map question on a 40 m square needs its representative point (20, 20) seen: the cover's
    lowest view is at alt_min (10 m: centres within 8 m of the point), and the commitment point
    the route goes on to lies 11 m short of it. Flown at 50 m, descending to 10 m and climbing
    back buys nothing: the view stays at 50 m, where its box holds the straight line to the goal,
    so the stop adds no planar length (SPL) and no vertical action."""
    from worlds_flow.planning.budget import path_actions

    sws = world([obj("sq", box(0, 0, 40, 40), cls="plaza")])
    start, goal = Pose(x=-300, y=23, z=50), (9.0, 20.0)
    tour = plan_tour([_req("q", "sq")], sws, K, start, goal=goal)
    (s,) = tour.stops
    v = s.view
    assert v.alt == pytest.approx(50.0)
    assert v.footprint().buffer(-K.coverage.margin_m + 1e-3).contains(Point(20, 20))
    direct = math.dist((start.x, start.y), goal)
    assert _planar(start, [(v.x, v.y)], goal) == pytest.approx(direct, abs=1e-2)
    low = path_actions((start.x, start.y, 50.0), 0.0, [(12.0, 20.0, 10.0), (*goal, 10.0)],
                       K.motion)
    high = path_actions((start.x, start.y, 50.0), 0.0, [(v.x, v.y, v.alt), (*goal, v.alt)],
                        K.motion)
    assert high <= low - 20  # the 40 m descent is 20 actions


def test_a_raised_view_stops_at_what_its_object_resolves() -> None:
    """With 270 px required across an 8 m house, it resolves only up to 8 × 2016 / 540 ≈ 29.9 m:
    flown at 50 m, its view for a map question rises from 10 m to that bound and no higher, and
    still holds its point. The 20 m hall after it (resolvable to 74.7 m) is flown to from 29.9 m
    and the commitment leg keeps the altitude, so it takes 29.9 m too: no stop is climbed above
    the altitudes it is flown between. A visual question on the house keeps its view at the
    cover's altitude (the Examiner reads that image)."""
    from worlds_flow.planning.contract import Coverage

    k = Contract(coverage=Coverage(min_object_px=270.0))
    a_res = k.observation.resolvable_alt(8.0, 270.0)
    sws = world([house("h", 0, 0), house("hall", 300, 0, 20, 20)])
    start, goal = Pose(x=-200, y=4, z=50), (400.0, 0.0)
    reqs = [_req("q1", "h"), _req("q2", "hall")]
    h, hall = plan_tour(reqs, sws, k, start, goal=goal).stops
    assert h.request_ids == ("q1",) and hall.request_ids == ("q2",)
    assert h.view.alt == pytest.approx(a_res, abs=1e-3) and h.view.alt <= a_res
    for s, o in ((h, "h"), (hall, "hall")):
        inner = s.view.footprint().buffer(-k.coverage.margin_m + 1e-3)
        assert inner.contains(Point(*sws.get(o).centroid))
    assert hall.view.alt == pytest.approx(h.view.alt)
    reqs[0] = _req("q1", "h", "visual")
    h, hall = plan_tour(reqs, sws, k, start, goal=goal).stops
    assert h.view.alt == pytest.approx(10.0)  # 8 m + 2 × 2 m margin fits the 20 m footprint
    assert hall.view.alt == pytest.approx(10.0)  # flown to from 10 m: nothing to rise to
