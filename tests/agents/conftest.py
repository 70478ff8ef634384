"""A hand-built world with known geometry for the agent tests (no OSM loader, no ../shared).

    St Mary church   Hotel Alpha   lot P1          (lot P2 far away, NE)
    [-40,-25]x[0,20] [0,20]x[0,20] [22,42]x[0,20]
    house A [0,10]x[30,40] (north of the hotel), house B [30,40]x[-40,-30] (south-east)
    Priory Road: two segments along y = -8, x -100..0..100; Mill Lane: x = 46, y -50..50
"""

from __future__ import annotations

from types import MappingProxyType

import pytest
from shapely.geometry import LineString, box

from worlds_flow.geo import LocalFrame
from worlds_flow.sws.model import WorldObject
from worlds_flow.sws.prior import PriorLayer
from worlds_flow.sws.state import StructuredWorldState

FRAME = LocalFrame(52.2, 0.12)


def obj(oid: str, cls: str, subtype: str | None, geom, name: str | None = None,
        also: tuple[str, ...] = (), **tags: str) -> WorldObject:
    names = {"name": name} if name else {}
    return WorldObject(id=oid, cls=cls, subtype=subtype, footprint=geom,
                       names=MappingProxyType(names), tags=MappingProxyType(dict(tags)),
                       also=also)


def build_prior() -> PriorLayer:
    objs = [
        obj("osm:way/1", "building", "hotel", box(0, 0, 20, 20), "Hotel Alpha", building="hotel"),
        obj("osm:way/2", "place_of_worship", "christian", box(-40, 0, -25, 20), "St Mary",
            also=("building",), building="church", amenity="place_of_worship"),
        obj("osm:way/3", "parking", "surface", box(22, 0, 42, 20), amenity="parking"),
        obj("osm:way/4", "parking", "surface", box(200, 200, 220, 220), amenity="parking"),
        obj("osm:way/5", "building", "house", box(0, 30, 10, 40), building="house"),
        obj("osm:way/6", "building", "house", box(30, -40, 40, -30), building="house"),
        obj("osm:way/7", "road", "residential", LineString([(-100, -8), (0, -8)]),
            "Priory Road", highway="residential"),
        obj("osm:way/8", "road", "residential", LineString([(0, -8), (100, -8)]),
            "Priory Road", highway="residential"),
        obj("osm:way/9", "road", "residential", LineString([(46, -50), (46, 50)]), "Mill Lane",
            highway="residential"),
        obj("osm:way/10", "building", "kiosk", box(100, 100, 104, 104), "Kiosk",
            building="kiosk"),
        obj("osm:way/11", "building", "kiosk", box(-100, 100, -96, 104), "Kiosk",
            building="kiosk"),
        obj("osm:way/12", "building", "yes", box(70, -20, 90, 0), building="yes"),
    ]
    return PriorLayer.from_objects(objs, FRAME, source="memory:agents-world",
                                   content_hash="agentsworld01")


@pytest.fixture(scope="session")
def prior() -> PriorLayer:
    return build_prior()


@pytest.fixture
def sws(prior: PriorLayer) -> StructuredWorldState:
    return StructuredWorldState(prior)
