"""A name and a class noun where the name is not the class's words (issue 11, blind
london-unseen-v12 005 / 015 / 017), one rule per test, on invented sentences and maps:
"NAME CLASSNOUN" whose map name is NAME alone (the library "Society of Genealogists"); "CLASS
NAME", a name set right after the class noun (the pedestrian area the map names after its
street), read as the target's name and as the place, the map deciding; "X at NAME" where the map
gives the place's name to the object itself (a drinking water point named after its garden);
and "drinking water" as the words of the map's amenity=drinking_water."""

from __future__ import annotations

import pytest
from shapely.geometry import LineString, Point, box

from tests.agents.grounding_views import lead_of as _lead
from tests.agents.invented_maps import building, mapped, world
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.sws.state import StructuredWorldState


@pytest.fixture(scope="module")
def town() -> StructuredWorldState:
    """The library "Guild of Clockmakers" (an amenity=library area, no building tag) among
    unnamed buildings; "Fuller Street" (two segments) with a pedestrian area of that name on
    it and an unnamed one of its size beside it, "Mill Lane" with only an unnamed pedestrian area
    by it; "Arden Gardens", a park, with two drinking water points in it, one named after the
    garden, the other after a church; "Rook Gardens", a park with one unnamed drinking water
    point; "Mere Inn", an attraction, and its park of the same name with a 300 m2 garden."""
    return world([
        mapped("w:lib", box(0, 0, 20, 18), {"amenity": "library",
                                            "name": "Guild of Clockmakers"}),
        building("w:b1", box(25, 0, 45, 18)), building("w:b2", box(0, 25, 20, 45)),
        building("w:b3", box(-30, 0, -5, 18), levels=6),
        mapped("w:fs1", LineString([(200, 0), (300, 0)]), {"highway": "residential",
                                                           "name": "Fuller Street"}),
        mapped("w:fs2", LineString([(300, 0), (380, 0)]), {"highway": "residential",
                                                           "name": "Fuller Street"}),
        mapped("w:fsp", box(300, 5, 330, 30), {"highway": "pedestrian", "area": "yes",
                                               "name": "Fuller Street"}),
        mapped("w:plz", box(250, 5, 280, 30), {"highway": "pedestrian", "area": "yes"}),
        mapped("w:ml", LineString([(200, 300), (400, 300)]), {"highway": "residential",
                                                              "name": "Mill Lane"}),
        mapped("w:mlp", box(290, 305, 320, 330), {"highway": "pedestrian", "area": "yes"}),
        mapped("w:park", box(600, 0, 720, 60), {"leisure": "park", "name": "Arden Gardens"}),
        mapped("n:dw1", Point(610, 30), {"amenity": "drinking_water", "name": "St Olave"}),
        mapped("n:dw2", Point(700, 30), {"amenity": "drinking_water", "name": "Arden Gardens"}),
        mapped("w:rook", box(600, 300, 700, 360), {"leisure": "park", "name": "Rook Gardens"}),
        mapped("n:dw3", Point(650, 330), {"amenity": "drinking_water"}),
        mapped("w:inn", box(900, 0, 1000, 80), {"leisure": "park", "name": "Mere Inn"}),
        mapped("w:inng", box(910, 10, 930, 25), {"leisure": "garden"}),
        mapped("r:inn", box(950, -10, 1060, 90), {"tourism": "attraction", "name": "Mere Inn"}),
    ], "names-of-the-class")


@pytest.mark.parametrize("text", ["Guild of Clockmakers library please",
                                  "the Guild of Clockmakers library"])
def test_the_library_named_without_its_noun_is_the_target(town: StructuredWorldState,
                                                          text: str) -> None:
    """Before: read as a building named with its noun, and a building near the library led;
    the map names the amenity=library without the noun."""
    interp, parse = interpret(text)
    g = ground(interp, parse, town, seed=0, instruction=text)
    assert g.candidates[0].object_id == "w:lib", g.candidates
    assert (g.target_class, g.target_subtype) == ("amenity", "library")


def test_a_name_right_after_the_class_noun_is_read_as_the_targets_too() -> None:
    interp, _ = interpret("pedestrian plaza Fuller Street, about 750 m2")
    assert interp.target_class == "plaza" and interp.target_name == "Fuller Street", interp
    assert [a.phrase for a in interp.anchors] == ["Fuller Street"], interp.anchors
    car, _ = interpret("the red car Fuller Street")  # where the car is, not its name
    assert car.target_name is None, car


def test_the_pedestrian_area_the_map_names_after_its_street(town: StructuredWorldState) -> None:
    """Before: the name was only the street, and the named area, a piece of it, an anchor."""
    for seed in range(3):
        assert _lead("pedestrian plaza Fuller Street, about 750 m2", town, seed) == "w:fsp"


def test_no_object_of_the_class_so_named_leaves_the_place(town: StructuredWorldState) -> None:
    """"the pedestrian plaza Mill Lane": no plaza carries the name; the one by the street."""
    assert _lead("the pedestrian plaza Mill Lane", town) == "w:mlp"


def test_drinking_water_is_the_maps_kind() -> None:
    for text in ("drinking water fountain at Arden Gardens", "the drinking water fountain"):
        interp, _ = interpret(text)
        assert (interp.target_class, interp.target_subtype) == ("amenity", "drinking_water")
    # a drinking fountain may be mapped amenity=fountain: the noun's class stays
    interp, _ = interpret("the drinking fountain")
    assert (interp.target_class, interp.target_subtype) == ("water", "fountain"), interp


def test_the_object_named_after_its_place(town: StructuredWorldState) -> None:
    """Before: both points stood in the garden, equally; the map names one after it."""
    for seed in range(3):
        assert _lead("drinking water fountain at Arden Gardens", town, seed) == "n:dw2"


def test_the_place_stays_where_the_others_are_sought(town: StructuredWorldState) -> None:
    """The garden stays the anchor, so the other candidates are still checked against it
    (london-unseen-v9 006: re-pointed at the lawn named after its garden, the anchor dropped
    "inside Festival Gardens" for every other lawn, and one outside it won)."""
    text = "drinking water fountain at Arden Gardens"
    interp, parse = interpret(text)
    g = ground(interp, parse, town, seed=0, instruction=text)
    assert g.anchors[0].object_ids[:1] == ("w:park",), g.anchors


def test_none_named_after_the_place_keeps_the_place(town: StructuredWorldState) -> None:
    assert _lead("drinking water fountain at Rook Gardens", town) == "n:dw3"


def test_a_place_of_the_kind_sought_holds_the_target(town: StructuredWorldState) -> None:
    """"At Mere Inn, the garden of about 300 m2": the park so named holds the garden sought,
    whichever of the name's two equal places (the attraction, its park) a seed takes."""
    for seed in range(6):
        assert _lead("At Mere Inn, find the garden of about 300 square metres", town,
                     seed) == "w:inng", seed
