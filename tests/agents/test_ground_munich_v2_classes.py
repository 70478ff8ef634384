"""Grounding classes of issue 11 found by blind munich-unseen-v2. Invented sentences on invented
maps (the names' own words say no class)."""

from __future__ import annotations

from types import MappingProxyType

import pytest
from shapely.geometry import LineString, Point, box

from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.geo import LocalFrame
from worlds_flow.sws.model import WorldObject
from worlds_flow.sws.prior import PriorLayer
from worlds_flow.sws.state import StructuredWorldState


def _obj(oid: str, cls: str, sub: str | None, geom, tags: dict[str, str] | None = None,
         **names: str) -> WorldObject:
    return WorldObject(id=oid, cls=cls, subtype=sub, footprint=geom, also=(),
                       names=MappingProxyType(names), tags=MappingProxyType(tags or {}))


@pytest.fixture(scope="module")
def ringed_square() -> StructuredWorldState:
    """"Kornmarkt" drawn as the map draws a big square: a pedestrian area (0..80 x 0..60) plus
    carriageways of its name east of it (x = 110 and 160, a traffic island between); a 200 m2
    basin on the island (45 m from the area, 12 m from a carriageway), a point fountain in the
    area, a 200 m2 basin 300 m off."""
    sq = "Kornmarkt"
    objs = [_obj("w:sq", "plaza", "pedestrian", box(0, 0, 80, 60), {"highway": "pedestrian"},
                 name=sq),
            _obj("w:r1", "road", "secondary", LineString([(110, -40), (110, 100)]),
                 {"highway": "secondary"}, name=sq),
            _obj("w:r2", "road", "secondary", LineString([(160, -40), (160, 100)]),
                 {"highway": "secondary"}, name=sq),
            _obj("w:basin", "water", "fountain", box(125, 20, 145, 30), {"amenity": "fountain"}),
            _obj("n:spout", "water", "fountain", Point(40, 30), {"amenity": "fountain"}),
            _obj("w:far", "water", "fountain", box(400, 20, 420, 30), {"amenity": "fountain"})]
    return StructuredWorldState(PriorLayer.from_objects(
        objs, LocalFrame(48.1, 11.5), source="memory:kornmarkt", content_hash="kornmarkt01"))


@pytest.mark.parametrize("text", [
    "Fountain basin on Kornmarkt, about 200 m2.",
    "The fountain in Kornmarkt, roughly 200 square metres.",
])
def test_a_square_is_its_area_and_the_roads_of_its_name_that_ring_it(
        ringed_square: StructuredWorldState, text: str) -> None:
    """Before: "on / in Kornmarkt" was checked against the pedestrian area alone, so the basin
    on the square's traffic island failed it and the point fountain (no area to check the
    stated 200 m2 against) tied with it; the seed decided."""
    interp, parse = interpret(text)
    leads = [ground(interp, parse, ringed_square, seed=s, instruction=text).candidates[0]
             .object_id for s in range(3)]
    assert leads == ["w:basin"] * 3
