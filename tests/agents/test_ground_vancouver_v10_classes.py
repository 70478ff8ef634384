"""Reading and grounding classes of issue 11 found by blind vancouver-unseen-v10. Invented
sentences on an invented map, one rule per test:

- "at Alder & Birch" / "at Alder and Birch": a corner said by two bare street names is the corner
  of those streets (the roads that meet), not a place named "Alder & Birch" nor a building
  called Birch Square;
- "fernwood park at ...": a description that opens in lower case with a place's name (the
  writer capitalises nothing at the start, later names are capitalised) names its target;
- "off of W Linden St", "E 12th Ave": a street written with a compass letter and a short street
  type, without periods, is the street the map spells in full (West Linden Street), not an
  object whose address is written so;
- "Actually it's the smaller one of the two.": a stance adverb opening a sentence hides no pick
  among the target's namesakes.
"""

from __future__ import annotations

import pytest
from shapely.geometry import LineString, box

from tests.agents.invented_maps import building, mapped, world
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.sws.state import StructuredWorldState


@pytest.fixture(scope="module")
def corner() -> StructuredWorldState:
    """Alder Street and Birch Street cross at (0, 0); Birch Square (a building) 400 m off; two
    surface lots at the corner (2,500 and 2,025 m2) and a larger one 300 m away; two parks of one
    size at the corner (Fernwood Park, Spruce Park); West Linden Street with the Linden Urban
    Garden and another garden plot along it, an office whose address is "W. Linden St."; East
    12th Avenue and E 8th Avenue; two plots named Maple Garden on Alder Street (1,200 and 1,600
    m2)."""
    road = {"highway": "residential"}
    objs = [
        mapped("w:alder", LineString([(-400, 0), (400, 0)]), {**road, "name": "Alder Street"}),
        mapped("w:birch", LineString([(0, -400), (0, 400)]), {**road, "name": "Birch Street"}),
        building("w:square", box(300, 300, 340, 340), "commercial", name="Birch Square"),
        mapped("w:lot_big", box(10, 10, 60, 60), {"amenity": "parking", "parking": "surface"}),
        mapped("w:lot_small", box(65, 10, 110, 55), {"amenity": "parking", "parking": "surface"}),
        mapped("w:lot_far", box(250, -300, 350, -200),
               {"amenity": "parking", "parking": "surface"}),
        mapped("w:fernwood", box(-60, 10, -10, 50), {"leisure": "park", "name": "Fernwood Park"}),
        mapped("w:spruce", box(10, -60, 60, -20), {"leisure": "park", "name": "Spruce Park"}),
        mapped("w:linden", LineString([(-400, 600), (400, 600)]),
               {**road, "name": "West Linden Street"}),
        mapped("w:urban", box(0, 605, 50, 650),
               {"landuse": "allotments", "name": "Linden Urban Garden"}),
        mapped("w:plots", box(200, 605, 250, 650), {"landuse": "allotments"}),
        building("w:office", box(-300, -300, -260, -260), "commercial",
                 **{"name": "Linden Tower", "addr:street": "W. Linden St."}),
        mapped("w:e12", LineString([(-400, 900), (400, 900)]),
               {**road, "name": "East 12th Avenue"}),
        mapped("w:e8", LineString([(-400, 1200), (400, 1200)]), {**road, "name": "E 8th Avenue"}),
        mapped("w:kiosk12", box(100, 905, 106, 911), {"building": "kiosk"}),
        mapped("w:kiosk8", box(100, 1205, 106, 1211), {"building": "kiosk"}),
        mapped("w:maple_small", box(-200, 5, -170, 45),
               {"landuse": "allotments", "name": "Maple Garden"}),
        mapped("w:maple_big", box(-160, 5, -120, 45),
               {"landuse": "allotments", "name": "Maple Garden"}),
    ]
    return world(objs, "vancouver-v10-corner")


def _leads(sws: StructuredWorldState, text: str) -> list[str]:
    interp, parse = interpret(text)
    return [ground(interp, parse, sws, seed=s, instruction=text).candidates[0].object_id
            for s in range(3)]


