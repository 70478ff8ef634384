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
