"""Superlatives as predicates over a candidate set ("the largest of the buildings", "the one
closest to the fountain"): the measure each kind ranks by, and the ranking.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import TYPE_CHECKING

import shapely

from worlds_flow.sws.model import building_levels

if TYPE_CHECKING:
    from worlds_flow.sws.model import WorldObject

# Superlatives over a set: the anchors of ``<kind>_of`` are the other members of the set; those of
# closest_to / farthest_from are the reference object first, then the other members.
SET_MEASURES = {
    "largest": ("area", True), "smallest": ("area", False),
    "tallest": ("levels", True), "lowest": ("levels", False),
    "longest": ("length", True), "shortest": ("length", False),
    "widest": ("width", True), "narrowest": ("width", False),
    "closest_to": ("distance", False), "farthest_from": ("distance", True),
}


def _extent(o: WorldObject) -> tuple[float, float]:
    """(length, width) of the object's minimum rotated rectangle."""
    r = o.footprint.minimum_rotated_rectangle
    if r.geom_type != "Polygon":
        return (float(o.footprint.length), 0.0)
    xs, ys = r.exterior.coords.xy
    a = math.hypot(xs[1] - xs[0], ys[1] - ys[0])
    b = math.hypot(xs[2] - xs[1], ys[2] - ys[1])
    return (max(a, b), min(a, b))


def superlative_rank(objs: Sequence[WorldObject], kind: str,
                     ref: WorldObject | None = None) -> list[WorldObject]:
    """``objs`` ordered best first for a superlative ("largest", "tallest", "closest_to" ...);
    objects the measure cannot be read for (untagged storeys) are left out; [] for an unknown
    kind or a distance superlative without its reference object."""
    if kind not in SET_MEASURES:
        return []
    measure, high = SET_MEASURES[kind]
    if measure == "distance" and ref is None:
        return []
    vals: list[tuple[float, WorldObject]] = []
    for o in objs:
        if measure == "area":
            # a point has no mapped size (an entrance node tagged building=entrance)
            v: float | None = o.area if o.area > 0 else None
        elif measure == "levels":
            v = building_levels(o)
        elif measure in ("length", "width"):
            v = _extent(o)[0 if measure == "length" else 1]
        else:
            assert ref is not None
            v = float(shapely.distance(o.footprint, ref.footprint))
        if v is not None:
            vals.append((v, o))
    vals.sort(key=lambda t: ((-t[0] if high else t[0]), t[1].id))
    return [o for _v, o in vals]
