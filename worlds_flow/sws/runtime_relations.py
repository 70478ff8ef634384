"""Relations evaluated on the fly, for what is not in the prior's relations (runtime nodes, which
perception writes during a mission): the same rules as `worlds_flow.sws.relations` applies to the
prior, plus ``near``, and the compass sector of an offset. Find and Inspect both use them.
"""

from __future__ import annotations

import numpy as np
import shapely

from worlds_flow.errors import QueryError
from worlds_flow.sws.model import WorldObject
from worlds_flow.sws.relations import ADJACENT_GAP_M, RELATIONS, half_width

FIND_RELATIONS: tuple[str, ...] = (*RELATIONS, "near")
NEAR_M = 50.0


def bearing_index(dx: np.ndarray, dy: np.ndarray) -> np.ndarray:
    """Index into `geo.BEARINGS` of the 45-degree compass sector each offset (dx, dy) points to."""
    deg = np.degrees(np.arctan2(dx, dy)) % 360.0
    return (((deg + 22.5) // 45.0) % 8).astype(np.int64)


def relation_holds(
    relation: str, obj: WorldObject, anchor: WorldObject, *, near_m: float = NEAR_M
) -> bool:
    """The relation rule of `sws.relations` evaluated on the fly (runtime nodes are not in the
    prior's relations): does ``obj`` stand in ``relation`` to ``anchor``?"""
    a, b = obj.footprint, anchor.footprint
    if relation == "near":
        return bool(shapely.distance(a, b) <= near_m)
    areal = ("Polygon", "MultiPolygon")
    if relation == "contains":
        return a.geom_type in areal and bool(a.contains(b))
    if relation == "inside":
        return b.geom_type in areal and bool(b.contains(a))
    contained = (a.geom_type in areal and a.contains(b)) or (b.geom_type in areal and b.contains(a))
    if contained:
        return False
    d = float(shapely.distance(a, b))
    if relation == "overlaps":
        return d == 0.0 and not a.touches(b)
    if relation == "adjacent":
        if d == 0.0:
            return bool(a.touches(b))
        return d <= ADJACENT_GAP_M + half_width(obj) + half_width(anchor)
    raise QueryError(
        f"unknown relation {relation!r}",
        where="relation",
        fix=f"use one of: {', '.join(FIND_RELATIONS)}",
    )
