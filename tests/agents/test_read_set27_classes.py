"""Failure classes of the blind held-out set 27 (issue 11): a colour set after the noun phrase
with a comma ("..., dark blue", "..., white with a blue stripe"), a roof colour with its covering
between ("a green felt roof"); a car body word that names other things too ("Silver estate in the
car park of X"); a target stated after a ruled-out look-alike ("Its not the car on the drive its
the black one", "Not the Royal Mail van, the silver one", "Not the front garden but the back
one, of the house"); an anchor given by its storeys ("beside the two storey health centre",
"behind the three storey one"); the street a row is counted along from its named end ("from the
A Road end of B Close"); a size set against a named anchor restated by its head noun ("left of
Penwortham Hotel, ... more small than hotel"); a run-on whose vehicle comes only in its last
sentence ("... Its the red car parked on your left", "... is the blue car I mean"), where "you
drive in" is no driveway, and a way told ("you come off the roundabout onto X") gives the road it
goes on along; a count after the noun ("The van fourth in line from the X junction"). Invented
sentences, one failure class per test."""

from __future__ import annotations

import pytest

from tests.agents.reading_views import flat_anchors
from worlds_flow.agents.heuristic_interpret import parse_instruction


@pytest.mark.parametrize(("text", "colour", "anchor"), [
    ("In the row along Pell Street its the second van from the corner with Dunmore Lane, dark red",
     "dark red", "Dunmore Lane"),
    ("On the drive of the bungalow on Eske Road its the small car, dark green", "dark green",
     "Eske Road"),
])
def test_a_main_clause_opening_at_its_after_a_locating_opener(text: str, colour: str,
                                                              anchor: str) -> None:
    """Before: the opener ran to the comma before the trailing colour, so no target was read."""
    p = parse_instruction(text)
    assert p.target_class == "vehicle", p.target
    assert p.attributes.get("colour") == colour, p.attributes
    assert anchor in [a.phrase for a in p.anchors], p.anchors


@pytest.mark.parametrize(("text", "colour"), [
    ("The van parked outside the chemist on Eske Road, white with a red stripe", "white"),
    ("Car by the bus stop on Mill Hill, silver with black wheels", "silver"),
])
def test_a_trailing_colour_before_with_is_the_whole(text: str, colour: str) -> None:
    """Before: the fragment "white with a red stripe" ends in a noun, so its colour was lost."""
    p = parse_instruction(text)
    assert p.attributes.get("colour") == colour, p.attributes


def test_a_roof_colour_with_its_felt_between() -> None:
    """Before: "felt" between the colour and "roof" lost the roof's colour."""
    p = parse_instruction("The hut behind the pond on Eske Road, it has a red felt roof")
    assert p.attributes.get("roof_colour") == "red", p.attributes
    assert "colour" not in p.attributes, p.attributes


@pytest.mark.parametrize("text", [
    "Dark green estate in the car park of the Swan on Pell Street",
    "my estate outside the chemist on Eske Road",
])
def test_a_body_word_after_a_colour_or_an_owner_is_a_car(text: str) -> None:
    """Before: "estate" was no object noun, so the car park was read as the target."""
    p = parse_instruction(text)
    assert p.target_class == "vehicle", p.target


def test_an_estate_without_a_colour_stays_land() -> None:
    """Guard: "the housing estate" is a place, not a car."""
    p = parse_instruction("the shop on the housing estate by the Swan")
    assert p.target_class == "shop", p.target


def test_the_one_after_its_ends_a_ruled_out_clause() -> None:
    """Before: with no comma after "not the van by the gate", no target was read."""
    p = parse_instruction("Its not the van by the gate its the white one outside the chemist on "
                          "Eske Road")
    assert p.target_class == "vehicle", p.target
    assert p.attributes.get("colour") == "white", p.attributes


def test_a_name_typing_the_ruled_out_one_is_no_anchor() -> None:
    """Before: "Parcelforce" of the ruled-out lorry was a named anchor near the target."""
    p = parse_instruction("Not the Parcelforce lorry, the blue one outside the Swan on Pell Street")
    assert p.attributes.get("colour") == "blue", p.attributes
    assert [a.phrase for a in p.anchors] == ["Swan", "Pell Street"], p.anchors


def test_the_side_picked_after_but_places_it_against_its_owner() -> None:
    """Before: "but the front one, of the cottage" lost the cottage and the side."""
    anchors = flat_anchors("Not the back garden but the front one, of the cottage on Eske Road")
    assert ("cottage", "in_front_of") in anchors, anchors


