"""The sensing/navigation contract κ (paper §III-A): observation geometry, allowed motion, the
coverage rule the tour planner applies, and the map-to-world transform. YAML-configurable
(`load_contract`, ``configs/contract/default.yaml``); every stage that needs one of these numbers
reads it here.

(Initial version written by the coordinator so sensing and planning share one definition; the tour
issue owns it from here.)
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from pydantic import BaseModel, ConfigDict, Field, ValidationError, model_validator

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

    def alt_for_width(self, width_m: float) -> float:
        """Height above ground whose footprint is ``width_m`` wide (not clamped to the bounds)."""
        return width_m / self.footprint_factor

    def resolvable_alt(self, size_m: float, min_px: float) -> float:
        """Highest altitude at which ``size_m`` still spans ``min_px`` delivered pixels.

        From size / effective_gsd(alt) >= min_px:
        alt <= size * image_px / (min_px * factor)."""
        return size_m * self.image_px / (min_px * self.footprint_factor)


class Motion(_Strict):
    """CityNav's discrete action space (turn applied before the move) and a speed for estimates."""

    forward_m: float = Field(5.0, gt=0)
    turn_deg: float = Field(30.0, gt=0)
    vertical_m: float = Field(2.0, gt=0)
    speed_m_s: float = Field(5.0, gt=0, description="cruise speed for flight-time estimates")
    climb_m_s: float = Field(2.0, gt=0)
    dwell_s: float = Field(2.0, ge=0, description="hover time per stop to capture a view")

    def leg_time_s(self, horizontal_m: float, vertical_m: float) -> float:
        """A multirotor climbs while it cruises: a leg takes the longer of the two motions."""
        return max(horizontal_m / self.speed_m_s, abs(vertical_m) / self.climb_m_s)


class Coverage(_Strict):
    """The tour planner's coverage rule (`worlds_flow.planning.views` states it in full)."""

    margin_m: float = Field(
        2.0, ge=0, description="object bbox must lie this far inside the footprint"
    )
    point_radius_m: float = Field(5.0, gt=0, description="a point object is a disc of this radius")
    line_halfwidth_m: float = Field(
        4.0, gt=0, description="a line object is a corridor this wide/2"
    )
    min_object_px: float = Field(
        16.0, gt=0, description="an object's smallest dimension must span this many delivered px"
    )
    tile_overlap_m: float = Field(5.0, ge=0, description="overlap between tiles of a large object")
    merge_steps: int = Field(64, ge=0, description="growth steps per seed for merged views")


class Contract(_Strict):
    observation: ObservationGeometry = ObservationGeometry()
    motion: Motion = Motion()
    coverage: Coverage = Coverage()
    # The action budget the policy plans under (CityNav: 200); None = unbounded (no trimming).
    action_budget: int | None = Field(None, ge=1)
    budget_margin: float = Field(
        0.1, ge=0, lt=1, description="share of the budget kept in reserve for estimate errors"
    )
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

    def action_allowance(self) -> int | None:
        """Actions the policy may plan for (budget less the reserve); None when unbounded."""
        if self.action_budget is None:
            return None
        return int(self.action_budget * (1.0 - self.budget_margin))

    @classmethod
    def from_mapping(cls, data: Any, *, where: str = "contract") -> Contract:
        """Validate a plain mapping (parsed YAML/JSON); errors name the offending key."""
        from worlds_flow.errors import ConfigError

        if data is None:
            data = {}
        if not isinstance(data, dict):
            raise ConfigError(
                f"the contract must be a mapping, got {type(data).__name__}",
                where=where,
                fix="write keys observation:, motion:, coverage: (configs/contract/default.yaml)",
            )
        try:
            return cls.model_validate(data)
        except ValidationError as e:
            from worlds_flow.yaml_io import validation_error

            raise validation_error(
                e, where=where,
                fix="see configs/contract/default.yaml for the keys, their meaning and defaults",
            ) from None


def load_contract(path: str | Path | None = None) -> Contract:
    """The contract from a YAML file (None: the defaults, which default.yaml spells out)."""
    from worlds_flow.yaml_io import load_model

    if path is None:
        return Contract()
    return load_model(path, Contract, section="contract", example="configs/contract/default.yaml")
