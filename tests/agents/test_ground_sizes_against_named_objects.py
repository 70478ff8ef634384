"""A size stated against a named object of another class (issue 11, munich-unseen-v4 010 "the
biggest park near the Nornenbrunnen fountain, a bit larger than Max-Joseph-Platz"): the named
object is found by its name, its mapped area read, and the comparison applied to the target's
candidates ("a bit larger": a band above). Invented sentences on an invented map."""

from __future__ import annotations

import pytest
from shapely.geometry import LineString, Point, box

from tests.agents.invented_maps import building, mapped, world
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.sws.state import StructuredWorldState


@pytest.fixture(scope="module")
def town() -> StructuredWorldState:
    """The fountain 'Alderbrunnen' with three parks at it (1225 m², 4020 m², 16900 m²); the
    square 'Lindenplatz' (3300 m²) and the street of that name 600 m off; the church 'St. Veit'
    (1200 m²) 900 m off."""
    objs = [
        mapped("n:fountain", Point(0, 0), {"amenity": "fountain", "name": "Alderbrunnen"}),
        mapped("w:small", box(-40, 5, -5, 40), {"leisure": "park"}),
        mapped("w:mid", box(5, 5, 65, 72), {"leisure": "park"}),
        mapped("w:big", box(-65, -135, 65, -5), {"leisure": "park"}),
        mapped("w:linden", box(600, 0, 660, 55), {"highway": "pedestrian", "area": "yes",
                                                  "place": "square", "name": "Lindenplatz"}),
        mapped("w:linden-street", LineString([(600, -10), (700, -10)]),
               {"highway": "residential", "name": "Lindenplatz"}),
        building("w:veit", box(900, 0, 940, 30), "church",
                 tags={"amenity": "place_of_worship", "religion": "christian"}, name="St. Veit"),
    ]
    return world(objs, "yardstick01", origin=(48.1, 11.6))


@pytest.mark.parametrize(("said", "share"), [
    ("a bit larger than Lindenplatz", "1..1.3 x Lindenplatz"),
    ("slightly bigger than the Lindenplatz", "1..1.3 x Lindenplatz"),
    ("larger than Lindenplatz", "1.. x Lindenplatz"),
    ("a bit smaller than Lindenplatz", "0.7..1 x Lindenplatz"),
    ("smaller than Lindenplatz", "..1 x Lindenplatz"),
    ("about the size of St. Veit", "0.7..1.3 x St. Veit"),
    ("half the size of Lindenplatz", "0.35..0.65 x Lindenplatz"),
    ("twice as big as Lindenplatz", "1.4..2.6 x Lindenplatz"),
    ("no larger than Lindenplatz", "..1 x Lindenplatz"),  # the other bound
])
def test_a_size_against_a_named_object_is_a_share_of_its_area(said: str, share: str) -> None:
    """Before: the comparison was read as nothing (the named object only dropped as no
    anchor)."""
    interp, _parse = interpret(f"the park near the Alderbrunnen fountain, {said}")
    assert interp.attributes.get("area_against") == share, interp.attributes
    assert [a.phrase for a in interp.anchors] == ["Alderbrunnen"], interp.anchors


@pytest.mark.parametrize("said", ["taller than St. Veit", "no taller than St. Veit"])
def test_no_share_is_read_where_no_size_is_stated(said: str) -> None:
    interp, _parse = interpret(f"the park near the Alderbrunnen fountain, {said}")
    assert "area_against" not in interp.attributes, interp.attributes


def test_an_area_in_figures_is_the_size_read() -> None:
    """The figures give the size; the comparison is kept, so the yardstick is no candidate
    (`test_helsinki_v5_classes`), and grounding asks the figures' area."""
    text = "the park near the Alderbrunnen fountain, about 3,600 m2, a bit larger than Lindenplatz"
    interp, _parse = interpret(text)
    assert interp.attributes.get("area") == "2520..4680", interp.attributes
    assert interp.attributes.get("area_against") == "1..1.3 x Lindenplatz", interp.attributes


@pytest.mark.parametrize(("text", "want"), [
    ("the biggest park near the Alderbrunnen fountain, a bit larger than Lindenplatz", "w:mid"),
    ("the biggest park near the Alderbrunnen fountain, smaller than Lindenplatz", "w:small"),
    ("the park by the Alderbrunnen fountain, about the size of St. Veit", "w:small"),
    ("the park by the Alderbrunnen fountain, a bit larger than Lindenplatz", "w:mid"),
])
def test_the_park_of_the_size_stated_against_the_named_object_leads(town, text: str,
                                                                     want: str) -> None:
    """Before: "the biggest park" led with the 16900 m² park, the size against Lindenplatz
    (3300 m², a square, not a park) unread."""
    interp, parse = interpret(text)
    for seed in range(3):
        g = ground(interp, parse, town, seed=seed, instruction=text)
        assert g.candidates[0].object_id == want, g.candidates


def test_the_yardstick_is_the_named_outline_not_its_street(town) -> None:
    text = "the park by the Alderbrunnen fountain, a bit larger than Lindenplatz"
    interp, parse = interpret(text)
    g = ground(interp, parse, town, seed=0, instruction=text)
    assert g.area == "3300..4290", g.area
    assert "w:linden" not in [c.object_id for c in g.candidates]


def test_a_yardstick_the_map_lacks_asks_no_area(town) -> None:
    text = "the park by the Alderbrunnen fountain, a bit larger than Kastanienplatz"
    interp, parse = interpret(text)
    g = ground(interp, parse, town, seed=0, instruction=text)
    assert g.area is None and g.candidates, g
