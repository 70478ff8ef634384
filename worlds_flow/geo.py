"""The one metric frame: local East-North-Up metres around an origin (pyproj topocentric).

Everything inside the engine (SWS footprints, views, tours, renders) lives in this frame; WGS84
appears only at the edges (OSM input, GeoJSON export, QGC/MAVLink output). The frame is part of
the sensing/navigation contract: it is the map-to-world transform.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from pyproj import Transformer
from shapely.geometry.base import BaseGeometry
from shapely.ops import nearest_points

BEARINGS = ("N", "NE", "E", "SE", "S", "SW", "W", "NW")


@dataclass(frozen=True)
class LocalFrame:
    """ENU metres around (lat0, lon0, h0) on the WGS84 ellipsoid."""

    lat0: float
    lon0: float
    h0: float = 0.0
    _fwd: Any = field(init=False, repr=False, compare=False)
    _inv: Any = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        pipeline = (
            "+proj=pipeline +step +proj=unitconvert +xy_in=deg +xy_out=rad "
            "+step +proj=cart +ellps=WGS84 "
            f"+step +proj=topocentric +ellps=WGS84 +lat_0={self.lat0!r} +lon_0={self.lon0!r} "
            f"+h_0={self.h0!r}"
        )
        # Input order is (lon, lat, h) in degrees / metres; output (east, north, up) metres.
        fwd = Transformer.from_pipeline(pipeline)
        object.__setattr__(self, "_fwd", fwd)
        object.__setattr__(self, "_inv", fwd)

    @classmethod
    def around_bbox(cls, west: float, south: float, east: float, north: float) -> LocalFrame:
        return cls(lat0=(south + north) / 2.0, lon0=(west + east) / 2.0)

    def to_local(self, lon: Any, lat: Any, h: Any = 0.0) -> tuple[np.ndarray, np.ndarray]:
        """WGS84 degrees -> ENU metres (x east, y north). Vectorised over numpy arrays."""
        lon = np.asarray(lon, dtype=float)
        lat = np.asarray(lat, dtype=float)
        h = np.broadcast_to(np.asarray(h, dtype=float), lon.shape)
        x, y, _z = self._fwd.transform(lon, lat, h)
        return np.asarray(x), np.asarray(y)

    def to_wgs84(self, x: Any, y: Any, z: Any = 0.0) -> tuple[np.ndarray, np.ndarray]:
        """ENU metres -> WGS84 (lon, lat) degrees. Vectorised."""
        x = np.asarray(x, dtype=float)
        y = np.asarray(y, dtype=float)
        z = np.broadcast_to(np.asarray(z, dtype=float), x.shape)
        lon, lat, _h = self._inv.transform(x, y, z, direction="INVERSE")
        return np.asarray(lon), np.asarray(lat)

    def as_dict(self) -> dict[str, float]:
        return {"lat0": self.lat0, "lon0": self.lon0, "h0": self.h0}


def bearing_deg(dx: float, dy: float) -> float:
    """Compass bearing (degrees clockwise from north) of the vector (dx east, dy north)."""
    return math.degrees(math.atan2(dx, dy)) % 360.0


def bearing_name(deg: float) -> str:
    """One of the eight compass bearings N, NE, ..., NW (45° sectors centred on each)."""
    return BEARINGS[int(((deg % 360.0) + 22.5) // 45.0) % 8]


def commitment_point(geom: BaseGeometry) -> tuple[float, float]:
    """Where a commitment to an object aims, and where CityNav measures success for it: the
    object's centroid when the centroid lies inside its footprint, else the point of the footprint
    nearest to that centroid (nudged 0.5 m inside when the footprint allows). Not shapely's
    ``point_on_surface``, which is some interior point, possibly far from the centroid of an L- or
    U-shaped building. Points and lines: their centroid (a line's nearest point to it)."""
    c = geom.centroid
    if geom.geom_type in ("Point", "MultiPoint") or geom.covers(c):
        return (float(c.x), float(c.y))
    if geom.geom_type in ("Polygon", "MultiPolygon"):
        inner = geom.buffer(-0.5)
        target = inner if not inner.is_empty else geom
        p = nearest_points(target, c)[0]
        return (float(p.x), float(p.y))
    p = nearest_points(geom, c)[0]  # a line: its point nearest the centroid
    return (float(p.x), float(p.y))
