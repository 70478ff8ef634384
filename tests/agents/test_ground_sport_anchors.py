"""A generic anchor of a sport (issue 11, vancouver missions v3): "a tennis court next to a
basketball court" locates the tennis court by the court the map tags basketball, not by the
nearest pitch, which is the tennis court itself (an anchor is never committed: the Judge then
dropped the target). Invented sentence and map."""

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


def _pitch(oid: str, geom, sport: str) -> WorldObject:
    return WorldObject(id=oid, cls="pitch", subtype=sport, footprint=geom,
                       tags=MappingProxyType({"leisure": "pitch", "sport": sport}))


@pytest.fixture(scope="module")
def rook_park() -> StructuredWorldState:
    """Rook Park (100 x 80 m); inside it a tennis court with a basketball court joined onto its
    east side, and a second tennis court 40 m west of the first; a basketball court outside."""
    objs = [
        WorldObject(id="p:park", cls="park", subtype="park", footprint=box(0, 0, 100, 80),
                    names=MappingProxyType({"name": "Rook Park"}),
                    tags=MappingProxyType({"leisure": "park", "name": "Rook Park"})),
        _pitch("t:east", box(50, 30, 68, 66), "tennis"),
        _pitch("b:joined", box(68, 30, 90, 50), "basketball"),
        _pitch("t:west", box(5, 30, 23, 66), "tennis"),
        _pitch("b:out", box(150, 30, 172, 50), "basketball"),
    ]
    prior = PriorLayer.from_objects(objs, LocalFrame(49.2, -123.1), source="memory:rookpark",
                                    content_hash="rookpark0001")
    return StructuredWorldState(prior)


def test_a_sport_anchor_is_the_pitch_of_that_sport(rook_park) -> None:
    text = "In Rook Park there is a tennis court next to a basketball court."
    interp, parse = interpret(text)
    assert (interp.target_class, interp.target_subtype) == ("pitch", "tennis"), interp
    for seed in range(3):
        g = ground(interp, parse, rook_park, seed=seed, instruction=text)
        court = g.anchor_objects["basketball court"]
        assert all(o.subtype == "basketball" for o in court), court
        assert g.candidates[0].object_id == "t:east", g.candidates
        assert "next to basketball court: pass" in g.candidates[0].justification, g.candidates
