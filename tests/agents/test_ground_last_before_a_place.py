"""Blind porto-unseen-v7 011 (issue 11): "The last tree along A before you reach the B": walking
A, the tree met last before B is the one nearest B, a pick among the trees along A (a distance
superlative), not a plain "near B" that every tree by B passes alike (the tree nearest the
street's line won). Invented sentences and map."""

from __future__ import annotations

import pytest
from shapely.geometry import LineString, Point, box

from tests.agents.invented_maps import tagged, world
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.sws.classify import classify_area, classify_line, classify_point

SAID = ("The last tree along Orchard Road before you reach the Tanners Square.",
        "The final tree on Orchard Road before the Tanners Square.")


@pytest.fixture(scope="module")
def street():
    """Orchard Road running east into Tanners Square (x 100-140); trees along its south side
    at x 40 ... 88, the one at x 88 (12 m short of the square) standing 9 m off the street's
    line, the others 1-3 m."""
    objs = [
        tagged("osm:way/1", LineString([(-50, 0), (100, 0)]), classify_line, name="Orchard Road",
               highway="residential"),
        tagged("osm:way/2", box(100, -30, 140, 30), classify_area, name="Tanners Square",
               place="square", highway="pedestrian", area="yes"),
        tagged("osm:node/10", Point(40, -1), classify_point, natural="tree"),
        tagged("osm:node/11", Point(55, -2), classify_point, natural="tree"),
        tagged("osm:node/12", Point(70, -1), classify_point, natural="tree"),
        tagged("osm:node/13", Point(80, -3), classify_point, natural="tree"),
        tagged("osm:node/14", Point(88, -9), classify_point, natural="tree"),
    ]
    return world(objs, "lastbefore1")


@pytest.mark.parametrize("text", SAID)
def test_the_last_one_before_the_place_is_the_one_nearest_it(street, text: str) -> None:
    interp, parse = interpret(text)
    assert interp.superlative is not None and interp.superlative.kind == "closest_to"
    assert interp.superlative.anchor is not None
    assert interp.anchors[interp.superlative.anchor].phrase == "Tanners Square"
    g = ground(interp, parse, street, seed=0, instruction=text)
    assert g.candidates[0].object_id == "osm:node/14", g.candidates


def test_a_plain_before_places_no_pick() -> None:
    """Without "last", "the tree before the square" is only near it: no superlative."""
    interp, _parse = interpret("The tree on Orchard Road before the Tanners Square.")
    assert interp.superlative is None
