"""The kind of still water a description names (issue 11, vancouver missions v3): "the lake near
X" is the water the map tags a lake, above a pond beside it that passes "near X" as well; the
other kind of still water is left open (people call a small lake a pond), not ruled out, and no
eye is asked to tell a lake from a pond. Invented sentences and an invented map."""

from __future__ import annotations

from types import MappingProxyType

import pytest
from shapely.geometry import Point, box

from worlds_flow.agents.grounding.kinds import SUBTYPE_OPEN, subtype_fact
from worlds_flow.agents.heuristic_ask import ask
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.geo import LocalFrame
from worlds_flow.sws.model import WorldObject
from worlds_flow.sws.prior import PriorLayer
from worlds_flow.sws.state import StructuredWorldState


def _water(oid: str, geom, kind: str) -> WorldObject:
    return WorldObject(id=oid, cls="water", subtype=kind, footprint=geom,
                       tags=MappingProxyType({"natural": "water", "water": kind}))


@pytest.fixture(scope="module")
def gardens() -> StructuredWorldState:
    """The Rookwood Gardens point; a 4800 m² lake 30 m west of it and a 64 m² pond 45 m east of
    it (both within "near"); a second lake 400 m off."""
    objs = [
        WorldObject(id="n:garden", cls="poi", subtype=None, footprint=Point(0, 0),
                    names=MappingProxyType({"name": "Rookwood Gardens"}),
                    tags=MappingProxyType({"name": "Rookwood Gardens"})),
        _water("w:lake", box(-110, -30, -30, 30), "lake"),
        _water("w:pond", box(45, -4, 53, 4), "pond"),
        _water("w:far", box(400, 0, 460, 60), "lake"),
    ]
    prior = PriorLayer.from_objects(objs, LocalFrame(49.2, -123.1), source="memory:gardens",
                                    content_hash="gardens00001")
    return StructuredWorldState(prior)


@pytest.mark.parametrize("word, kind", [("lake", "lake"), ("pond", "pond")])
def test_the_water_word_is_the_maps_water_kind(word: str, kind: str) -> None:
    interp, _parse = interpret(f"The target is the {word} near the Rookwood Gardens.")
    assert (interp.target_class, interp.target_subtype) == ("water", kind), interp


def test_the_lake_near_a_place_is_the_lake_not_the_pond_beside_it(gardens) -> None:
    text = "The target is the lake near the Rookwood Gardens."
    interp, parse = interpret(text)
    for seed in range(3):
        g = ground(interp, parse, gardens, seed=seed, instruction=text)
        assert g.candidates[0].object_id == "w:lake", g.candidates
        pond = next(c for c in g.candidates if c.object_id == "w:pond")
        assert g.candidates[0].score - pond.score > 0.08, g.candidates  # not a tie
        # the map settles lake against pond: no visual question about it
        reqs = ask(interp, tuple(g.anchors), tuple(g.candidates), gardens,
                   reasoner_id="r0")
        assert not any(" a lake?" in r.question for r in reqs), reqs


def test_the_other_still_water_kind_is_open_not_ruled_out(gardens) -> None:
    assert subtype_fact(gardens.get("w:lake"), "pond") == SUBTYPE_OPEN
    assert subtype_fact(gardens.get("w:pond"), "lake") == SUBTYPE_OPEN
