"""A possessive owner opening the description before a compound noun ("Harlow's birthplace
plaque, ...", "Quennell's old home plaque"): the owner is a person's name, not the first modifier
of a listing's noun phrase ("Charming detached family home"), so it stays the name the grounding
matches. london-unseen-v17 001's class (issue 11): the owner was dropped and a look-alike
plaque round the corner was committed. Invented map and names."""

from __future__ import annotations

import pytest
from shapely.geometry import LineString, Point

from tests.agents.invented_maps import tagged, world
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.sws.classify import classify_line, classify_point
from worlds_flow.sws.state import StructuredWorldState

HARLOW = "osm:node/1"


def _map() -> StructuredWorldState:
    objs = [
        tagged(HARLOW, Point(60, 12), classify_point, historic="memorial",
               memorial="blue_plaque", name="Dame Edith Harlow"),
        tagged("osm:node/2", Point(40, 6), classify_point, historic="memorial",
               memorial="plaque", name="The Lantern Press"),
        tagged("osm:way/3", LineString([(0, 0), (300, 0)]), classify_line,
               highway="primary", name="Tallow Street"),
        tagged("osm:way/4", LineString([(45, 0), (45, 80)]), classify_line,
               highway="residential", name="Wicker Court"),
    ]
    return world(objs, "harlow02")


@pytest.mark.parametrize("text", [
    "Harlow's birthplace plaque, just off Tallow Street in Wicker Court.",
    "Harlow's old family home plaque, on Wicker Court",
])
def test_an_opening_owner_before_a_compound_noun_is_a_name(text: str) -> None:
    interp, parse = interpret(text)
    assert interp.target_class == "poi" and interp.target_subtype == "memorial"
    names = [interp.target_name or "", *(a.phrase for a in interp.anchors)]
    assert any(n.startswith("Harlow") for n in names), names
    g = ground(interp, parse, _map(), seed=0, instruction=text)
    assert g.candidates[0].object_id == HARLOW, g.candidates


def test_an_opening_describing_word_is_still_no_name() -> None:
    """"Charming detached family home": the opening capital is a modifier, as before."""
    interp, _parse = interpret("Charming detached family home on Wicker Court")
    assert interp.target_name is None
    assert all(not a.phrase.startswith("Charming") for a in interp.anchors)
