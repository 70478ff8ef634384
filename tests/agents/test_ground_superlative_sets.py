"""Failure classes of grounding on real maps (issue 11, sixth round), on an invented map: the set
a distance superlative ranks is every object of a stated storey count, not only those within the
pool radius of the anchor it ranks by, and that anchor is no relation a candidate must also
satisfy ("the one farther from the church" is not near the church)."""

from __future__ import annotations

from types import MappingProxyType

import pytest
from shapely.geometry import box

from tests.agents.invented_maps import building
from worlds_flow.agents.geometric_requests import parse_geo
from worlds_flow.agents.heuristic_ask import ask
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.geo import LocalFrame
from worlds_flow.sws.model import WorldObject
from worlds_flow.sws.prior import PriorLayer
from worlds_flow.sws.state import StructuredWorldState


@pytest.fixture(scope="module")
def estate() -> StructuredWorldState:
    """"St Olave" (a church) with low flats around it; two 30-storey towers 170 m and 290 m
    east of it, beyond the 120 m pool radius; "Wharf Baths" (a pool) with a 9-storey block
    150 m and another 260 m from it, and unmapped flats close by."""
    church = WorldObject(id="osm:way/1", cls="place_of_worship", subtype="christian",
                         footprint=box(0, 0, 30, 20), also=("building",),
                         names=MappingProxyType({"name": "St Olave"}),
                         tags=MappingProxyType({"amenity": "place_of_worship",
                                                "building": "church"}))
    baths = WorldObject(id="osm:way/50", cls="swimming_pool", subtype=None,
                        footprint=box(0, 1000, 25, 1020), also=(),
                        names=MappingProxyType({"name": "Wharf Baths"}),
                        tags=MappingProxyType({"leisure": "swimming_pool"}))
    objs = [
        church,
        building("osm:way/2", box(40, 0, 60, 20), "residential", 4),
        building("osm:way/3", box(0, 30, 20, 50), "residential"),
        building("osm:way/4", box(-40, 0, -20, 20), "residential", 5),
        building("osm:way/10", box(200, 0, 220, 20), "residential", 30),
        building("osm:way/11", box(320, 0, 340, 20), "residential", 30),
        baths,
        building("osm:way/51", box(40, 1000, 60, 1020), "apartments"),
        building("osm:way/52", box(-50, 1000, -30, 1020), "apartments"),
        building("osm:way/60", box(175, 1000, 195, 1020), "apartments", 9),
        building("osm:way/61", box(285, 1000, 305, 1020), "apartments", 9),
    ]
    prior = PriorLayer.from_objects(objs, LocalFrame(51.5, -0.1), source="memory:estate",
                                    content_hash="estate0001")
    return StructuredWorldState(prior)


@pytest.mark.parametrize(("text", "want", "other"), [
    ("There are two 30-storey towers here. I want the one that is farther from the church of "
     "St Olave.", "osm:way/11", "osm:way/10"),
    ("Of the two 30-storey towers, find the one closest to St Olave.", "osm:way/10",
     "osm:way/11"),
    ("Of the 9-storey apartment blocks, find the one closest to Wharf Baths.", "osm:way/60",
     "osm:way/61"),
])
def test_a_distance_superlative_ranks_every_object_of_the_stated_storeys(
        estate, text: str, want: str, other: str) -> None:
    """Both towers lie beyond the pool radius of the anchor: before, the pool held only the low
    buildings around it and the superlative ranked those."""
    interp, parse = interpret(text)
    assert interp.superlative is not None and interp.superlative.kind in (
        "closest_to", "farthest_from"), interp
    g = ground(interp, parse, estate, seed=0, instruction=text)
    ids = [c.object_id for c in g.candidates]
    assert ids[0] == want, g.candidates
    assert other in ids


def test_the_anchor_a_superlative_ranks_by_is_no_relation_to_check(estate) -> None:
    """"farther from the church" is no "near the church": the winner is not scored down for
    lying far from it, nor asked whether it is near it; the superlative question is asked."""
    text = "I want the 30-storey tower that is farther from the church of St Olave."
    interp, parse = interpret(text)
    g = ground(interp, parse, estate, seed=0, instruction=text)
    lead = g.candidates[0]
    assert lead.object_id == "osm:way/11", g.candidates
    assert "near St Olave" not in lead.justification
    reqs = ask(interp.model_copy(update={"anchors": tuple(g.anchors)}), tuple(g.anchors),
               tuple(g.candidates), estate, reasoner_id="r0")
    kinds = {(parse_geo(r.question) or ("",))[0] for r in reqs if r.object_id == "osm:way/11"}
    assert "farthest_from" in kinds and "near" not in kinds, [r.question for r in reqs]
