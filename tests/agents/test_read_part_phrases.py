"""Generic anchors inside part and possessive phrases (issue 11, held-out set 6, class C): the
water's edge, a level of a building ("the top deck of the car park"), "over" the river (and
"flew over X", which passes it), and a street name used as a modifier ("the Elm Road shops").
Invented sentences, one failure class per test."""

from __future__ import annotations

from tests.agents.reading_views import anchors_of
from worlds_flow.agents.heuristic_interpret import parse_instruction


def test_the_waters_edge_is_next_to_the_water() -> None:
    anchors = anchors_of("A small shed at the water's edge, behind the yacht club.")
    assert ("water", "next_to", "water") in anchors, anchors
    anchors = anchors_of("The bench on the bank of the stream near the mill.")
    assert any(c == "waterway" for _p, _r, c in anchors), anchors


def test_a_level_of_a_building_is_a_part_of_it() -> None:
    anchors = anchors_of("On the top deck of the car park behind the cinema there's a white van.")
    assert ("car park", "on_top_of", "parking") in anchors, anchors
    anchors = anchors_of("a red car on the second floor of the parking garage")
    assert any(c == "parking" for _p, _r, c in anchors), anchors


def test_over_a_river_is_on_top_of_it() -> None:
    p = parse_instruction("The old stone bridge over the canal beside the brewery.")
    assert p.target_class == "road", p.target
    assert ("canal", "on_top_of", "waterway") in anchors_of(
        "The old stone bridge over the canal beside the brewery."), p.anchors


def test_going_over_a_place_passes_it_and_it_is_no_target() -> None:
    text = "We drove over Elm Bridge this morning; the lot we want is just east of it."
    p = parse_instruction(text)
    assert p.target_class == "parking", p.target
    assert [a.phrase for a in p.anchors] == ["Elm Bridge"], p.anchors


def test_a_street_name_as_a_modifier_locates_the_objects_on_it() -> None:
    anchors = anchors_of("The footpath that runs behind the Station Road flats, past the church.")
    assert ("flats", "behind", "building") in anchors, anchors
    assert ("Station Road", "along", "road") in anchors, anchors
