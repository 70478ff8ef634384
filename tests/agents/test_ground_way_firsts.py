"""Grounding of "Start from X and go west. The first marina you come to ..." (issue 11, the
route-directive class of blind vancouver-unseen-v4), on an invented map: the nearest object of
the class in that direction from the start, however far the way goes; never the start itself.
And "X is really two pieces on the map ...; the smaller piece": one of the objects named X."""

from __future__ import annotations

from types import MappingProxyType

import pytest
from shapely.geometry import box

from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.geo import LocalFrame
from worlds_flow.sws.model import WorldObject
from worlds_flow.sws.prior import PriorLayer
from worlds_flow.sws.state import StructuredWorldState


def _land(oid: str, geom, sub: str, name: str | None = None) -> WorldObject:
    tags = {"leisure": "marina"} if sub == "marina" else {"landuse": sub}
    return WorldObject(id=oid, cls="landuse", subtype=sub, footprint=geom, also=(),
                       names=MappingProxyType({"name": name} if name else {}),
                       tags=MappingProxyType(tags))


@pytest.fixture(scope="module")
def shore() -> StructuredWorldState:
    """"Alder Marina" with marinas 300 m and 700 m west of it, 200 m east and 150 m north, and
    housing land right beside it on its west; "Cedar Marina" mapped as a large and a small
    piece, with an unnamed small marina beside it."""
    objs = [
        _land("osm:way/1", box(0, 0, 100, 100), "marina", "Alder Marina"),
        _land("osm:way/2", box(-400, 0, -300, 100), "marina"),
        _land("osm:way/3", box(-800, 0, -700, 100), "marina"),
        _land("osm:way/4", box(300, 0, 400, 100), "marina"),
        _land("osm:way/5", box(0, 250, 100, 350), "marina"),
        _land("osm:way/6", box(-150, -50, -110, 50), "residential"),
        _land("osm:way/20", box(0, 2000, 300, 2200), "marina", "Cedar Marina"),
        _land("osm:way/21", box(320, 2000, 380, 2060), "marina", "Cedar Marina"),
        _land("osm:way/22", box(0, 2300, 40, 2340), "marina"),
    ]
    prior = PriorLayer.from_objects(objs, LocalFrame(49.28, -123.12), source="memory:shore",
                                    content_hash="shore00001")
    return StructuredWorldState(prior)


@pytest.mark.parametrize(("text", "want"), [
    ("Start from Alder Marina and go west. The first marina you come to is the one.",
     "osm:way/2"),
    ("Start from Alder Marina and head east. The first marina you reach is the target.",
     "osm:way/4"),
])
def test_the_first_one_met_is_the_nearest_in_the_ways_direction(shore, text: str,
                                                                 want: str) -> None:
    """Before: the start was no anchor and the superlative was not read, so the start marina
    itself (named in the instruction) led; then, with the anchor, the pool held only what lies
    within the 120 m radius and the compass relation faded with distance."""
    interp, parse = interpret(text)
    g = ground(interp, parse, shore, seed=0, instruction=text)
    ids = [c.object_id for c in g.candidates]
    assert ids[0] == want, g.candidates
    assert "osm:way/1" not in ids[:1]


@pytest.mark.parametrize(("text", "want"), [
    ("So Cedar Marina is really two pieces on the map, a big basin and a much smaller one; I'm "
     "looking for the smaller piece.", "osm:way/21"),
    ("Cedar Marina is actually two pieces, a wide basin and a narrow one; I want the larger "
     "piece.", "osm:way/20"),
])
def test_a_named_object_in_pieces_is_the_piece_the_superlative_picks(shore, text: str,
                                                                     want: str) -> None:
    """Before: the first generic after the name ("a big basin") was read as the target, water,
    with the marina only an anchor near it."""
    interp, parse = interpret(text)
    assert (interp.target_class, interp.target_name) == ("landuse", "Cedar Marina"), interp
    g = ground(interp, parse, shore, seed=0, instruction=text)
    assert g.candidates[0].object_id == want, g.candidates
