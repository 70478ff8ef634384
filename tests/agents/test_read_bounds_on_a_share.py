"""A bound said before a share of a yardstick ("a bit over twice the size of X", "just under half
the size of X", "well over twice", "not even a third the size of X") shifts the share's band the
way it shifts a figure's ("a bit over 300 m2" is 300..390, "over 300 m2" 300..): before, the
bound was dropped and the share read as "about twice" (1.4..2.6), so a park 1.9 times X's size
passed "a bit over twice". Issue 11. Invented sentences on an invented map."""

from __future__ import annotations

import pytest
from shapely.geometry import Point, box

from tests.agents.invented_maps import mapped, world
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret


@pytest.mark.parametrize(("said", "share"), [
    ("a bit over twice the size of Lindenplatz", "2..2.6 x Lindenplatz"),
    ("slightly more than twice as big as Lindenplatz", "2..2.6 x Lindenplatz"),
    ("well over twice the size of Lindenplatz", "2.. x Lindenplatz"),
    ("more than three times the size of Lindenplatz", "3.. x Lindenplatz"),
    ("just under half the size of Lindenplatz", "0.35..0.5 x Lindenplatz"),
    ("not even a third the size of Lindenplatz", "..0.333 x Lindenplatz"),
    ("about twice the size of Lindenplatz", "1.4..2.6 x Lindenplatz"),  # (as before)
])
def test_a_bound_before_a_share_shifts_its_band(said: str, share: str) -> None:
    interp, _parse = interpret(f"the park near the Alderbrunnen fountain, {said}")
    assert interp.attributes.get("area_against") == share, interp.attributes


@pytest.mark.parametrize(("said", "area"), [
    ("a bit over twice the size of a football pitch", "14280..18564"),
    ("not even half the size of a football pitch", "..3570"),
    ("about the size of a football pitch", "4998..9282"),  # (as before)
])
def test_a_bound_before_a_share_of_a_known_size_shifts_its_band(said: str, area: str) -> None:
    interp, _parse = interpret(f"the park near the Alderbrunnen fountain, {said}")
    assert interp.attributes.get("area") == area, interp.attributes


def test_the_park_a_bit_over_twice_the_size_leads() -> None:
    """The fountain 'Alderbrunnen' with two parks at it, 1.9 and 2.4 times the square
    'Lindenplatz' (3300 m², 600 m off). Before: both passed "about twice" and the one nearer
    2.0 (1.9 times, under twice) led."""
    objs = [mapped("n:fountain", Point(0, 0), {"amenity": "fountain", "name": "Alderbrunnen"}),
            mapped("w:under", box(5, 5, 71, 100), {"leisure": "park"}),  # 6270 m²
            mapped("w:over", box(-85, -5, -5, -104), {"leisure": "park"}),  # 7920 m²
            mapped("w:linden", box(600, 0, 660, 55), {"highway": "pedestrian", "area": "yes",
                                                      "place": "square", "name": "Lindenplatz"})]
    town = world(objs, "share01", origin=(48.1, 11.6))
    text = "the park by the Alderbrunnen fountain, a bit over twice the size of Lindenplatz"
    interp, parse = interpret(text)
    leads = {ground(interp, parse, town, seed=s, instruction=text).candidates[0].object_id
             for s in range(3)}
    assert leads == {"w:over"}, leads
