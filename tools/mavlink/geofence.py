"""The geofence a tour must respect: the map's area of interest (the AOI polygon in the local
frame) and the contract's altitude band. Checked on the whole tour before upload/arming and on
every target before it is sent, so a violating tour never leaves the ground."""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass

import shapely
from shapely.geometry import Polygon, box

from worlds_flow.errors import FlightError
from worlds_flow.records import Stop, View


@dataclass(frozen=True)
class Geofence:
    """Inclusion polygon (local ENU metres) and altitude band (metres above home)."""

    polygon: Polygon
    alt_min_m: float
    alt_max_m: float
    margin_m: float = 0.0

    @classmethod
    def from_extent(cls, extent: tuple[float, float, float, float], alt_min_m: float,
                    alt_max_m: float, margin_m: float = 0.0) -> Geofence:
        return cls(box(*extent), alt_min_m, alt_max_m, margin_m)

    def violations(self, views: Iterable[View]) -> list[str]:
        """One line per violating view (vectorised containment over all views)."""
        vs = list(views)
        if not vs:
            return []
        inner = self.polygon.buffer(-self.margin_m) if self.margin_m else self.polygon
        inside = shapely.intersects_xy(inner, [v.x for v in vs], [v.y for v in vs])
        out = []
        for v, ok in zip(vs, inside, strict=True):
            if not ok:
                out.append(f"{v.view_id} at ({v.x:.0f}, {v.y:.0f}) m is outside the area "
                           f"of interest")
            if not self.alt_min_m <= v.alt <= self.alt_max_m:
                out.append(f"{v.view_id} altitude {v.alt:g} m is outside "
                           f"[{self.alt_min_m:g}, {self.alt_max_m:g}] m")
        return out

    def check(self, stops: Iterable[Stop], *, what: str = "tour") -> None:
        bad = self.violations(s.view for s in stops)
        if bad:
            raise FlightError(
                f"the {what} violates the geofence ({len(bad)} problem(s)): " + "; ".join(bad[:5]),
                where="geofence (map area of interest, contract.observation.alt_min_m/alt_max_m)",
                fix="plan views inside the map and the contract's altitude band; nothing was "
                "armed or flown")

    def check_view(self, view: View) -> None:
        bad = self.violations([view])
        if bad:
            raise FlightError(f"target refused by the geofence: {bad[0]}", where="geofence",
                              fix="the vehicle holds where it is; replan inside the fence")