@pytest.mark.parametrize("text", [
    "two lots at Alder & Birch -- the bigger one",
    "two lots at Alder and Birch, the bigger one",
])
def test_a_corner_said_by_two_bare_street_names(corner: StructuredWorldState, text: str) -> None:
    """Before: "Alder & Birch" was one name (no object is called so: the lot was sought by
    whatever "Birch" fuzzily named), and "at Alder and Birch" two places merely near; the
    larger lot 300 m off won the superlative (vancouver v10 009, 016)."""
    interp, _ = interpret(text)
    corners = [(a.phrase, a.relation) for a in interp.anchors]
    assert ("Alder", "at_corner_of") in corners, interp
    assert _leads(corner, text) == ["w:lot_big"] * 3


def test_a_pair_said_after_a_corner_of_one_of_its_streets() -> None:
    """Before: "between Birch St and Cedar St" after the corner "at Alder and Birch" was taken
    for Birch said again and dropped, its Cedar Street lost (vancouver v10 014)."""
    interp, _ = interpret("the pocket park at Alder and Birch, between Birch St and Cedar St")
    assert ("Birch St", "between") in [(a.phrase, a.relation) for a in interp.anchors], interp


@pytest.mark.parametrize("text", [
    "at Marks & Spencer Oxford Street, the blue door",  # a name goes on: no corner
    "the cafe at The Rose and Crown",  # an article: a name of its own
])
def test_no_corner_without_two_bare_street_names(text: str) -> None:
    """Guard: a name that goes on, or an article, makes no corner."""
    interp, _ = interpret(text)
    assert all(a.relation != "at_corner_of" for a in interp.anchors), interp


def test_a_lower_case_name_opening_a_description(corner: StructuredWorldState) -> None:
    """Before: with capitals later in the text, the opening "fernwood park" was no name (only a
    text wholly in lower case had its lower-case names read), so the two parks at the corner
    tied and the seed picked (vancouver v10 016, 001)."""
    text = "fernwood park at Alder and Birch, about 2,000 m2"
    assert _leads(corner, text) == ["w:fernwood"] * 3
    text = "linden urban garden, the community garden off of West Linden Street"
    interp, _ = interpret(text)
    assert (interp.target_class, interp.target_subtype) == ("landuse", "allotments"), interp
    assert _leads(corner, text) == ["w:urban"] * 3


def test_a_sport_before_a_pitch_noun_opening_a_description_is_no_name() -> None:
    """Guard: "korfball court" opening a lower-case description is a court for that sport, no
    court named Korfball (heldout32 24's "netball court ... in the grounds of X")."""
    interp, _ = interpret("korfball court (or tennis, hard to say) in the grounds of Elm School")
    assert (interp.target_class, interp.target_name) == ("pitch", None), interp


@pytest.mark.parametrize(("text", "street", "lead"), [
    ("the community garden off of W Linden St", "w:linden", "w:urban"),
    ("the kiosk on E 12th Ave", "w:e12", "w:kiosk12"),
])
def test_a_street_with_compass_letter_and_short_type(corner: StructuredWorldState, text: str,
                                                     street: str, lead: str) -> None:
    """Before: "W Linden St" matched the office whose address is written "W. Linden St." and
    "E 12th Ave" the E 8th Avenue (fuzzy), not the street the map spells in full (vancouver
    v10 001, 007)."""
    interp, parse = interpret(text)
    g = ground(interp, parse, corner, seed=0, instruction=text)
    assert g.anchors[0].object_ids[:1] == (street,), g.anchors
    assert _leads(corner, text) == [lead] * 3


@pytest.mark.parametrize("opener", ["Actually", "Actually,", "Honestly"])
def test_a_stance_adverb_opening_a_pick(corner: StructuredWorldState, opener: str) -> None:
    """Before: "Actually it's the smaller one of the two" read no pick (the adverb, the
    sentence's first word, hid the copula), so the two namesakes tied (vancouver v10 012, once
    its "W 6th Ave" resolved to the street)."""
    text = f"Maple Garden on Alder Street. {opener} it's the smaller one of the two."
    interp, _ = interpret(text)
    assert interp.superlative is not None and interp.superlative.kind == "smallest", interp
    assert _leads(corner, text) == ["w:maple_small"] * 3
