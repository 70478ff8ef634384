"""How the map's objects stand on the ground, for the scene generator and the renderer alike: the
carriageway width of each kind of road (the renderer draws it, the generator parks along it), which
footprints carry a roof, and oriented rectangles along a footprint's long axis (stalls, vehicles,
pools, courts). One definition so the truth layer and the image never disagree.
"""

from __future__ import annotations

import numpy as np
import shapely
from shapely.geometry.base import BaseGeometry

from worlds_flow.sws.model import WorldObject

# Carriageway widths (m) by highway kind: the renderer draws them, the generator parks along them.
ROAD_WIDTHS: dict[str, float] = {
    "motorway": 14.0, "trunk": 12.0, "primary": 11.0, "secondary": 10.0, "tertiary": 9.0,
    "residential": 7.5, "unclassified": 7.0, "living_street": 6.0, "service": 4.5,
    "pedestrian": 5.0, "track": 3.5, "footway": 2.5, "path": 2.0, "cycleway": 2.2, "steps": 2.0,
    "bridleway": 2.0, "corridor": 2.0, "motorway_link": 7.0, "trunk_link": 7.0,
    "primary_link": 7.0, "secondary_link": 7.0, "tertiary_link": 6.0,
}
DEFAULT_ROAD_WIDTH = 5.0
HOUSE_TYPES = {"house", "detached", "semidetached_house", "bungalow", "villa", "terrace",
               "residential", "farm"}


def road_width(highway: str | None) -> float:
    return ROAD_WIDTHS.get(highway or "", DEFAULT_ROAD_WIDTH)


def is_building(o: WorldObject) -> bool:
    """A footprint with a roof to draw (multi-storey parkings are decks, not roofs)."""
    if o.cls == "parking":
        return False
    b = o.tags.get("building")
    return o.cls == "building" or (b is not None and b != "no")


def rects(cx: np.ndarray, cy: np.ndarray, length: np.ndarray, width: np.ndarray,
           ux: np.ndarray, uy: np.ndarray) -> np.ndarray:
    """Oriented rectangles as polygons: centre, size, unit long-axis vector (vectorised)."""
    hl, hw = length / 2.0, width / 2.0
    vx, vy = -uy, ux
    corners = np.stack([
        np.column_stack([cx + ux * hl + vx * hw, cy + uy * hl + vy * hw]),
        np.column_stack([cx - ux * hl + vx * hw, cy - uy * hl + vy * hw]),
        np.column_stack([cx - ux * hl - vx * hw, cy - uy * hl - vy * hw]),
        np.column_stack([cx + ux * hl - vx * hw, cy + uy * hl - vy * hw]),
    ], axis=1)
    return shapely.polygons(corners)


def long_axis(geom: BaseGeometry) -> tuple[float, float, float, float]:
    """(unit x, unit y, length, width) of the minimum rotated rectangle's long axis."""
    r = shapely.oriented_envelope(geom)
    c = np.asarray(r.exterior.coords) if r.geom_type == "Polygon" else np.zeros((5, 2))
    e1, e2 = c[1] - c[0], c[2] - c[1]
    l1, l2 = float(np.hypot(*e1)), float(np.hypot(*e2))
    if l1 < 1e-9 and l2 < 1e-9:
        return 1.0, 0.0, 0.0, 0.0
    e, lo, sh = (e1, l1, l2) if l1 >= l2 else (e2, l2, l1)
    return float(e[0] / lo), float(e[1] / lo), lo, sh
