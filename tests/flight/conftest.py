"""Flight tests fly a real ArduCopter SITL on loopback: one SITL per test module (started by the
module's fixture in a temp dir, stopped by its PID), speedup 10-20, every wait bounded.
They skip with the reason when no SITL binary is found (CI has ../shared/sitl)."""

from __future__ import annotations

from collections.abc import Iterator

import pytest

from worlds_flow.errors import ConfigError


def sitl_or_skip(home: tuple[float, float, float, float], speedup: float = 10.0,
                 params: dict[str, float] | None = None):
    from worlds_flow.flight.sitl import Sitl

    try:
        return Sitl(home, speedup=speedup, params=params)
    except ConfigError as e:
        pytest.skip(f"no ArduCopter SITL: {e.what} (set ARDUPILOT_SITL or provide "
                    "../shared/sitl; CI has it)")


@pytest.fixture(scope="module")
def sitl_factory() -> Iterator:
    """Start SITLs for this module; every one is stopped by PID at module end."""
    started = []

    def start(home: tuple[float, float, float, float], speedup: float = 10.0,
              params: dict[str, float] | None = None):
        s = sitl_or_skip(home, speedup, params)
        started.append(s)
        return s.start()

    yield start
    for s in started:
        s.stop()


def fresh_battery(url: str) -> dict:
    """Armed/altitude as the vehicle reports them, and a battery swap when it is on the ground
    (MAV_CMD_BATTERY_RESET), as a person does between flights: SITL drains its simulated pack,
    and at speedup 20 every wall second of flow work between stops is 20 s of hovering."""
    from worlds_flow.tools.mavlink.commands import Commander
    from worlds_flow.tools.mavlink.link import MAV, Link

    link = Link(url, connect_timeout_s=15).open()
    try:
        link.until(lambda t: t.position is not None, 5.0, wall_s=5.0)
        state = {"armed": link.tel.armed, "alt": link.tel.rel_alt_m}
        if not link.tel.armed:
            Commander(link).long(MAV.MAV_CMD_BATTERY_RESET, 0xFFFF, 100)
            link.until(lambda t: t.battery_pct >= 99, 10.0, wall_s=5.0)
        return state
    finally:
        link.close()
