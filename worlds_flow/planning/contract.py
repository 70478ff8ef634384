"""The sensing/navigation contract κ (paper §III-A): observation geometry, allowed motion, and the
map-to-world transform. YAML-configurable; every stage that needs one of these numbers reads it here.

(Initial version written by the coordinator so sensing and planning share one definition; the tour
issue owns it from here.)
"""

from __future__ import annotations

from pydantic import BaseModel, ConfigDict, Field, model_validator

from worlds_flow.geo import LocalFrame


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


class ObservationGeometry(_Strict):
    """North-up orthographic views; square footprint of width 2 × height above ground (90° FOV)."""

    gsd_m: float = Field(0.1, gt=0, description="source raster ground sampling distance (m/px)")
    max_render_px: int = Field(2048, gt=0, description="crop cap before resampling")
    image_px: int = Field(2016, gt=0, description="delivered image side (px)")
    footprint_factor: float = Field(2.0, gt=0, description="footprint width / height above ground")
    alt_min_m: float = Field(10.0, gt=0)
    alt_max_m: float = Field(120.0, gt=0)

    @model_validator(mode="after")
    def _bounds(self) -> ObservationGeometry:
        if self.alt_min_m > self.alt_max_m:
            raise ValueError(f"alt_min_m ({self.alt_min_m}) > alt_max_m ({self.alt_max_m})")
        return self

    def footprint_width(self, alt_m: float) -> float:
        return self.footprint_factor * alt_m

    def render_px(self, alt_m: float) -> int:
        """Pixels rendered across the footprint at the source GSD, before the cap."""
        return min(self.max_render_px, max(1, round(self.footprint_width(alt_m) / self.gsd_m)))

    def effective_gsd(self, alt_m: float) -> float:
        """Metres per delivered pixel after the cap and the resample to image_px."""
        return self.footprint_width(alt_m) / self.image_px


class Motion(_Strict):
    """CityNav's discrete action space (turn applied before the move) and a speed for estimates."""

    forward_m: float = Field(5.0, gt=0)
    turn_deg: float = Field(30.0, gt=0)
    vertical_m: float = Field(2.0, gt=0)
    speed_m_s: float = Field(5.0, gt=0, description="cruise speed for flight-time estimates")
    climb_m_s: float = Field(2.0, gt=0)


class Contract(_Strict):
    observation: ObservationGeometry = ObservationGeometry()
    motion: Motion = Motion()
    # Map-to-world transform: origin of the local ENU frame (normally taken from the prior's frame).
    origin_lat: float | None = None
    origin_lon: float | None = None

    def with_frame(self, frame: LocalFrame) -> Contract:
        return self.model_copy(update={"origin_lat": frame.lat0, "origin_lon": frame.lon0})

    def frame(self) -> LocalFrame:
        if self.origin_lat is None or self.origin_lon is None:
            from worlds_flow.errors import ConfigError

            raise ConfigError(
                "the contract has no map-to-world transform",
                where="contract.origin_lat/origin_lon",
                fix="build it with Contract.with_frame(prior.frame) or set both fields",
            )
        return LocalFrame(self.origin_lat, self.origin_lon)
