""""In the churchyard of St X" is in X's land, as "the grounds of X" and "the gardens of X" are:
one anchor, the named place, holding the target. Read as a generic churchyard (any religious
land round about) and a place the target is only near, every tree within 60 m of the churchyard
passed alike and one outside it was committed. london-unseen-v17 003's class (issue 11).
Invented map and names."""

from __future__ import annotations

import pytest
from shapely.geometry import LineString, Point, box

from tests.agents.invented_maps import tagged, world
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.sws.classify import classify_area, classify_line, classify_point
from worlds_flow.sws.state import StructuredWorldState

INSIDE = "osm:node/1"


def _map() -> StructuredWorldState:
    objs = [
        tagged("osm:way/10", box(0, 0, 14, 14), classify_area, leisure="park",
               name="Churchyard of St. Olave Hartwell"),
        tagged(INSIDE, Point(7, 7), classify_point, natural="tree"),
        tagged("osm:node/2", Point(7, 30), classify_point, natural="tree"),
        tagged("osm:node/3", Point(30, 7), classify_point, natural="tree"),
        tagged("osm:node/4", Point(-16, 4), classify_point, natural="tree"),
        tagged("osm:way/11", box(20, -40, 60, -10), classify_area, landuse="religious"),
        tagged("osm:way/12", LineString([(-30, -4), (60, -4)]), classify_line,
               highway="pedestrian", name="Vestry Passage"),
    ]
    return world(objs, "olave01")


@pytest.mark.parametrize("text", [
    "In the churchyard of St Olave Hartwell, up off Vestry Passage -- there's just the one "
    "tree in it.",
    "the tree in the churchyard of St Olave Hartwell",
])
def test_the_churchyard_of_a_named_church_holds_the_target(text: str) -> None:
    interp, parse = interpret(text)
    assert interp.target_class == "tree"
    held = [a for a in interp.anchors if a.phrase.startswith("St Olave")]
    assert held and held[0].relation == "inside", interp.anchors
    assert not any(a.phrase == "churchyard" for a in interp.anchors), interp.anchors
    g = ground(interp, parse, _map(), seed=0, instruction=text)
    assert g.candidates[0].object_id == INSIDE, g.candidates
