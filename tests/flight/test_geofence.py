"""Geofence rules and the flight settings/launcher errors (no SITL needed)."""

from __future__ import annotations

from pathlib import Path

import pytest
from worlds_flow.tools.mavlink.geofence import Geofence

from worlds_flow.errors import ConfigError, FlightError
from worlds_flow.records import Stop, View

FENCE = Geofence.from_extent((-100.0, -100.0, 100.0, 100.0), 10.0, 120.0)


def _stop(i: int, x: float, y: float, alt: float) -> Stop:
    return Stop(index=i, view=View(view_id=f"v{i}", x=x, y=y, alt=alt))


def test_inside_tour_passes_and_boundary_counts_as_inside() -> None:
    FENCE.check([_stop(0, 0, 0, 50), _stop(1, 100, -100, 10), _stop(2, -99, 99, 120)])


def test_outside_and_altitude_violations_are_all_named() -> None:
    with pytest.raises(FlightError) as e:
        FENCE.check([_stop(0, 0, 0, 50), _stop(1, 150, 0, 50), _stop(2, 0, 0, 130),
                     _stop(3, 0, 0, 5)])
    msg = str(e.value)
    assert "3 problem(s)" in msg
    assert "v1 at (150, 0) m is outside" in msg
    assert "v2 altitude 130 m" in msg and "v3 altitude 5 m" in msg
    assert "nothing was armed" in msg


def test_margin_shrinks_the_fence() -> None:
    fence = Geofence.from_extent((-100.0, -100.0, 100.0, 100.0), 10.0, 120.0, margin_m=10.0)
    assert fence.violations([View(view_id="a", x=95, y=0, alt=50)])
    assert not fence.violations([View(view_id="b", x=85, y=0, alt=50)])


def test_violating_tour_refused_before_connecting(demo_map) -> None:
    """The flight observer checks the pass before it arms or even connects."""
    from worlds_flow.tools.mavlink.observer import FlightObserver

    from worlds_flow.flight.config import FlightSettings
    from worlds_flow.planning.contract import Contract
    from worlds_flow.sim.scenegen.generate import generate_scene
    from worlds_flow.sws.osm import load_prior

    prior = load_prior(demo_map)
    obs = FlightObserver(FlightSettings(connect="tcp:127.0.0.1:9"), prior,
                         generate_scene(prior, 0), Contract().with_frame(prior.frame))
    with pytest.raises(FlightError, match="violates the geofence"):
        obs.prepare_tour([_stop(0, 0, 0, 50), _stop(1, 50_000, 0, 50)])
    assert obs.vehicle is None and obs.link is None  # nothing connected, nothing armed


def test_mavlink_observer_needs_a_url(demo_map) -> None:
    from worlds_flow.config import load_config
    from worlds_flow.runfolder import RunFolder
    from worlds_flow.services import build_context

    cfg = load_config("configs/missions/helsinki_yellow_suv.yaml",
                      ["perception.observer=mavlink"])
    with pytest.raises(ConfigError, match="no vehicle URL"):
        build_context(cfg, RunFolder("no-url"))


def test_missing_sitl_binary_is_a_clear_error(monkeypatch, tmp_path) -> None:
    from worlds_flow.flight import sitl

    monkeypatch.setenv("ARDUPILOT_SITL", str(tmp_path / "nope"))
    with pytest.raises(ConfigError, match="not an executable"):
        sitl.find_binary()
    monkeypatch.delenv("ARDUPILOT_SITL")
    monkeypatch.setattr(sitl, "default_binary", lambda: None)
    with pytest.raises(ConfigError, match="no ArduCopter SITL binary") as e:
        sitl.find_binary()
    assert "sim_vehicle" in str(e.value) or "waf" in str(e.value)


def test_cli_fly_bad_speedup_and_sim_home_exit_2(capsys) -> None:
    from worlds_flow.cli import main

    assert main(["fly", "configs/missions/helsinki_yellow_suv.yaml", "--speedup", "0"]) == 2
    assert "--speedup" in capsys.readouterr().err
    assert main(["sim", "ardupilot", "--home", "north pole"]) == 2
    assert "lat,lon" in capsys.readouterr().err


def _sigint_caught() -> bool:
    """Whether this process really catches SIGINT (the kernel's view, not Python's table)."""
    line = next(ln for ln in Path("/proc/self/status").read_text().splitlines()
                if ln.startswith("SigCgt"))
    return bool(int(line.split()[1], 16) & (1 << (2 - 1)))


def test_a_tour_solve_keeps_the_operators_sigint_handler() -> None:
    """CP-SAT used to reset SIGINT to SIG_DFL after every solve, so Ctrl-C during a flight killed
    the process instead of sending the vehicle home."""
    import signal

    import numpy as np

    from worlds_flow.planning.cover import solve_cover

    prev = signal.signal(signal.SIGINT, lambda *_: None)
    try:
        assert _sigint_caught()
        covers = [np.array([0, 1]), np.array([1, 2]), np.array([2])]
        res = solve_cover(covers, 3, np.array([50.0, 50.0, 50.0]))
        assert len(res.chosen) == 2
        assert _sigint_caught()
    finally:
        signal.signal(signal.SIGINT, prev)


def test_vehicle_fence_plan_is_our_fence_in_wgs84_with_the_flavours_parameters() -> None:
    """The fence sent to the vehicle: the same polygon (closing vertex dropped, back in the local
    frame within a centimetre), ceiling = alt_max + headroom, parameters per flavour."""
    import numpy as np
    from worlds_flow.tools.mavlink.fence import fence_plan

    from worlds_flow.flight.config import FlightSettings
    from worlds_flow.geo import LocalFrame

    frame = LocalFrame(60.1699, 24.9384)
    ardu = fence_plan(FENCE, frame, flavour="ardupilot", action="land", alt_headroom_m=5.0)
    assert len(ardu.vertices) == 4 and ardu.alt_max_m == 125.0
    lat, lon = np.array(ardu.vertices).T
    x, y = frame.to_local(lon, lat)
    assert sorted(zip(np.round(x, 2), np.round(y, 2), strict=True)) == \
        [(-100, -100), (-100, 100), (100, -100), (100, 100)]
    items = ardu.items()
    assert [(i.seq, i.command, i.params[0]) for i in items] == [(k, 5001, 4.0) for k in range(4)]
    params = {n: v for n, v, _ in ardu.params}
    assert params == {"FENCE_TYPE": 5.0, "FENCE_ALT_MAX": 125.0, "FENCE_ACTION": 2.0,
                      "FENCE_ENABLE": 1.0}
    assert [n for n, _, _ in ardu.params][-1] == "FENCE_ENABLE"  # switched on once complete
    px4 = fence_plan(FENCE, frame, flavour="px4", action="rtl", alt_headroom_m=0.0)
    assert {n: v for n, v, _ in px4.params} == {"GF_ACTION": 3.0, "GF_MAX_VER_DIST": 120.0}
    vf = FlightSettings().vehicle_fence
    assert vf.upload and vf.action == "rtl" and vf.alt_headroom_m == 5.0
    with pytest.raises(ValueError):
        FlightSettings(vehicle_fence={"action": "terminate"})  # type: ignore[arg-type]
