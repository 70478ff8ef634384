"""A distance bound said of an anchor (issue 11, london-unseen-v8 015/016 "Three paved pedestrian
areas lie within about 30 m of Beech Gardens"): "within about N m of X" is near X with that
reach, in the candidates' facts and in the check asked, not the usual 60 m. Invented sentences
on an invented map."""

from __future__ import annotations

import pytest
from shapely.geometry import box

from tests.agents.invented_maps import building, mapped, world
from worlds_flow.agents.geometric_requests import parse_geo
from worlds_flow.agents.heuristic_ask import ask
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.sws.state import StructuredWorldState


@pytest.fixture(scope="module")
def town() -> StructuredWorldState:
    """The church 'St. Veit'; lawns 8 m (300 m²), 20 m (600 m²) and 48 m (2000 m²) east of it."""
    grass = {"landuse": "grass"}
    objs = [
        building("w:veit", box(0, 0, 40, 30), "church",
                 tags={"amenity": "place_of_worship", "religion": "christian"}, name="St. Veit"),
        mapped("w:near", box(48, 0, 63, 20), grass),
        mapped("w:mid", box(60, 30, 90, 50), grass),
        mapped("w:far", box(88, -20, 128, 30), grass),
    ]
    return world(objs, "reach01", origin=(48.1, 11.6))


@pytest.mark.parametrize(("text", "phrase", "metres"), [
    ("the lawn within about 30 m of St. Veit", "St. Veit", 30.0),
    ("the bench within 25 metres of the fountain", "fountain", 25.0),
    ("the tree within 40m of the Rathaus", "Rathaus", 40.0),
])
def test_within_n_metres_of_x_is_near_x_with_that_reach(text: str, phrase: str,
                                                        metres: float) -> None:
    """Before: the metres were no part of the reading ("within 25 metres of the fountain" even
    lost its anchor)."""
    interp, _parse = interpret(text)
    assert [(a.phrase, a.relation, a.within_m) for a in interp.anchors] == [
        (phrase, "near", metres)], interp.anchors


def test_within_a_place_is_still_inside_it() -> None:
    interp, _parse = interpret("the shop within the Rathaus")
    assert [(a.relation, a.within_m) for a in interp.anchors] == [("inside", None)]


def test_the_largest_within_the_reach_is_sought(town) -> None:
    """Before: the 2000 m² lawn 48 m off was near St. Veit (60 m) and the largest."""
    text = "Go to the largest lawn within about 30 m of St. Veit."
    interp, parse = interpret(text)
    for seed in range(3):
        g = ground(interp, parse, town, seed=seed, instruction=text)
        assert g.candidates[0].object_id == "w:mid", g.candidates


def test_the_reach_is_the_check_asked(town) -> None:
    text = "the lawn within about 30 m of St. Veit"
    interp, parse = interpret(text)
    g = ground(interp, parse, town, seed=0, instruction=text)
    asked = [parse_geo(r.question) for r in ask(interp, tuple(g.anchors), tuple(g.candidates),
                                                  town, reasoner_id="r0")]
    assert ("near", ("w:veit",), 30.0) in asked, asked
