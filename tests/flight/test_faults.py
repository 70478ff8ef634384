"""Faults between the actuator and a real SITL, through a loopback relay that drops or withholds
whole MAVLink frames: 10 % loss each way still completes a tour (and the mission protocol), and a
link cut longer than the timeout takes the link-loss path (RTL when the link returns, reported)."""

from __future__ import annotations

import threading

import pytest

from tests.flight.conftest import fresh_battery
from worlds_flow.flight.config import FlightSettings
from worlds_flow.flight.relay import Relay
from worlds_flow.geo import LocalFrame
from worlds_flow.planning.export import (
    MAV_CMD_NAV_WAYPOINT,
    MAV_FRAME_GLOBAL_RELATIVE_ALT,
    MissionItem,
)
from worlds_flow.records import View

HOME = (60.1712, 24.9412, 0.0, 0.0)
FRAME = LocalFrame(HOME[0], HOME[1])
SETTINGS = FlightSettings(leg_timeout_s=150, land_timeout_s=240, link_timeout_s=2.0)


@pytest.fixture(scope="module")
def sitl(sitl_factory):
    return sitl_factory(HOME, 20.0, {"BATT_CAPACITY": 10000})


@pytest.fixture(autouse=True)
def _fresh_battery(sitl) -> None:
    assert not fresh_battery(sitl.url)["armed"]


def _vehicle(url: str):
    from worlds_flow.tools.mavlink.geofence import Geofence
    from worlds_flow.tools.mavlink.link import Link
    from worlds_flow.tools.mavlink.vehicle import Vehicle

    link = Link(url, link_timeout_s=SETTINGS.link_timeout_s, connect_timeout_s=20).open()
    return Vehicle(link, SETTINGS, FRAME, Geofence.from_extent((-500, -500, 500, 500), 10, 120))


def test_ten_percent_loss_tour_and_mission_still_complete(sitl) -> None:
    from worlds_flow.tools.mavlink.fence import fence_plan, load_fence
    from worlds_flow.tools.mavlink.mission import same_items

    with Relay(sitl.port, loss=0.10, seed=3) as relay:
        v = _vehicle(relay.url)
        try:
            v.wait_ready()
            # the vehicle's fence goes on over the same lossy link, read back equal
            plan = fence_plan(v.fence, FRAME, flavour="ardupilot", action="rtl",
                              alt_headroom_m=5.0)
            assert load_fence(v.link, plan)["params"]["FENCE_ENABLE"] == 1
            v.takeoff(20.0)
            errs = [v.goto(View(view_id=f"s{i}", x=x, y=y, alt=alt), i).horizontal_error_m
                    for i, (x, y, alt) in enumerate([(60, 0, 20), (60, 60, 30), (0, 60, 25)])]
            items = [MissionItem(k, MAV_CMD_NAV_WAYPOINT, MAV_FRAME_GLOBAL_RELATIVE_ALT,
                                 (1.0, 0, 0, 0), HOME[0] + 2e-4 * k, HOME[1], 20.0)
                     for k in range(6)]
            v.mission.upload(items, (HOME[0], HOME[1], 0.0))
            assert same_items(v.mission.download(), items)
            assert v.finish() == "RTL and disarmed"
        finally:
            v.link.close()
    assert max(errs) <= SETTINGS.arrival_tolerance_m
    assert relay.dropped > 50 and 0.05 < relay.dropped / (relay.dropped + relay.forwarded) < 0.15
    assert not v.tel.armed


def test_link_cut_longer_than_timeout_takes_the_link_loss_path(sitl) -> None:
    from worlds_flow.tools.mavlink.vehicle import LinkLost

    with Relay(sitl.port) as relay:
        v = _vehicle(relay.url)
        try:
            v.wait_ready()
            v.takeoff(20.0)
            # cut the link for 6 s (> link_timeout 2 s) shortly after the leg starts
            timer = threading.Timer(0.5, relay.cut, args=(6.0,))
            timer.start()
            with pytest.raises(LinkLost) as e:
                v.goto(View(view_id="far", x=-300, y=300, alt=40), 0)
            timer.join()
        finally:
            v.link.close()
    msg = str(e.value)
    assert "link lost for" in msg and "RTL commanded when it returned" in msg
    kinds = [ev["event"] for ev in v.events]
    assert kinds[-3:] == ["link_lost", "link_back", "link_loss_landed"]
    back = next(ev for ev in v.events if ev["event"] == "link_back")
    assert back["action"] == "RTL" and back["outage_s"] >= SETTINGS.link_timeout_s
    assert v.link.outages and v.link.outages[0]["seconds"] >= SETTINGS.link_timeout_s
    assert not v.tel.armed and v.tel.rel_alt_m < 1.0  # came home and disarmed


def test_worlds_fly_link_loss_is_reported_then_resume_finishes(sitl) -> None:
    """End to end: the link drops once the first leg starts (8 s > the 3 s default timeout);
    `worlds fly` brings the vehicle home when the link returns, exits 2 naming the outage and
    keeps the run resumable; `worlds resume --connect` flies the rest on a direct link."""
    import json
    import os
    import subprocess
    import sys
    from pathlib import Path

    mission = "configs/missions/helsinki_station_parking.yaml"
    worlds = [sys.executable, "-m", "worlds_flow"]
    with Relay(sitl.port, cut_on=(86, 8.0)) as relay:  # 86: SET_POSITION_TARGET_GLOBAL_INT
        p = subprocess.run([*worlds, "fly", mission, "--connect", relay.url, "--run-id", "cut",
                            "-q"], capture_output=True, text=True, timeout=300)
    assert p.returncode == 2, p.stderr[-2000:]
    assert "link lost for" in p.stderr and "RTL commanded when it returned" in p.stderr
    run = Path(os.environ["WORLDS_RUNS"]) / "cut"
    flight = json.loads((run / "flight.json").read_text())
    assert flight["link_outages"] and flight["link_outages"][0]["seconds"] >= 3.0
    assert [e["event"] for e in flight["events"]][-3:] == ["link_lost", "link_back",
                                                           "link_loss_landed"]
    assert flight["end"] == "already disarmed"  # landed by the link-loss path itself
    assert not (run / "result.json").exists()
    q = subprocess.run([*worlds, "resume", "cut", "--connect", sitl.url, "--json"],
                       capture_output=True, text=True, timeout=300)
    assert q.returncode == 0, q.stderr[-2000:]
    r = json.loads(q.stdout)
    assert r["resumed"] and r["status"] == "committed" and r["scoring"]["commit_success"]
    trace = [json.loads(ln) for ln in (run / "trace.jsonl").read_text().splitlines() if ln]
    resumed = next(e for e in trace if e["node"] == "flight_resume")
    assert resumed["vehicle"]["armed"] is False  # it had landed: the resume takes off again
    nodes = [e["node"] for e in trace]
    legs = [e["stop"] for e in trace if e["node"] == "flight"]
    assert legs == list(range(r["stops"]))  # the cut leg never arrived: stop 0 flown on resume
    assert nodes.index("flight_resume") < nodes.index("flight")
