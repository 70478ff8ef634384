"""Reading and grounding classes of issue 11 found by blind munich-unseen-v4. Invented sentences
on an invented map, one rule per test:

- a name written right after the sought object's noun ("the church St. X") is its own name;
- a verb of going after a name ("From X head south") ends the name;
- a garage or parking said underground is a car park (parking=underground), not a building;
- "the surface lot closest to X" ranks every lot of that kind, not only those within the radius;
- a point just outside an area's outline is not ruled out of it ("the fountain in the park");
- "between X and Y, the closer of the two to X" ranks the ones between by their gap to X.
"""

from __future__ import annotations

import pytest
from shapely.geometry import Point, box

from tests.agents.invented_maps import building, mapped
from worlds_flow.agents.geometry import check_relation
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret, parse_instruction
from worlds_flow.geo import LocalFrame
from worlds_flow.records import Outcome
from worlds_flow.sws.prior import PriorLayer
from worlds_flow.sws.state import StructuredWorldState


@pytest.fixture(scope="module")
def town() -> StructuredWorldState:
    """The church 'St. Lorenz am Graben' with the church 'Heilig Kreuz' 30 m east of it; the
    square 'Rosenplatz' with a garage building 20 m north and an underground car park node 15 m
    south; the church 'Marktkirche' 1 km off, a multi-storey car park 60 m from it and surface lots
    200 m and 320 m from it."""
    church = {"amenity": "place_of_worship", "religion": "christian"}
    objs = [
        building("w:lorenz", box(0, 0, 30, 20), "church", tags={**church},
                 name="St. Lorenz am Graben"),
        building("w:kreuz", box(60, 0, 90, 20), "church", tags={**church}, name="Heilig Kreuz"),
        mapped("w:rosen", box(0, 300, 60, 360), {"highway": "pedestrian", "area": "yes",
                                                 "place": "square", "name": "Rosenplatz"}),
        building("w:garage", box(0, 380, 20, 390), "garage"),
        mapped("n:under", Point(30, 285), {"amenity": "parking", "parking": "underground"}),
        building("w:markt", box(1000, 0, 1040, 30), "church", tags={**church},
                 name="Marktkirche"),
        mapped("n:deck", Point(1100, 0), {"amenity": "parking", "parking": "multi-storey"}),
        mapped("w:lot1", box(1240, 0, 1260, 10), {"amenity": "parking", "parking": "surface"}),
        mapped("w:lot2", box(1360, 0, 1380, 10), {"amenity": "parking", "parking": "surface"}),
    ]
    return StructuredWorldState(PriorLayer.from_objects(
        objs, LocalFrame(48.1, 11.5), source="memory:munich-v4", content_hash="munichv4a01"))


def _leads(sws: StructuredWorldState, text: str) -> list[str]:
    interp, parse = interpret(text)
    return [ground(interp, parse, sws, seed=s, instruction=text).candidates[0].object_id
            for s in range(3)]


def test_a_name_right_after_the_sought_noun_is_its_own(town: StructuredWorldState) -> None:
    """Before: "the church St. Lorenz am Graben" read the name as a place near the church, so
    the named church was an anchor only and the church beside it the one sought."""
    text = "go to the church St. Lorenz am Graben"
    assert parse_instruction(text).target_name == "St. Lorenz am Graben"
    assert _leads(town, text) == ["w:lorenz"] * 3


def test_a_verb_of_going_ends_the_name_before_it() -> None:
    """Before: "From Lindenstraße head south" read one name "Lindenstraße head" (an unknown
    lower-case word continues a name), so the street did not resolve and "south" was lost."""
    p = parse_instruction("From Lindenstraße head south to the church Marienkirche St. Clara.")
    assert [(a.phrase, a.relation) for a in p.anchors][0] == ("Lindenstraße", "south_of")
    assert p.target_name == "Marienkirche St. Clara"


@pytest.mark.parametrize("text", ["the underground garage near Rosenplatz",
                                  "Find the underground parking by Rosenplatz."])
