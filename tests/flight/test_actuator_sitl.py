"""The actuator against a real ArduCopter SITL: connect, EKF wait, GUIDED takeoff/goto, RTL until
disarmed; the mission protocol read back; a refused command reported with the vehicle's reason;
the .tlog readable by pymavlink's log reader."""

from __future__ import annotations

import pytest

from worlds_flow.errors import FlightError
from worlds_flow.flight.config import FlightSettings
from worlds_flow.geo import LocalFrame
from worlds_flow.planning.export import (
    MAV_CMD_NAV_WAYPOINT,
    MAV_FRAME_GLOBAL_RELATIVE_ALT,
    MissionItem,
)
from worlds_flow.records import View

HOME = (60.1699, 24.9384, 0.0, 0.0)
FRAME = LocalFrame(HOME[0], HOME[1])
SETTINGS = FlightSettings(leg_timeout_s=120, land_timeout_s=200)


@pytest.fixture(scope="module")
def vehicle(sitl_factory, tmp_path_factory):
    from worlds_flow.tools.mavlink.geofence import Geofence
    from worlds_flow.tools.mavlink.link import Link
    from worlds_flow.tools.mavlink.vehicle import Vehicle

    sitl = sitl_factory(HOME, 10.0)
    tlog = tmp_path_factory.mktemp("tlog") / "flight.tlog"
    link = Link(sitl.url, tlog=tlog).open()
    v = Vehicle(link, SETTINGS, FRAME, Geofence.from_extent((-400, -400, 400, 400), 10, 120))
    yield v
    try:
        v.finish()
    finally:
        link.close()


def test_ready_takeoff_goto_rtl_disarm(vehicle) -> None:
    from pymavlink import mavutil

    v = vehicle
    assert v.link.flavour == "ardupilot"
    v.wait_ready()
    v.takeoff(25.0)
    assert v.airborne()
    a = v.goto(View(view_id="t1", x=60.0, y=-40.0, alt=30.0), 0)
    assert a.horizontal_error_m <= SETTINGS.arrival_tolerance_m
    assert abs(a.vertical_error_m) <= SETTINGS.alt_tolerance_m
    assert a.leg_sim_s > 0
    assert v.finish() == "RTL and disarmed"
    assert not v.tel.armed and v.tel.rel_alt_m < 1.0
    # the telemetry log reads back with pymavlink's own log reader (mavlogdump.py's)
    log = mavutil.mavlink_connection(str(v.link.tlog_path))
    seen = set()
    while (m := log.recv_match()) is not None:
        seen.add(m.get_type())
    assert {"HEARTBEAT", "GLOBAL_POSITION_INT", "COMMAND_ACK"} <= seen


def test_mission_upload_reads_back_equal(vehicle) -> None:
    from worlds_flow.tools.mavlink.mission import same_items

    v = vehicle
    items = [MissionItem(k, MAV_CMD_NAV_WAYPOINT, MAV_FRAME_GLOBAL_RELATIVE_ALT,
                         (2.0, 0.0, 0.0, 0.0), HOME[0] + 1e-4 * k, HOME[1] - 2e-4 * k,
                         20.0 + k) for k in range(4)]
    n = v.mission.upload(items, (HOME[0], HOME[1], 0.0))
    assert n == len(items) + 1  # ArduPilot's home slot
    back = v.mission.download()
    assert same_items(back, items), (back, items)
    # a changed mission reads back changed (the comparison is not vacuous)
    items2 = items[:2]
    v.mission.upload(items2, (HOME[0], HOME[1], 0.0))
    assert same_items(v.mission.download(), items2)
    assert not same_items(v.mission.download(), items)


def test_refused_arm_names_command_and_vehicle_reason(vehicle) -> None:
    v = vehicle
    assert not v.tel.armed
    v.cmd.set_mode("LAND")  # ArduCopter does not arm in LAND ("Mode not armable")
    with pytest.raises(FlightError) as e:
        v.cmd.arm()
    msg = str(e.value)
    assert "MAV_CMD_COMPONENT_ARM_DISARM refused" in msg
    assert "vehicle said:" in msg and "armable" in msg.lower()
    assert not v.tel.armed
    v.cmd.set_mode("GUIDED")


def test_a_late_second_connection_measures_time_from_its_own_start(vehicle) -> None:
    """A vehicle booted minutes ago: a new link must not count the whole uptime against its
    first bounded wait (it did: the clock started at 0, so every wait 'timed out' at once)."""
    import time

    from worlds_flow.tools.mavlink.link import Link

    url = f"tcp:127.0.0.1:{int(vehicle.link.url.rsplit(':', 1)[1]) + 2}"  # SITL's SERIAL1
    late = Link(url, connect_timeout_s=20).open()
    try:
        assert late.sim_time_s() > 60.0  # the vehicle has been up for minutes of its time
        t0 = time.monotonic()
        assert not late.until(lambda _t: False, 3.0)  # a 3 s (vehicle time) wait really waits
        assert time.monotonic() - t0 > 0.1
        assert late.until(lambda t: t.gps_fix >= 3, 30.0)
    finally:
        late.close()


def test_worlds_sim_ardupilot_serves_a_vehicle_then_stops_on_sigint() -> None:
    import os
    import re
    import signal
    import subprocess
    import sys

    from worlds_flow.tools.mavlink.link import Link

    from tests.flight.conftest import sitl_or_skip

    sitl_or_skip(HOME)  # skips with the reason when there is no binary
    p = subprocess.Popen([sys.executable, "-m", "worlds_flow", "sim", "ardupilot", "--home",
                          "60.1699,24.9384", "--speedup", "10"], stdout=subprocess.PIPE,
                         stderr=subprocess.PIPE, text=True)
    try:
        assert p.stdout is not None
        first = p.stdout.readline()
        m = re.search(r"pid (\d+): (tcp:\S+)", first)
        assert m, first
        pid, url = int(m.group(1)), m.group(2)
        link = Link(url, connect_timeout_s=20).open()
        try:
            assert link.flavour == "ardupilot"
        finally:
            link.close()
        p.send_signal(signal.SIGINT)
        rc = p.wait(timeout=30)
    finally:
        if p.poll() is None:
            p.kill()
    assert rc == 0
    assert "SITL stopped" in p.stdout.read()
    with pytest.raises(ProcessLookupError):
        os.kill(pid, 0)  # the simulator went with it
