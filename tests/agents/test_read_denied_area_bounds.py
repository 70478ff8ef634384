"""A denied bound on an area ("none over 300 m2", "none of them bigger than", "not under a
hectare") bounds it from the other side: blind munich-unseen-v7 012 (issue 11) read "four
small patches of park, none over 300 m2. The largest of the four." as at least 300 m2, so the
largest of every big park near the memorial was taken, not the largest of the four small ones.
Invented sentences and map."""

from __future__ import annotations

import pytest
from shapely.geometry import Point, box

from tests.agents.invented_maps import tagged, world
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.agents.reading.measures import area_bounds, read_area
from worlds_flow.sws.classify import classify_point


@pytest.mark.parametrize(("text", "lo", "hi"), [
    ("three ponds, none over 200 m2", None, 200.0),
    ("five lawns, none of them bigger than 400 square metres", None, 400.0),
    ("a meadow, not under a hectare", 10000.0, None),
    ("two yards, neither over 150 sqm", None, 150.0),
    ("a small hut, not much over 100 m2", 100.0, 130.0),  # a close bound, not denied
    ("a pond, not more than 200 m2", None, 200.0),
])
def test_a_denied_bound_holds_the_other_side(text: str, lo, hi) -> None:
    _rest, bounds = read_area(text)
    assert bounds is not None
    got_lo, got_hi = area_bounds(bounds)
    assert got_lo == pytest.approx(lo) if lo is not None else got_lo is None
    assert got_hi == pytest.approx(hi) if hi is not None else got_hi is None


def test_the_largest_of_a_group_bounded_by_a_denied_area() -> None:
    objs = [
        tagged("osm:node/1", Point(100, 100), classify_point, historic="memorial",
               name="Ehrenmal"),
        tagged("osm:way/10", box(110, 100, 126, 116), leisure="park"),  # 256 m2
        tagged("osm:way/11", box(80, 100, 95, 115), leisure="park"),  # 225 m2
        tagged("osm:way/12", box(100, 80, 106, 86), leisure="park"),  # 36 m2
        tagged("osm:way/13", box(100, 120, 107, 126), leisure="park"),  # 42 m2
        tagged("osm:way/20", box(130, 130, 180, 180), leisure="park"),  # 2500 m2
        tagged("osm:way/21", box(40, 40, 90, 90), leisure="park"),  # 2500 m2
    ]
    sws = world(objs, "ehrenmal1", origin=(48.1, 11.6))
    text = ("Around the Ehrenmal there are four small patches of park, none over 300 m2. "
            "The largest of the four.")
    interp, parse = interpret(text)
    g = ground(interp, parse, sws, seed=0, instruction=text)
    assert g.candidates and g.candidates[0].object_id == "osm:way/10", g.candidates
