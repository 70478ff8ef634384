"""Extension stops (the Judge's extra observations) and mission export read back."""

from __future__ import annotations

import json

import pytest
from shapely.geometry import box
from tour_world import FRAME, house, obj, requests_for, world

from worlds_flow.errors import PlanningError
from worlds_flow.planning.contract import Contract
from worlds_flow.planning.export import (
    MAV_CMD_NAV_WAYPOINT,
    MAV_FRAME_GLOBAL_RELATIVE_ALT,
    parse_qgc_plan,
    parse_wpl,
    write_qgc_plan,
    write_wpl,
)
from worlds_flow.planning.tour import extension_stops, plan_tour
from worlds_flow.records import Pose

K = Contract()


def test_extension_orders_centroid_stops_from_the_last_pose() -> None:
    objs = [
        house(f"h{k}", 200.0 * k - 4, -4) for k in range(4)
    ]  # centroids at x = 0, 200, 400, 600
    sws = world(objs)
    reqs = requests_for(["h1", "h3"])
    last = Pose(x=700.0, y=0.0, z=10.0)
    ext = extension_stops(
        ["h0", "h3", "h1", "h3"], sws, K, last, pass_index=1, first_stop_index=5, requests=reqs
    )
    assert [s.view.x for s in ext.stops] == pytest.approx([600.0, 200.0, 0.0])  # duplicates once
    assert [s.index for s in ext.stops] == [5, 6, 7]
    assert all(s.origin == "extension" and s.pass_index == 1 for s in ext.stops)
    assert [s.request_ids for s in ext.stops] == [("r1",), ("r0",), ()]
    assert ext.length_m == pytest.approx(700.0) and ext.solver == "extension"
    assert ext.end_pose().x == pytest.approx(0.0)
    with pytest.raises(PlanningError, match="unknown object id"):
        extension_stops(["nope"], sws, K, last, pass_index=1, first_stop_index=0)
    with pytest.raises(PlanningError):
        extension_stops([], sws, K, last, pass_index=1, first_stop_index=0)


def test_extension_centroid_stop_of_a_large_object_is_capped() -> None:
    park = obj("park", box(0, 0, 500, 300), cls="park")
    ext = extension_stops(
        ["park"], world([park]), K, Pose(x=0, y=0, z=0), pass_index=1, first_stop_index=0
    )
    (s,) = ext.stops
    assert (s.view.x, s.view.y, s.view.alt) == pytest.approx((250.0, 150.0, 120.0))


def _tour():
    objs = [house("a", -4, -4), house("b", 396, 296), house("c", -404, 196)]
    sws = world(objs)
    return plan_tour(requests_for(["a", "b", "c"]), sws, K, Pose(x=0, y=0, z=0))


def test_qgc_plan_written_and_parsed_back(tmp_path) -> None:
    tour = _tour()
    home = Pose(x=0.0, y=0.0, z=0.0)
    path = write_qgc_plan(tmp_path / "t.plan", tour, FRAME, home, hold_s=2.0)
    doc = json.loads(path.read_text())
    assert doc["fileType"] == "Plan" and doc["version"] == 1 and doc["mission"]["version"] == 2
    assert {"geoFence", "rallyPoints", "groundStation"} <= set(doc)
    m = parse_qgc_plan(path)
    assert len(m.items) == len(tour.stops)
    _check_round_trip(m, tour, home, hold=2.0)
    assert m.home_lat == pytest.approx(FRAME.lat0, abs=1e-9)


def test_wpl_written_and_parsed_back(tmp_path) -> None:
    tour = _tour()
    home = Pose(x=10.0, y=-5.0, z=0.0)
    path = write_wpl(tmp_path / "t.txt", tour, FRAME, home, hold_s=2.0)
    lines = path.read_text().splitlines()
    assert lines[0] == "QGC WPL 110" and lines[1].split("\t")[:4] == ["0", "1", "0", "16"]
    assert all(len(ln.split("\t")) == 12 for ln in lines[1:])
    m = parse_wpl(path)
    _check_round_trip(m, tour, home, hold=2.0)
    hx, hy = FRAME.to_local(m.home_lon, m.home_lat)
    assert (float(hx), float(hy)) == pytest.approx((10.0, -5.0), abs=1e-3)


def test_export_with_takeoff_and_relative_altitudes(tmp_path) -> None:
    tour = _tour()
    m = parse_wpl(write_wpl(tmp_path / "t.txt", tour, FRAME, Pose(x=0, y=0, z=2.0), takeoff=True))
    assert m.items[0].command == 22 and m.items[0].alt == pytest.approx(tour.stops[0].view.alt - 2)
    assert [it.alt for it in m.items[1:]] == pytest.approx([s.view.alt - 2 for s in tour.stops])
    with pytest.raises(PlanningError, match="below home"):
        write_wpl(tmp_path / "x.txt", tour, FRAME, Pose(x=0, y=0, z=500.0))
    with pytest.raises(PlanningError, match="header"):
        parse_wpl("not a waypoint file\n1 2 3\n")
    with pytest.raises(PlanningError, match="Plan"):
        parse_qgc_plan({"fileType": "Mission"})


def _check_round_trip(m, tour, home: Pose, hold: float) -> None:
    lon, lat = FRAME.to_wgs84([s.view.x for s in tour.stops], [s.view.y for s in tour.stops])
    for it, s, la, lo in zip(m.items, tour.stops, lat, lon, strict=True):
        assert it.command == MAV_CMD_NAV_WAYPOINT and it.frame == MAV_FRAME_GLOBAL_RELATIVE_ALT
        assert abs(it.lat - la) < 1e-6 and abs(it.lon - lo) < 1e-6
        x, y = FRAME.to_local(it.lon, it.lat)
        assert (float(x), float(y)) == pytest.approx((s.view.x, s.view.y), abs=0.01)
        assert it.alt == pytest.approx(s.view.alt - home.z)
        assert it.params[0] == pytest.approx(hold)


def test_wpl_loads_in_pymavlink_waypoint_loader(tmp_path) -> None:
    """pymavlink's MAVWPLoader is what MAVProxy's `wp load` uses: it must accept the file."""
    from pymavlink import mavwp

    tour = _tour()
    path = write_wpl(tmp_path / "t.txt", tour, FRAME, Pose(x=0, y=0, z=0), hold_s=2.0)
    loader = mavwp.MAVWPLoader()
    assert loader.load(str(path)) == len(tour.stops) + 1  # home + one waypoint per stop
    lon, lat = FRAME.to_wgs84([s.view.x for s in tour.stops], [s.view.y for s in tour.stops])
    for k, s in enumerate(tour.stops, start=1):
        w = loader.wp(k)
        assert (w.seq, w.command, w.frame) == (
            k,
            MAV_CMD_NAV_WAYPOINT,
            MAV_FRAME_GLOBAL_RELATIVE_ALT,
        )
        # MISSION_ITEM carries float32 coordinates (~1e-5 deg at London's latitude).
        assert abs(w.x - lat[k - 1]) < 1e-5 and abs(w.y - lon[k - 1]) < 1e-5
        assert w.z == pytest.approx(s.view.alt, abs=1e-3) and w.param1 == pytest.approx(2.0)
