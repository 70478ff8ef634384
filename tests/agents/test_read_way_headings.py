"""Issue 11 (munich-unseen-v10 003's class): a heading that says the way to go ("Up the clock
tower:") before a colon, then the object sought with a place of its own ("the viewpoint in the
Stadthaus"): the object after the colon is the target, not the heading's noun (before, "clock
tower" was read as the target building). Invented sentences and map."""

from __future__ import annotations

from shapely.geometry import Point, box

from tests.agents.grounding_views import lead_of
from tests.agents.invented_maps import tagged, world
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.sws.classify import classify_area, classify_point
from worlds_flow.sws.state import StructuredWorldState

LOOKOUT = "osm:node/3"


def _hall() -> StructuredWorldState:
    """The "Stadthaus" (a town hall) by "Marktplatz", a viewpoint inside the hall and a cafe."""
    objs = [
        tagged("osm:way/1", box(0, 0, 60, 40), classify_area, building="yes",
               amenity="townhall", name="Stadthaus"),
        tagged("osm:way/2", box(0, -60, 60, -5), classify_area, place="square",
               highway="pedestrian", area="yes", name="Marktplatz"),
        tagged(LOOKOUT, Point(30, 20), classify_point, tourism="viewpoint", name="Turmblick"),
        tagged("osm:node/4", Point(80, 10), classify_point, amenity="cafe", name="Kaffeeklatsch"),
    ]
    return world(objs, "stadt01")


def test_the_object_after_a_way_heading_is_sought() -> None:
    for text, target in (("Up the clock tower: the viewpoint in the Stadthaus, over Marktplatz.",
                          ("poi", "viewpoint")),
                         ("Down the old stairs: the cafe beside the Stadthaus.",
                          ("amenity", "cafe"))):
        interp, _p = interpret(text)
        assert (interp.target_class, interp.target_subtype) == target, text
        assert "Stadthaus" in [a.phrase for a in interp.anchors], text
    assert lead_of("Up the clock tower: the viewpoint in the Stadthaus, over Marktplatz.",
                   _hall()) == LOOKOUT


def test_a_heading_that_names_the_object_keeps_it() -> None:
    """No place after the colon: the heading's noun is still the object ("Up the hill: the
    tall tower" seeks the tower)."""
    interp, _p = interpret("Up the hill: the tall tower.")
    assert interp.target_class == "building"
