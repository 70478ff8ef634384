"""Blind helsinki-unseen-v8 005 (issue 11): "Fabianinkatu, the Helsingin pörssi stock exchange
-- in the Pörssitalo.": a street's name heading the sentence, set off by a comma before an
article, says where the object is; the object named after it is the target. Read before, the
street was the target named first and its footway was committed. Invented sentences and map."""

from __future__ import annotations

import pytest
from shapely.geometry import LineString, Point, box

from tests.agents.invented_maps import tagged, world
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.sws.classify import classify_line, classify_point

HEADED = (
    ("Mill Lane, the Blue Anchor pub -- in the Corn Exchange.", "Blue Anchor pub"),
    ("Harlow Street, the Kessel Bourse stock exchange, inside the Old Hall.",
     "Kessel Bourse stock exchange"),
)


@pytest.mark.parametrize(("text", "name"), HEADED)
def test_the_object_after_the_street_heading_is_the_target(text: str, name: str) -> None:
    interp, _parse = interpret(text)
    assert interp.target_name == name, interp
    street = text.split(",")[0]
    assert street in {a.phrase for a in interp.anchors}, interp.anchors


def test_the_named_object_leads_not_the_street() -> None:
    """Before: the street, named first, led."""
    sws = world([
        tagged("w:lane", LineString([(0, 0), (300, 0)]), classify_line, highway="residential",
               name="Mill Lane"),
        tagged("w:hall", box(100, 5, 160, 45), building="yes", name="Corn Exchange"),
        tagged("n:pub", Point(130, 25), classify_point, amenity="pub", name="Blue Anchor"),
        tagged("n:cafe", Point(60, 10), classify_point, amenity="cafe", name="Mill Cafe"),
    ], "streetheading01")
    text = HEADED[0][0]
    interp, parse = interpret(text)
    for seed in range(3):
        g = ground(interp, parse, sws, seed=seed, instruction=text)
        assert g.candidates[0].object_id == "n:pub", g.candidates


def test_a_name_before_the_objects_noun_is_still_its_own() -> None:
    interp, _parse = interpret("Kessel Place, the paved square beside Old Hall.")
    assert interp.target_class == "plaza" and interp.target_name == "Kessel Place", interp
