"""'the flagpole' / 'the flag pole' is a structure the map holds as man_made=flagpole (the loader
keeps the unnamed ones as landmark points since eaf6e9b). Before, the reader had no such word,
so the sought object had no class and the named anchor beside it was taken for the target.
Issue 11 (fixl42b's leftover). Invented map."""

from __future__ import annotations

import pytest
from shapely.geometry import Point, box

from tests.agents.invented_maps import tagged, world
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.sws.classify import classify_area, classify_point

POLE = "osm:node/4"


@pytest.mark.parametrize("text", ["the flagpole in front of Carver Hall",
                                  "The flag pole in Carver Square.",
                                  "a flagstaff by Carver Hall, in the square"])
def test_a_flagpole_is_sought_among_the_flagpoles(text: str) -> None:
    sws = world([
        tagged("osm:way/2", box(0, 0, 80, 80), classify_area, place="square",
               highway="pedestrian", area="yes", name="Carver Square"),
        tagged("osm:node/3", Point(40, 40), classify_point, man_made="obelisk"),
        tagged(POLE, Point(70, 70), classify_point, man_made="flagpole"),
        tagged("osm:way/5", box(85, 60, 125, 100), classify_area, building="yes",
               name="Carver Hall"),
    ], "flagpole1")
    interp, parse = interpret(text)
    g = ground(interp, parse, sws, seed=0, instruction=text)
    assert (parse.target_class, parse.target_subtype) == ("landuse", "flagpole"), parse
    assert g.candidates and g.candidates[0].object_id == POLE, g.candidates
