"""A superlative ranks the candidates that meet every stated fact; when a fact is met by none
(an anchor read wrong or not on the map: "hidden inside a block", where the map holds no city
block), it ranks those that meet every fact some candidate meets, not the leading band of
scores. Blind munich-unseen-v2 011 (issue 11): the band let a park 1.2 x over the stated area be
"the biggest garden" over the garden of the stated size. Invented map."""

from __future__ import annotations

from types import MappingProxyType

import pytest
from shapely.geometry import LineString, box

from tests.agents.invented_maps import building
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.geo import LocalFrame
from worlds_flow.sws.model import WorldObject
from worlds_flow.sws.prior import PriorLayer
from worlds_flow.sws.state import StructuredWorldState


def _street(oid: str, name: str, y: float) -> WorldObject:
    return WorldObject(id=oid, cls="road", subtype="residential",
                       footprint=LineString([(0, y), (240, y)]), also=(),
                       names=MappingProxyType({"name": name}),
                       tags=MappingProxyType({"highway": "residential", "name": name}))


def _green(oid: str, geom, leisure: str) -> WorldObject:
    return WorldObject(id=oid, cls="park", subtype=leisure, footprint=geom, also=(),
                       names=MappingProxyType({}), tags=MappingProxyType({"leisure": leisure}))


@pytest.fixture(scope="module")
def blocks() -> StructuredWorldState:
    """Holm Street (y=0) and Vale Street (y=120); between them a 2304 m2 garden and a 3600 m2
    park (1.2 x over a stated 2300 m2 + 30 %), with houses around; neither lies inside a
    building."""
    objs = [
        _street("osm:way/1", "Holm Street", 0.0),
        _street("osm:way/2", "Vale Street", 120.0),
        _green("osm:way/10", box(60, 36, 108, 84), "garden"),
        _green("osm:way/11", box(120, 30, 180, 90), "park"),
        building("osm:way/20", box(40, 36, 56, 84), "residential"),
        building("osm:way/21", box(184, 30, 200, 90), "residential"),
    ]
    prior = PriorLayer.from_objects(objs, LocalFrame(48.1, 11.6), source="memory:blocks",
                                    content_hash="blocks0001")
    return StructuredWorldState(prior)


@pytest.mark.parametrize("text", [
    "There's a garden tucked inside a block between Holm Street and Vale Street - about "
    "2300 m2, and the biggest garden around here.",
    "The biggest garden between Holm Street and Vale Street, about 2300 m2, hidden inside a "
    "block.",
])
def test_a_superlative_ranks_what_meets_every_fact_some_candidate_meets(
        blocks: StructuredWorldState, text: str) -> None:
    interp, parse = interpret(text)
    assert interp.superlative is not None and interp.attributes.get("area"), interp
    g = ground(interp, parse, blocks, seed=0, instruction=text)
    assert g.candidates and g.candidates[0].object_id == "osm:way/10", g.candidates
    assert g.candidates[0].score - max(c.score for c in g.candidates[1:]) >= 0.15, g.candidates
