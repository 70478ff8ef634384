"""A real ground station loads our export: MAVProxy (PyPI `mavproxy`, GPLv3, run as a separate
program; never imported) `wp load`s the QGC WPL 110 file `export.write_wpl` wrote for a planned
demo tour into SITL; our own download of the vehicle's mission then equals the tour's items."""

from __future__ import annotations

import shutil
import subprocess
import sys
import time
from pathlib import Path

import pytest

from worlds_flow.config import load_config

MISSION = "configs/missions/helsinki_station_parking.yaml"


def _mavproxy() -> str:
    exe = shutil.which("mavproxy.py") or str(Path(sys.executable).parent / "mavproxy.py")
    if not Path(exe).is_file():
        pytest.skip("MAVProxy is not installed (`make test` installs it; pip install mavproxy)")
    return exe


def test_mavproxy_wp_load_of_our_wpl_matches_the_tour(sitl_factory, tmp_path) -> None:
    from worlds_flow.tools.mavlink.link import Link
    from worlds_flow.tools.mavlink.mission import MissionClient, same_items

    from worlds_flow.flight.fly import mission_home
    from worlds_flow.planning.export import mission_items, write_wpl
    from worlds_flow.planning.tour import TourPlan
    from worlds_flow.records import Pose
    from worlds_flow.runner import run_mission
    from worlds_flow.runs import inspect_run
    from worlds_flow.services import prior_of

    exe = _mavproxy()
    cfg = load_config(MISSION)
    r = run_mission(cfg, "planned")
    tour = TourPlan.model_validate(inspect_run(r.run_id)["tours"][0])
    assert tour.stops
    frame = prior_of(cfg).frame
    home = Pose(x=tour.start.x, y=tour.start.y, z=0.0)  # a ground launch under the start pose
    hold = cfg.contract.motion.dwell_s
    wpl = write_wpl(tmp_path / "tour.waypoints", tour, frame, home, hold_s=hold, takeoff=True)
    expected = list(mission_items(tour, frame, home, hold_s=hold, takeoff=True).items)

    sitl = sitl_factory(mission_home(cfg), 10.0)
    gcs = subprocess.Popen(
        [exe, "--master", sitl.url, "--default-modules=wp,mode", "--state-basedir",
         str(tmp_path / "mavproxy")], stdin=subprocess.PIPE, stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT, text=True, cwd=tmp_path)
    try:
        time.sleep(3.0)  # MAVProxy sees the vehicle, the vehicle's mission store comes up
        out = ""
        deadline = time.monotonic() + 60
        link = None
        try:
            # our own client on SITL's second serial port (MAVProxy holds the first)
            link = Link(f"tcp:127.0.0.1:{sitl.port + 2}", connect_timeout_s=20).open()
            link.until(lambda t: t.gps_fix >= 3, 60.0, wall_s=30.0)
            assert gcs.stdin is not None
            gcs.stdin.write(f"wp load {wpl}\n")
            gcs.stdin.flush()
            got: list = []
            while time.monotonic() < deadline:
                got = MissionClient(link).download()
                if len(got) == len(expected):
                    break
                time.sleep(1.0)
            gcs.stdin.write("wp list\n")
            gcs.stdin.flush()
            time.sleep(1.0)
        finally:
            if link is not None:
                link.close()
        assert same_items(got, expected), (got, expected)
    finally:
        if gcs.stdin is not None:
            gcs.stdin.write("exit\n")
            gcs.stdin.flush()
        try:
            out = gcs.communicate(timeout=10)[0]
        except subprocess.TimeoutExpired:
            gcs.terminate()  # by its own PID
            out = gcs.communicate(timeout=10)[0]
    assert f"Loaded {len(expected) + 1} waypoints" in out, out[-2000:]
    assert "TYPE_MISSION: ACCEPTED" in out, out[-2000:]
