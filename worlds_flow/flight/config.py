"""Flight settings: the ``perception.mavlink:`` section of a mission YAML (used when
``perception.observer: mavlink``) and the SITL the `worlds fly` command starts when no vehicle URL
is given. Every wait the actuator makes is bounded by one of these numbers."""

from __future__ import annotations

from typing import Literal

from pydantic import BaseModel, ConfigDict, Field

SITL_ENV = "ARDUPILOT_SITL"


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


class SitlSettings(_Strict):
    """The ArduCopter SITL `worlds fly` starts on loopback when no ``--connect`` is given."""

    ardupilot_binary: str | None = Field(
        None, description=f"arducopter SITL binary (else ${SITL_ENV}, else ../shared/sitl)"
    )
    speedup: float = Field(10.0, gt=0, le=100)
    home_alt_amsl_m: float = Field(0.0, description="ground height of home above mean sea level")


class VehicleFenceSettings(_Strict):
    """The geofence loaded into the autopilot before arming (tools/mavlink/fence.py), so the
    vehicle keeps it if our process dies: the map's AOI polygon + the contract's ceiling."""

    upload: bool = Field(
        True, description="upload, read back and enable the fence on the vehicle before arming "
        "(ArduPilot flown in tests; PX4 written, untested)"
    )
    action: Literal["rtl", "land", "brake"] = Field(
        "rtl", description="what the vehicle does on a breach (FENCE_ACTION / GF_ACTION)"
    )
    alt_headroom_m: float = Field(
        5.0, ge=0, description="ceiling = contract alt_max_m + this (controller overshoot)"
    )


class FlightSettings(_Strict):
    """How the vehicle flies the tour, and the safety limits that stop it."""

    connect: str | None = Field(
        None, description="vehicle URL: tcp:HOST:PORT, udp:HOST:PORT, udpin:..., /dev/ttyUSB0,57600"
    )
    post_landing: bool = Field(
        False, description="fly the whole pass, land, then run perception (the paper's case study)"
    )
    finish: Literal["rtl", "land"] = "rtl"
    arrival_tolerance_m: float = Field(2.0, gt=0, description="horizontal arrival radius")
    alt_tolerance_m: float = Field(1.5, gt=0)
    leg_timeout_s: float = Field(240.0, gt=0, description="per-leg bound (simulated seconds)")
    ekf_timeout_s: float = Field(120.0, gt=0, description="EKF/GPS ready bound (simulated s)")
    link_timeout_s: float = Field(3.0, gt=0, description="no heartbeat this long (wall s) = lost")
    link_return_timeout_s: float = Field(60.0, gt=0, description="wait (wall s) for a lost link")
    land_timeout_s: float = Field(300.0, gt=0, description="RTL/LAND until disarmed (simulated s)")
    command_timeout_s: float = Field(1.5, gt=0, description="ACK wait per try (wall s)")
    command_retries: int = Field(3, ge=0, le=10)
    battery_floor_pct: float = Field(25.0, ge=0, le=100, description="RTL below this charge")
    fence_margin_m: float = Field(0.0, ge=0, description="stops must lie this far inside the AOI")
    vehicle_fence: VehicleFenceSettings = VehicleFenceSettings()
    sitl: SitlSettings = SitlSettings()
