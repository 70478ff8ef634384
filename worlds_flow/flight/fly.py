"""`worlds fly`: a mission flown over MAVLink. The same run (run folder, result.json, scoring)
as `worlds run`, with ``perception.observer: mavlink``; without a vehicle URL it starts the
configured ArduCopter SITL on loopback with home at the mission's start, and stops it by PID on
every exit path. An existing interrupted run id resumes (on the vehicle now reachable)."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

from worlds_flow.config import MissionConfig, config_from_dict, load_config
from worlds_flow.flight.sitl import Sitl


def mission_home(cfg: MissionConfig, alt_amsl: float = 0.0) -> tuple[float, float, float, float]:
    """SITL home (lat, lon, alt AMSL, yaw) at the mission's start position."""
    s = cfg.mission.start
    if s.lat is not None and s.lon is not None:
        return (s.lat, s.lon, alt_amsl, s.yaw_deg % 360.0)
    from worlds_flow.services import prior_of

    lon, lat = prior_of(cfg).frame.to_wgs84(s.x, s.y)
    return (float(lat), float(lon), alt_amsl, s.yaw_deg % 360.0)


def flight_config(cfg: MissionConfig | str | Path, *, connect: str | None = None,
                  post_landing: bool | None = None,
                  overrides: list[str] | None = None) -> MissionConfig:
    """The mission's config with the MAVLink observer switched on (and the URL, when given)."""
    sets = list(overrides or []) + ["perception.observer=mavlink"]
    if connect:
        sets.append(f"perception.mavlink.connect={connect}")
    if post_landing is not None:
        sets.append(f"perception.mavlink.post_landing={str(post_landing).lower()}")
    if isinstance(cfg, MissionConfig):
        return config_from_dict(cfg.model_dump(mode="json"), source="<config>", overrides=sets)
    return load_config(cfg, sets)


def fly(cfg: MissionConfig | str | Path, *, connect: str | None = None,
        post_landing: bool | None = None, run_id: str | None = None,
        overrides: list[str] | None = None, progress: Any = None,
        speedup: float | None = None) -> tuple[Any, dict[str, Any]]:
    """Fly one mission; returns (RunResult, the flight summary from flight.json)."""
    from worlds_flow.runner import run_mission

    cfg = flight_config(cfg, connect=connect, post_landing=post_landing, overrides=overrides)
    m = cfg.perception.mavlink
    if m.connect:
        result = run_mission(cfg, run_id, progress=progress)
        return result, _summary(result)
    sitl = Sitl(mission_home(cfg, m.sitl.home_alt_amsl_m), speedup=speedup or m.sitl.speedup,
                binary=m.sitl.ardupilot_binary)
    with sitl:
        if progress is not None:
            progress(f"sitl     ArduCopter SITL pid {sitl.pid} on {sitl.url} "
                     f"(speedup {sitl.speedup:g}, home {sitl.home[0]:.6f},{sitl.home[1]:.6f})")
        cfg = flight_config(cfg, connect=sitl.url)
        result = run_mission(cfg, run_id, progress=progress)
    return result, _summary(result)


def _summary(result: Any) -> dict[str, Any]:
    p = Path(result.run_dir) / "flight.json"
    try:
        return json.loads(p.read_text())
    except (OSError, json.JSONDecodeError):
        return {}