def test_an_underground_garage_is_a_car_park(town: StructuredWorldState, text: str) -> None:
    """Before: "underground garage" read a garage building (building=garage), so the
    underground car park by the square was never a candidate."""
    interp, _ = interpret(text)
    assert (interp.target_class, interp.target_subtype) == ("parking", "underground")
    assert _leads(town, text) == ["n:under"] * 3


def test_the_closest_of_a_kind_is_sought_beyond_the_radius(town: StructuredWorldState) -> None:
    """Before: only lots within the 120 m radius of the church were ranked; none of them is a
    surface lot, so the closest surface lot (200 m off) was never a candidate."""
    text = "Find the surface parking lot that is closest to the Marktkirche."
    assert _leads(town, text) == ["w:lot1"] * 3


def test_the_closest_within_the_radius_asks_for_no_far_ones(town: StructuredWorldState) -> None:
    """Before: the nearest few of the kind joined however far even with one of that kind within
    the radius (munich-unseen-v4 014: 7 trees asked about instead of 1)."""
    text = "Find the car park closest to the Marktkirche."
    interp, parse = interpret(text)
    g = ground(interp, parse, town, seed=0, instruction=text)
    assert [c.object_id for c in g.candidates] == ["n:deck"]


def test_a_point_just_outside_an_areas_outline_is_not_ruled_out_of_it() -> None:
    """Before: a fountain's node mapped 8 m outside the park it stands in failed "inside the
    park" outright, and the Judge passed over the named fountain for an unnamed basin."""
    park = mapped("w:park", box(0, 0, 60, 60), {"leisure": "park"})
    edge = mapped("n:edge", Point(68, 30), {"amenity": "fountain"})
    far = mapped("n:far", Point(100, 30), {"amenity": "fountain"})
    assert check_relation(edge, [park], "inside")[0] is Outcome.UNKNOWN
    assert check_relation(far, [park], "inside")[0] is Outcome.FAIL


@pytest.fixture(scope="module")
def market() -> StructuredWorldState:
    """The market square 'Krautmarkt' (120 x 60 m) holding the fountains 'Apfelbrunnen' (10, 30)
    and 'Birnenbrunnen' (110, 30), two unnamed fountains between them, at (40, 42) (12 m off the
    line) and (75, 32) (2 m off it), and one at (10, 50), beside the Apfelbrunnen only."""
    fountain = {"amenity": "fountain"}
    objs = [mapped("w:markt", box(0, 0, 120, 60), {"highway": "pedestrian", "area": "yes",
                                                   "place": "square", "name": "Krautmarkt"}),
            mapped("n:apfel", Point(10, 30), {**fountain, "name": "Apfelbrunnen"}),
            mapped("n:birne", Point(110, 30), {**fountain, "name": "Birnenbrunnen"}),
            mapped("n:near", Point(40, 42), fountain),
            mapped("n:mid", Point(75, 32), fountain),
            mapped("n:side", Point(10, 50), fountain)]
    return StructuredWorldState(PriorLayer.from_objects(
        objs, LocalFrame(48.1, 11.5), source="memory:krautmarkt", content_hash="krautmarkt01"))


def test_the_closer_of_the_two_ranks_the_ones_between(market: StructuredWorldState) -> None:
    """Before: "the closer of the two to the Apfelbrunnen" read no pick (a comparative standing
    as the noun); and once read, the place said again was no anchor index, and the pick
    measured from it dropped the "between" it is said with."""
    text = ("The Krautmarkt has five fountains; go to the one between the Apfelbrunnen and the "
            "Birnenbrunnen, the closer of the two to the Apfelbrunnen.")
    interp, _ = interpret(text)
    assert interp.superlative is not None and interp.superlative.kind == "closest_to"
    assert interp.anchors[interp.superlative.anchor or 0].phrase == "Apfelbrunnen"
    assert _leads(market, text) == ["n:near"] * 3
