"""Issue 11 (vancouver-unseen-v9 012's class): a monument's form the map tags in monument=*
("a totem pole": historic=monument, monument=totem_pole) is a class word of the reading, the
poi of that form, so the node is a candidate; before, "totem pole" was no object word and the
street named after it was the target. Invented sentences and map."""

from __future__ import annotations

from shapely.geometry import LineString, Point, box

from tests.agents.grounding_views import lead_of
from tests.agents.invented_maps import tagged, world
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.sws.classify import classify_area, classify_line, classify_point
from worlds_flow.sws.state import StructuredWorldState

POLE = "osm:node/5"


def _park() -> StructuredWorldState:
    """"Larkin Park" with a totem pole, a statue and a drinking fountain in it (named: the map
    keeps named nodes only), "Quill Avenue" past it."""
    objs = [
        tagged("osm:way/1", box(0, 0, 200, 200), classify_area, leisure="park",
               name="Larkin Park"),
        tagged("osm:way/2", LineString([(-50, -10), (300, -10)]), classify_line,
               highway="residential", name="Quill Avenue"),
        tagged("osm:node/3", Point(40, 30), classify_point, historic="memorial",
               memorial="statue", name="Ada Voss"),
        tagged("osm:node/4", Point(60, 20), classify_point, amenity="drinking_water",
               name="Larkin Fountain"),
        tagged(POLE, Point(150, 20), classify_point, historic="monument",
               monument="totem_pole", height="60 ft",
               name="Centennial Crest"),
    ]
    return world(objs, "larkin01", origin=(49.27, -123.07))


def test_a_totem_pole_is_read_as_its_monument_form() -> None:
    interp, _p = interpret("That sixty-foot totem pole in Larkin Park, near Quill Avenue.")
    assert (interp.target_class, interp.target_subtype) == ("poi", "totem_pole")


def test_the_totem_pole_in_the_park_is_the_candidate() -> None:
    for text in ("That sixty-foot totem pole in Larkin Park, near Quill Avenue.",
                 "the totem pole inside Larkin Park"):
        assert lead_of(text, _park()) == POLE, text