def test_a_name_typing_the_target_stays_an_anchor() -> None:
    """Guard: a name before the target's own noun ("the Tesco van") is not ruled out."""
    p = parse_instruction("the Tesco van on Pell Street")
    assert "Tesco" in [a.phrase for a in p.anchors], p.anchors


@pytest.mark.parametrize(("text", "anchor"), [
    ("The bungalow with a red roof behind the two storey one on Pell Street", "two storey one"),
    ("The garage behind the tall one on Eske Road", "tall one"),
])
def test_another_one_described_after_a_relation_is_an_anchor(text: str, anchor: str) -> None:
    """Before: "the <modifiers> one" after a relation was no mention, so no anchor."""
    p = parse_instruction(text)
    assert (anchor, "behind") in [(a.phrase, a.relation) for a in p.anchors], p.anchors


def test_a_pick_of_two_after_a_relation_is_no_anchor() -> None:
    """Guard: "next to the bigger one" compares two; no other object is named."""
    p = parse_instruction("The shed next to the bigger one on Eske Road")
    assert [a.phrase for a in p.anchors] == ["Eske Road"], p.anchors


def test_a_health_centre_is_a_place() -> None:
    """Before: "health centre" was no object noun, so the anchor was lost."""
    p = parse_instruction("Red van parked beside the three storey health centre on Pell Street")
    assert any(a.phrase.endswith("health centre") and a.relation == "next_to"
               for a in p.anchors), p.anchors


def test_the_street_of_a_named_end_is_the_one_counted_along() -> None:
    """Before: "from the Mill Road end of Ash Close" left Ash Close only near the target."""
    anchors = flat_anchors("Third cottage from the Mill Road end of Ash Close, with the red door")
    assert ("Ash Close", "along") in anchors, anchors
    assert ("Mill Road", "near") in anchors, anchors


@pytest.mark.parametrize("text", [
    "The shed left of Ash House, it is more small than house",
    "The hut beside the Swan Hotel, smaller than the hotel",
])
def test_a_size_against_the_named_anchor_restated_is_no_pick(text: str) -> None:
    """Before: "smaller than the hotel" read the hotel as a look-alike and picked the smallest."""
    assert parse_instruction(text).superlative is None


def test_a_size_against_a_look_alike_still_picks() -> None:
    """Guard: "smaller than the pond by the church" sets it against another pond."""
    p = parse_instruction("The pond north of Elm Park, a bit smaller than the pond by the church")
    assert p.superlative is not None and p.superlative[0] == "smallest", p.superlative


@pytest.mark.parametrize(("text", "colour", "landmark"), [
    ("Go past the church and the bakery on Elm Road. Its the silver van parked on your right by "
     "the bus stop", "silver", "bakery"),
    ("Walk through the park from the gate on Mill Lane. Second one along by the pond is the white "
     "car I mean", "white", "park"),
])
def test_a_vehicle_named_in_a_later_sentence_is_sought(text: str, colour: str,
                                                       landmark: str) -> None:
    """Before: the first place of the way there (the bakery, the park) was the target."""
    p = parse_instruction(text)
    assert p.target_class == "vehicle", p.target
    assert p.attributes.get("colour") == colour, p.attributes
    assert landmark in [a.phrase for a in p.anchors], p.anchors


def test_a_later_building_restating_a_place_keeps_it() -> None:
    """Guard: "Its the building with ..." after a pub says the pub again."""
    p = parse_instruction("There is a pub on Elm Road with a beer garden. Its the building with "
                          "the green door")
    assert p.target_class == "amenity", p.target


def test_a_noun_word_after_a_subject_pronoun_is_its_verb() -> None:
    """Before: "you drive in" read a driveway, an anchor the car was along."""
    p = parse_instruction("From the Ash Road entrance you drive in and go past the bins. Its the "
                          "red car by the wall")
    assert p.target_class == "vehicle", p.target
    assert "drive" not in [a.phrase for a in p.anchors], p.anchors


def test_a_way_told_onto_a_road_goes_on_along_it() -> None:
    """Before: "You come off the ring road onto Mill Lane." was no way, so Mill Lane was lost."""
    anchors = flat_anchors("You come off the ring road onto Mill Lane. Its the blue van outside "
                           "the chemist")
    assert ("Mill Lane", "along") in anchors, anchors


def test_a_count_in_line_after_the_noun() -> None:
    """Before: "second in line from the Mill Lane junction" after the noun was no count."""
    p = parse_instruction("The lorry second in line from the Mill Lane junction on Elm Road, red")
    assert [o.n for o in p.ordinals] == [2], p.ordinals
    assert p.ordinals[0].anchor is not None and \
        p.anchors[p.ordinals[0].anchor].phrase == "Mill Lane", p.ordinals
