"""The geofence loaded into the autopilot itself (tools/mavlink/fence.py) against a real
ArduCopter SITL: the fence read back equals what was sent (vertices within 1e-7 degrees, the
FENCE_* parameters), a changed fence reads back changed, the vehicle refuses a position target
outside it and breach-reacts on its own (RTL, "fence breached") when pushed out, and a fence the
vehicle refuses is a clear error with nothing armed. One SITL for the module, speedup 10."""

from __future__ import annotations

import time

import pytest
from shapely.geometry import Polygon

from worlds_flow.errors import FlightError
from worlds_flow.flight.config import FlightSettings
from worlds_flow.geo import LocalFrame

HOME = (60.1699, 24.9384, 0.0, 0.0)
FRAME = LocalFrame(HOME[0], HOME[1])
SETTINGS = FlightSettings(leg_timeout_s=120, land_timeout_s=200)
RTL = 6


@pytest.fixture(scope="module")
def vehicle(sitl_factory):
    from worlds_flow.tools.mavlink.geofence import Geofence
    from worlds_flow.tools.mavlink.link import Link
    from worlds_flow.tools.mavlink.vehicle import Vehicle

    sitl = sitl_factory(HOME, 10.0)
    link = Link(sitl.url).open()
    v = Vehicle(link, SETTINGS, FRAME, Geofence.from_extent((-60, -60, 60, 60), 10, 40))
    v.wait_ready()
    yield v
    try:
        v.finish()
    finally:
        link.close()


def _plan(fence):  # type: ignore[no-untyped-def]
    from worlds_flow.tools.mavlink.fence import fence_plan

    return fence_plan(fence, FRAME, flavour="ardupilot", action="rtl", alt_headroom_m=5.0)


def test_refused_fence_is_a_clear_error_and_nothing_is_armed(vehicle) -> None:
    from worlds_flow.tools.mavlink.fence import VehicleFencePlan, load_fence
    from worlds_flow.tools.mavlink.link import MAV

    # a two-vertex polygon: ArduPilot validates the fence on upload and refuses it
    bad = VehicleFencePlan(((60.1695, 24.9380), (60.1703, 24.9388)), 45.0,
                           (("FENCE_ENABLE", 1.0, MAV.MAV_PARAM_TYPE_INT8),))
    with pytest.raises(FlightError) as ei:
        load_fence(vehicle.link, bad)
    e = ei.value
    assert e.exit_code == 2
    assert "refused the geofence" in e.what and "MAV_MISSION_ERROR" in e.what
    assert "Invalid vertex count" in e.what  # the vehicle's own reason (STATUSTEXT)
    assert "nothing was armed" in (e.fix or "") and "vehicle_fence.upload" in (e.fix or "")
    assert not vehicle.tel.armed


def test_fence_reads_back_equal_and_a_changed_one_differs(vehicle) -> None:
    from worlds_flow.tools.mavlink.fence import fence_differences, load_fence
    from worlds_flow.tools.mavlink.geofence import Geofence
    from worlds_flow.tools.mavlink.mission import FENCE_TYPE, MissionClient
    from worlds_flow.tools.mavlink.params import ParamClient

    link = vehicle.link
    pent = Geofence(Polygon([(-70, -50), (60, -65), (75, 20), (0, 80), (-65, 30)]), 10, 50)
    plan = _plan(pent)
    got = load_fence(link, plan)
    assert got["vertices"] == 5 and got["alt_max_m"] == 55.0
    # read back independently of load_fence's own comparison
    back = MissionClient(link, mission_type=FENCE_TYPE).download()
    assert len(back) == 5
    for item, (lat, lon) in zip(back, plan.vertices, strict=True):
        assert item.command == 5001 and int(item.params[0]) == 5
        assert abs(item.lat - lat) <= 1e-7 and abs(item.lon - lon) <= 1e-7
    params = ParamClient(link)
    assert params.get("FENCE_TYPE") == 5  # max altitude (1) + polygon (4)
    assert params.get("FENCE_ALT_MAX") == pytest.approx(55.0)
    assert params.get("FENCE_ACTION") == 1  # RTL, else land
    assert params.get("FENCE_ENABLE") == 1
    # the comparison is not vacuous: the module's box fence replaces the pentagon
    box_plan = _plan(vehicle.fence)
    load_fence(link, box_plan)
    now = MissionClient(link, mission_type=FENCE_TYPE).download()
    assert not fence_differences(box_plan, now)
    assert fence_differences(plan, now)


def test_the_vehicle_itself_keeps_the_fence(vehicle) -> None:
    """What holds if our process dies: a GUIDED target outside is refused by the vehicle, and a
    vehicle pushed out (a velocity command our side would never send) breaches and returns."""
    from worlds_flow.tools.mavlink.fence import load_fence
    from worlds_flow.tools.mavlink.link import MAV

    v, link = vehicle, vehicle.link
    load_fence(link, _plan(v.fence))  # the 120 m box around home, ceiling 45 m
    v.takeoff(20.0)
    lon, lat = (float(a) for a in FRAME.to_wgs84(150.0, 0.0))  # 90 m outside the east edge
    t0 = time.monotonic()
    sim0 = link.sim_time_s()
    # our side's check is bypassed on purpose: the raw target goes straight to the vehicle
    link.until(lambda _t: link.sim_time_s() - sim0 >= 20.0, 25.0, wall_s=15.0,
               every=lambda: v._target(lat, lon, 20.0), every_s=0.5)
    x, y, _ = v.local_pose()
    assert abs(x) < 5 and abs(y) < 5, "the vehicle flew toward a target outside its fence"
    assert v.tel.custom_mode == 4  # still GUIDED, holding

    def push(_t=None) -> None:  # 8 m/s east, velocity only (type_mask ignores position)
        link.send("set_position_target_local_ned_send", 0, link.target_system,
                  link.target_component, MAV.MAV_FRAME_LOCAL_NED, 0x0DC7, 0, 0, 0,
                  0.0, 8.0, 0.0, 0, 0, 0, 0, 0)

    assert link.until(lambda t: t.custom_mode == RTL, 120.0, wall_s=30.0, every=push,
                      every_s=0.25), f"no breach reaction (mode {v.tel.custom_mode})"
    texts = link.statustexts_since(t0)
    assert any("fence breached" in s.lower() for s in texts), texts
    x, _, _ = v.local_pose()
    assert x > 50  # it really went to the edge before reacting
    assert link.until(lambda t: not t.armed, 300.0, wall_s=60.0), "RTL did not land"
