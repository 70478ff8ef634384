"""A river the map holds as its water surface (water=river, waterway=riverbank areas: issue 11,
london_city's only piece of the Thames; london-unseen-v14/001 "... on the Victoria Embankment,
right by the river") is "the river" of a description as much as the waterway=river line: a
generic anchor of a watercourse word takes the nearest of both, so a buried stream's last few
metres of line no longer stand for it. Invented sentences and maps."""

from __future__ import annotations

from types import MappingProxyType

import pytest
from shapely.geometry import LineString, Point, box

from tests.agents.invented_maps import mapped, world
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.sws.classify import classify_line
from worlds_flow.sws.model import WorldObject
from worlds_flow.sws.state import StructuredWorldState


def _line(oid: str, geom: LineString, tags: dict[str, str]) -> WorldObject:
    """A way drawn as a line, classified by the loader's line rule (waterway=river: a
    waterway)."""
    classified = classify_line(tags)
    assert classified is not None, tags
    cls, subtype, also = classified
    return WorldObject(id=oid, cls=cls, subtype=subtype, footprint=geom, also=also,
                       names=MappingProxyType({"name": tags["name"]}),
                       tags=MappingProxyType(tags))


def _grounded(text: str, sws: StructuredWorldState, seed: int = 0):
    interp, parse = interpret(text)
    return ground(interp, parse, sws, seed=seed, instruction=text)


@pytest.fixture(scope="module")
def quay() -> StructuredWorldState:
    """"Corran Quay", a 600 m footway along the north bank of a river mapped only as its
    surface (water=river, 600 x 100 m, south of the quay); a culverted stream's outfall
    (waterway=river, 15 m of line) meeting it at the quay's west end; two memorials along the
    quay: "Ferris Memorial" 3 m from the water at the east end, "Lune Memorial" by the outfall
    but 40 m up from the water, behind the buildings."""
    return world([
        mapped("w:quay", LineString([(0, 0), (600, 0)]), {"highway": "footway",
                                                          "name": "Corran Quay"}),
        mapped("r:river", box(0, -105, 600, -5), {"natural": "water", "water": "river",
                                                  "name": "River Corran"}),
        _line("w:outfall", LineString([(20, 45), (20, 30)]), {"waterway": "river",
                                                              "name": "Old Brook"}),
        mapped("n:east", Point(540, -2), {"historic": "memorial", "name": "Ferris Memorial"}),
        mapped("n:west", Point(24, 36), {"historic": "memorial", "name": "Lune Memorial"}),
        mapped("w:bank", box(300, -230, 600, -110), {"waterway": "riverbank"}),
    ], "ground35-river")


def test_the_river_anchor_is_the_rivers_surface(quay: StructuredWorldState) -> None:
    """Before: 'the river' was the outfall line only (waterway class), 500 m from the east
    memorial, so the one by the outfall passed 'near the river' and the one on the water's
    edge failed it."""
    g = _grounded("the memorial on Corran Quay, right by the river", quay)
    river = next(a for a in g.anchors if a.phrase == "river")
    assert "r:river" in river.object_ids, g.anchors
    assert g.candidates[0].object_id == "n:east", g.candidates


def test_the_rivers_line_stays_beside_its_surface(quay: StructuredWorldState) -> None:
    """The line is the river too: by the outfall, both are the river, the nearer first; and
    'the canal' takes no river's surface (nor a river's line: it stays unresolved)."""
    g = _grounded("the memorial near Lune Memorial, by the river", quay)
    river = next(a for a in g.anchors if a.phrase == "river")
    assert river.object_ids[:2] == ("w:outfall", "r:river"), g.anchors
    g = _grounded("the memorial on Corran Quay next to the canal", quay)
    canal = next(a for a in g.anchors if a.phrase == "canal")
    assert not {"r:river", "w:bank"} & set(canal.object_ids), g.anchors


def test_with_nothing_named_the_river_is_its_surface_too() -> None:
    """"the bench right by the river", no place named: the benches by objects of the river's
    class. Before: the map's only river is its surface, so the class fell back to any
    waterway (a drain 300 m off) and the bench by the drain led."""
    sws = world([
        mapped("r:river", box(0, -105, 600, -5), {"natural": "water", "water": "river"}),
        mapped("n:by", Point(300, -2), {"amenity": "bench", "name": "Quay Bench"}),
        mapped("n:drain", Point(300, 303), {"amenity": "bench", "name": "Ditch Bench"}),
        _line("w:drain", LineString([(200, 300), (400, 300)]), {"waterway": "drain",
                                                                 "name": "Mill Drain"}),
    ], "ground35-river-unnamed")
    g = _grounded("the bench right by the river", sws)
    assert g.candidates and g.candidates[0].object_id == "n:by", g.candidates
