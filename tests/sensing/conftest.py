"""A small hand-built world (parking lot, streets, houses, park, pitch, multi-storey garage) so the
sensing tests run without the OSM loader or ../shared."""

from __future__ import annotations

from types import MappingProxyType

import pytest
from shapely.geometry import LineString, Point, Polygon, box

from worlds_flow.geo import LocalFrame
from worlds_flow.sws.model import WorldObject
from worlds_flow.sws.prior import PriorLayer

FRAME = LocalFrame(51.515, -0.10)


def _obj(oid: str, cls: str, subtype: str | None, geom, **tags: str) -> WorldObject:
    return WorldObject(id=oid, cls=cls, subtype=subtype, footprint=geom,
                       tags=MappingProxyType(dict(tags)))


def build_world() -> PriorLayer:
    objs = [
        _obj("osm:way/1", "parking", "surface", box(-60, -40, 0, 0), amenity="parking"),
        _obj("osm:way/2", "road", "residential", LineString([(-120, 10), (120, 10)]),
             highway="residential"),
        _obj("osm:way/3", "road", "secondary", LineString([(20, -120), (20, 120)]),
             highway="secondary"),
        _obj("osm:way/4", "road", "footway", LineString([(-60, -50), (0, -50)]), highway="footway"),
        _obj("osm:way/10", "building", "house", box(40, 30, 52, 40), building="house"),
        _obj("osm:way/11", "building", "house", box(60, 30, 72, 40), building="house"),
        _obj("osm:way/12", "building", "commercial", box(-80, 30, -30, 70), building="commercial"),
        _obj("osm:way/13", "building", "house", box(80, 30, 91, 39), building="house"),
        _obj("osm:way/20", "park", "park", box(40, -110, 110, -40), leisure="park"),
        _obj("osm:way/21", "pitch", "tennis", box(-50, -110, -15, -92), leisure="pitch",
             sport="tennis"),
        _obj("osm:way/30", "parking", "multi-storey", box(-120, -40, -80, 0),
             amenity="parking", parking="multi-storey", building="parking"),
        _obj("osm:node/40", "tree", None, Point(0, 60), natural="tree"),
        _obj("osm:way/50", "swimming_pool", None,
             Polygon([(60, 50), (70, 50), (70, 55), (60, 55)]), leisure="swimming_pool"),
    ]
    return PriorLayer.from_objects(objs, FRAME, source="memory:test-world",
                                   content_hash="testworld0001")


@pytest.fixture(scope="session")
def world() -> PriorLayer:
    return build_world()
