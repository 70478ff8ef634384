"""Hand-built worlds for the planning tests: objects placed so the answer is known by design."""

from __future__ import annotations

from collections.abc import Iterable

from shapely.geometry import box
from shapely.geometry.base import BaseGeometry

from worlds_flow.geo import LocalFrame
from worlds_flow.records import Request
from worlds_flow.sws.model import WorldObject
from worlds_flow.sws.prior import PriorLayer
from worlds_flow.sws.state import StructuredWorldState

FRAME = LocalFrame(51.5169911, -0.1036648)


def obj(oid: str, geom: BaseGeometry, cls: str = "building") -> WorldObject:
    return WorldObject(id=oid, cls=cls, subtype=None, footprint=geom)


def house(oid: str, x: float, y: float, w: float = 8.0, h: float = 8.0) -> WorldObject:
    """A small building with its lower-left corner at (x, y)."""
    return obj(oid, box(x, y, x + w, y + h))


def world(
    objects: Iterable[WorldObject], bbox_wgs84: tuple[float, float, float, float] | None = None
) -> StructuredWorldState:
    return StructuredWorldState(
        PriorLayer.from_objects(list(objects), FRAME, bbox_wgs84=bbox_wgs84)
    )


def requests_for(object_ids: Iterable[str], prefix: str = "r") -> list[Request]:
    return [
        Request(
            request_id=f"{prefix}{i}", reasoner_id="r0", object_id=o, question=f"is {o} the target?"
        )
        for i, o in enumerate(object_ids)
    ]
