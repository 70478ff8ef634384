"""The pieces a named place is mapped in, which a one-place relation to it may hold at any of:
a street's segments, the parts of one named place of one kind, a square's area and the road
segments that carry its name. `geometry.check_relation` checks such an anchor piece by piece."""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from worlds_flow.sws.model import WorldObject

LINE_CLASSES = ("road", "railway", "waterway")


def one_line(anchors: Sequence[WorldObject]) -> bool:
    """All anchors are segments of one named street (or railway, waterway), or pieces of one
    named place of one kind (`grounding.anchors.pieces_of`)."""
    first = anchors[0]
    if not first.name or not all(a.cls == first.cls and a.name == first.name for a in anchors):
        return False
    return first.cls in LINE_CLASSES or all(  # (a street's segments may differ in kind)
        a.subtype == first.subtype and a.footprint.geom_type in ("Polygon", "MultiPolygon")
        for a in anchors)


def square_and_its_roads(anchors: Sequence[WorldObject]) -> bool:
    """A square's area (its paving, or the garden in its middle) followed by the road segments
    that carry its name (`grounding.parts.ringing_roads`)."""
    first = anchors[0]
    return len(anchors) > 1 and bool(first.name) and first.cls not in LINE_CLASSES and \
        first.footprint.geom_type in ("Polygon", "MultiPolygon") and all(
            a.cls == "road" and a.name == first.name for a in anchors[1:])
