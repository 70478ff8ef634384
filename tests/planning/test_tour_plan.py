"""plan_tour on worlds where the minimum cover and the best order are known by construction."""

from __future__ import annotations

import math

import pytest
from shapely.geometry import LineString, Point, box
from shapely.ops import unary_union
from tour_world import FRAME, house, obj, requests_for, world

from worlds_flow.errors import ConfigError, PlanningError
from worlds_flow.planning.contract import Contract, Coverage, ObservationGeometry, load_contract
from worlds_flow.planning.tour import TourPlan, plan_tour
from worlds_flow.records import Pose, Request

K = Contract()
START = Pose(x=0.0, y=0.0, z=0.0)


def three_clusters():
    """Three clusters of four 8 m houses, 600 m apart: one view per cluster is the minimum."""
    objs = []
    for c, (cx, cy) in enumerate([(0, 0), (600, 0), (0, 600)]):
        for k in range(4):
            objs.append(house(f"c{c}h{k}", cx + 12 * (k % 2), cy + 12 * (k // 2)))
    return objs


def test_three_clusters_need_three_views_proven_optimal() -> None:
    objs = three_clusters()
    sws = world(objs)
    tour = plan_tour(requests_for([o.id for o in objs]), sws, K, START)
    assert tour.cover_size == 3 and len(tour.stops) == 3
    assert tour.solver == "cp-sat" and tour.cover_optimal and tour.solver_status == "OPTIMAL"
    assert tour.uncovered == ()
    # Each stop serves exactly the four requests of one cluster, and its footprint holds them.
    served = sorted(sorted(int(r[1:]) for r in s.request_ids) for s in tour.stops)
    assert served == [[4 * c + k for k in range(4)] for c in range(3)]
    for s in tour.stops:
        fp = s.view.footprint()
        for rid in s.request_ids:
            o = sws.get(objs[int(rid[1:])].id)
            assert fp.contains(o.footprint.buffer(K.coverage.margin_m - 1e-6))
        # Lowest view that holds the cluster (20 m + 2 × 2 m margin = 24 m wide -> 12 m up).
        assert s.view.alt == pytest.approx(12.0)
    assert set(tour.covered_request_ids) == {f"r{i}" for i in range(12)}
    assert tour.stops[0].request_ids[0] == "r0"  # nearest cluster first from the origin


def test_line_of_stops_is_flown_end_to_end() -> None:
    """Five houses 300 m apart on a line (too far to share a view): the best open path from the
    west end visits them west to east, length 5 × 300 m when starting at the views' height, less
    the last view's slack: with no goal after it, it is placed 4 m back toward the previous one
    (an 8 m house in a 20 m footprint with 2 m margins; 1 mm inset against rounding)."""
    objs = [house(f"h{k}", 300.0 * (k + 1) - 4, -4) for k in range(5)]
    sws = world(objs)
    reqs = requests_for(["h3", "h0", "h4", "h2", "h1"])
    start = Pose(x=0.0, y=0.0, z=10.0)
    tour = plan_tour(reqs, sws, K, start)
    xs = [s.view.x for s in tour.stops]
    assert xs == pytest.approx([300.0, 600.0, 900.0, 1200.0, 1496.001])
    assert [s.index for s in tour.stops] == [0, 1, 2, 3, 4]
    assert tour.length_m == pytest.approx(1496.001)
    assert tour.order_optimal and tour.order_method == "held-karp"
    # From the east end the order reverses.
    back = plan_tour(reqs, sws, K, Pose(x=1800.0, y=0.0, z=10.0))
    assert [s.view.x for s in back.stops] == pytest.approx([1500.0, 1200.0, 900.0, 600.0, 303.999])
    # Flight time under κ: 1496 m at 5 m/s + 5 dwells of 2 s.
    assert tour.flight_time_s == pytest.approx(1496.001 / 5.0 + 5 * 2.0)
    assert tour.end_pose() == Pose(x=1496.001, y=0.0, z=10.0, yaw_deg=0.0)


def test_several_requests_on_one_object_share_a_view() -> None:
    sws = world([house("a", 0, 0), house("b", 500, 0)])
    reqs = [
        Request(request_id="r1:q1", reasoner_id="r1", object_id="a", question="red roof?"),
        Request(request_id="r2:q1", reasoner_id="r2", object_id="a", question="car on top?"),
        Request(request_id="r2:q2", reasoner_id="r2", object_id="b", question="flat roof?"),
    ]
    tour = plan_tour(reqs, sws, K, START)
    assert tour.cover_size == 2
    assert tour.stops[0].request_ids == ("r1:q1", "r2:q1")
    assert tour.stops[1].request_ids == ("r2:q2",)


def test_object_larger_than_the_largest_footprint_is_tiled() -> None:
    """A 500 × 300 m park: the largest footprint is 240 m, so it is cut into tiles that together
    hold the whole park; the request is served by every tile stop."""
    park = obj("park", box(1000, 1000, 1500, 1300), cls="park")
    sws = world([park, house("h", 0, 0)])
    tour = plan_tour(requests_for(["park", "h"]), sws, K, START)
    park_stops = [s for s in tour.stops if "r0" in s.request_ids]
    assert len(park_stops) == 6  # ceil(495/231) × ceil(295/231) = 3 × 2 cells
    assert all(s.view.alt <= K.observation.alt_max_m for s in park_stops)
    union = unary_union([s.view.footprint() for s in park_stops])
    assert union.contains(park.footprint)
    assert tour.cover_optimal and tour.uncovered == ()


def test_points_and_lines_use_their_documented_buffers() -> None:
    """A POI is a 5 m disc (10 m across + margins -> lowest view 10 m up); a 500 m road corridor
    of half-width 4 m is tiled along its length."""
    sws = world(
        [
            obj("poi", Point(0, 0), cls="poi"),
            obj("road", LineString([(200, 0), (700, 0)]), cls="road"),
        ]
    )
    tour = plan_tour(requests_for(["poi", "road"]), sws, K, START)
    poi = [s for s in tour.stops if "r0" in s.request_ids]
    assert len(poi) == 1 and poi[0].view.alt == pytest.approx(10.0)
    road = [s for s in tour.stops if "r1" in s.request_ids]
    assert len(road) == 3
    assert unary_union([s.view.footprint() for s in road]).contains(
        LineString([(200, 0), (700, 0)]).buffer(4.0, cap_style="flat")
    )


def test_unresolvable_object_is_reported_not_dropped() -> None:
    """With 500 px required across an object, a 3 m wide shed cannot be resolved even at 10 m
    (a_res = 3 × 2016 / (500 × 2) ≈ 6 m < alt_min), a 30 m hall can."""
    k = Contract(coverage=Coverage(min_object_px=500.0))
    sws = world([house("shed", 0, 0, 3, 5), house("hall", 100, 0, 30, 30)])
    tour = plan_tour(requests_for(["shed", "hall"]), sws, k, START)
    assert tour.cover_size == 1 and tour.stops[0].request_ids == ("r1",)
    assert len(tour.uncovered) == 1
    u = tour.uncovered[0]
    assert (u.request_id, u.object_id) == ("r0", "shed") and u.reason.startswith("unresolvable")


def test_resolvability_bound_forces_lower_tiles() -> None:
    """With 160 px required, a 12 m-wide row of sheds is resolvable only up to
    12 × 2016 / (160 × 2) = 75.6 m: the 200 m row, which fits one view at 102 m under the default
    rule, must be tiled below 75.6 m."""
    k = Contract(coverage=Coverage(min_object_px=160.0))
    row = house("row", 0, 0, 200, 12)  # 204 m + margins fits 120 m (240 m) but not 75.6 m
    tour = plan_tour(requests_for(["row"]), world([row]), k, START)
    a_res = 12 * 2016 / (160 * 2)
    assert len(tour.stops) == 2
    assert all(s.view.alt <= a_res + 1e-6 for s in tour.stops)
    loose = plan_tour(requests_for(["row"]), world([row]), K, START)
    assert len(loose.stops) == 1 and loose.stops[0].view.alt == pytest.approx(102.0)


def test_object_outside_the_map_is_uncovered_with_reason() -> None:
    lon, lat = FRAME.to_wgs84([-300.0, 300.0], [-300.0, 300.0])
    bbox = (float(lon[0]), float(lat[0]), float(lon[1]), float(lat[1]))
    sws = world([house("in", 0, 0), house("far", 2000, 2000)], bbox_wgs84=bbox)
    tour = plan_tour(requests_for(["in", "far"]), sws, K, START)
    assert [s.request_ids for s in tour.stops] == [("r0",)]
    assert [(u.object_id, u.reason.split(":")[0]) for u in tour.uncovered] == [
        ("far", "outside_map")
    ]


def test_everything_uncoverable_gives_an_empty_tour_that_says_why() -> None:
    k = Contract(coverage=Coverage(min_object_px=5000.0))
    tour = plan_tour(requests_for(["a"]), world([house("a", 0, 0)]), k, START)
    assert tour.stops == () and tour.solver == "none" and len(tour.uncovered) == 1
    assert tour.end_pose() == START


def test_bad_input_is_a_clear_error() -> None:
    sws = world([house("osm:way/100", 0, 0)])
    with pytest.raises(PlanningError) as e:
        plan_tour(requests_for(["osm:way/101"]), sws, K, START)
    assert "osm:way/101" in e.value.what and "osm:way/100" in (e.value.fix or "")
    with pytest.raises(PlanningError, match="no requests"):
        plan_tour([], sws, K, START)
    dup = requests_for(["osm:way/100"]) * 2
    with pytest.raises(PlanningError, match="duplicate"):
        plan_tour(dup, sws, K, START)


def test_alt_bounds_inverted_is_a_config_error(tmp_path) -> None:
    with pytest.raises(ValueError, match="alt_min_m"):
        ObservationGeometry(alt_min_m=150.0, alt_max_m=120.0)
    p = tmp_path / "k.yaml"
    p.write_text("observation:\n  alt_min_m: 150\n  alt_max_m: 120\n")
    with pytest.raises(ConfigError, match="alt_min_m"):
        load_contract(p)
    p.write_text("observation:\n  alt_max: 120\n")
    with pytest.raises(ConfigError) as e:
        load_contract(p)
    assert "observation.alt_max" in (e.value.where or "")


def test_default_yaml_is_the_default_contract() -> None:
    from worlds_flow.paths import REPO_ROOT

    assert load_contract(REPO_ROOT / "configs" / "contract" / "default.yaml") == Contract()


def test_pass_and_stop_numbering_and_state_round_trip() -> None:
    objs = three_clusters()
    tour = plan_tour(
        requests_for([o.id for o in objs]),
        world(objs),
        K,
        START,
        pass_index=1,
        first_stop_index=7,
    )
    assert [s.index for s in tour.stops] == [7, 8, 9]
    assert [s.view.view_id for s in tour.stops] == ["p1s7", "p1s8", "p1s9"]
    assert all(s.pass_index == 1 and s.origin == "cover" for s in tour.stops)
    again = TourPlan.model_validate_json(tour.model_dump_json())
    assert again == tour and len(tour.model_dump_json()) < 4000
    assert math.isfinite(tour.solve_ms)
