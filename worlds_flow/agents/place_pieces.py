"""The pieces a named place is mapped in, which a one-place relation to it may hold at any of:
a street's segments, the parts of one named place of one kind, a square's area and the road
segments that carry its name. `geometry.check_relation` checks such an anchor piece by piece."""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING

import shapely
from shapely.geometry.base import BaseGeometry

from worlds_flow.sws.names import normalize_name

if TYPE_CHECKING:
    from worlds_flow.sws.model import WorldObject
    from worlds_flow.sws.state import StructuredWorldState

LINE_CLASSES = ("road", "railway", "waterway")
# How far from a street's lead way its other ways of that name are sought at a corner: a divided
# road's carriageways lie a median apart, and the next segment of either joins on.
CARRIAGEWAY_M = 40.0


def one_line(anchors: Sequence[WorldObject]) -> bool:
    """All anchors are segments of one named street (or railway, waterway), or pieces of one
    named place of one kind (`grounding.anchors.pieces_of`)."""
    first = anchors[0]
    if not first.name or not all(a.cls == first.cls and a.name == first.name for a in anchors):
        return False
    return first.cls in LINE_CLASSES or all(  # (a street's segments may differ in kind)
        a.subtype == first.subtype and a.footprint.geom_type in ("Polygon", "MultiPolygon")
        for a in anchors)


def area_then_roads(anchors: Sequence[WorldObject]) -> list[WorldObject] | None:
    """A named area and the road segments that carry its name, area first; None when the
    anchors are not that. A square's area (its paving, or the garden in its middle) and the
    roads that ring it (`grounding.parts.ringing_roads`); and, in either order, a way and the
    pedestrian area drawn round it under one name ("St X's Terrace" as a service way and a
    highway=pedestrian area): something in the paved area stands "on" the place, however far
    from the way's centreline."""
    areas = [a for a in anchors if a.cls not in LINE_CLASSES]
    if len(anchors) < 2 or len(areas) != 1:
        return None
    area = areas[0]
    roads = [a for a in anchors if a is not area]
    if not area.name or area.footprint.geom_type not in ("Polygon", "MultiPolygon") or \
            not all(a.cls == "road" and a.name == area.name for a in roads):
        return None
    return [area, *roads]


def square_and_its_roads(anchors: Sequence[WorldObject]) -> bool:
    """A named area and the road segments of its name (`area_then_roads`)."""
    return area_then_roads(anchors) is not None


def street_crossing(anchors: Sequence[WorldObject],
                    sws: StructuredWorldState | None = None) -> BaseGeometry:
    """Where the first street meets the others ("the corner of A and B": A's lead way, then B's
    ways); empty when they do not meet. Every way of A's name beside its lead counts (with the
    map, ``sws``): a divided road is two one-way carriageways of one name a median apart, and B
    crosses both, so a lot beside the carriageway that did not lead is at that corner too."""
    first, other = anchors[0], shapely.union_all([x.footprint for x in anchors[1:]])
    ways = [first.footprint]
    if sws is not None and first.name and first.cls in LINE_CLASSES:
        name = normalize_name(first.name)
        ways += [o.footprint for o in sws.prior.query_geometry(
                     first.footprint.buffer(CARRIAGEWAY_M))
                 if o.id != first.id and o.cls == first.cls and o.name
                 and normalize_name(o.name) == name]
    return shapely.intersection(shapely.union_all(ways), other)
