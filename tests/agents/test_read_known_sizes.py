"""A size against a thing of standard size is a figure in other units: "about as big as a
football pitch" is some 7,140 m2 (105 x 68 m), "the size of two tennis courts" about 520 m2.
Blind monaco-unseen-v6 002 (issue 11): "The Café de Paris gardens beside the casino, about as big
as a football pitch" read no size at all. Invented sentences and map."""

from __future__ import annotations

from shapely.geometry import box

from tests.agents.invented_maps import tagged, world
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.agents.reading.measures import area_bounds, read_area
from worlds_flow.sws.classify import classify_area
from worlds_flow.sws.state import StructuredWorldState

BIG = "osm:way/2"


def _map() -> StructuredWorldState:
    objs = [
        tagged("osm:way/1", box(-4, -4, 4, 4), classify_area, natural="water", water="pond"),
        tagged("osm:way/3", box(5, 5, 45, 45), classify_area, leisure="park"),  # 1600 m2
        tagged(BIG, box(-105, 5, -5, 75), classify_area, leisure="park"),  # 7000 m2
        tagged("osm:way/4", box(-40, -60, 40, -20), classify_area, leisure="park"),  # 3200 m2
    ]
    return world(objs, "knownsize01", origin=(43.73, 7.42))


def test_a_football_pitch_is_its_area() -> None:
    rest, bounds = read_area("A lawn by the lake, about as big as a football pitch.")
    assert rest == "A lawn by the lake."
    lo, hi = area_bounds(bounds or "")
    assert lo is not None and hi is not None and lo < 7140 < hi


def test_a_share_and_a_count_of_the_yardstick() -> None:
    lo, hi = area_bounds(read_area("A yard about half the size of a football pitch")[1] or "")
    assert lo is not None and hi is not None and lo < 3570 < hi < 7140
    lo, hi = area_bounds(read_area("A square, the size of two tennis courts.")[1] or "")
    assert lo is not None and hi is not None and lo < 522 < hi


def test_the_park_as_big_as_a_football_pitch() -> None:
    text = "The park beside the pond, about as big as a football pitch."
    interp, parse = interpret(text)
    assert interp.attributes.get("area")
    g = ground(interp, parse, _map(), seed=0, instruction=text)
    assert g.candidates[0].object_id == BIG, g.candidates
