"""Reading classes that blind set 30 found misread (issue 11), on invented sentences: a
look-alike ruled out first ("Not the bench by the fountain, the one further along, ...") and
then a bare "the one" placed by what follows is the sought object, of the look-alike's class,
and the ruled-out one's places are no anchors; a slip of a preposition of place before a name
with no article ("oposite Hollinwood Garage") reads as the preposition, as it does before an
article; a text written all in capitals is read as one in lower case (its names found without
capitals), not as one name of all its words; in a text written wholly in lower case, a word
outside the vocabulary right after a preposition, with no article, opens the name of the class
word that ends it ("behind hollinwood garage", "the side gate of tanfield meadows"); a word of
how far along a way ("Halfway along X, ...") is no name at a sentence start, and a way gone up
or down after it or after a verb ("halfway down X", "as you go up haddon hill") is along; the
place arrived at in "before you get to X" / "just after you reach X" is the object of "before" /
"after", as in "before X"; a way that comes out on a road ("it comes out halfway along X")
meets it, next to it; in a text with no capitals, the subject and verb of a relative clause
("... that the locals use") are no name; almshouses and maisonettes are buildings; a street
number listed as an item of its own after a sought garden ("Front garden; ...; number 14 X
Road") is the house the garden is in front of (behind, for a back garden)."""

from __future__ import annotations

import pytest

from tests.agents.reading_views import flat_anchors
from worlds_flow.agents.heuristic_interpret import parse_instruction


@pytest.mark.parametrize(("text", "cls", "placed", "withdrawn"), [
    ("Not the bench by the fountain, the one further along, next to the pond in Haddow Park",
     "amenity", "Haddow Park", "fountain"),
    ("Not the shed by the garage, the one at the far end of Pellow Lane", "building",
     "Pellow Lane", "garage"),
])
def test_a_bare_one_after_a_ruled_out_look_alike_is_sought(text: str, cls: str, placed: str,
                                                           withdrawn: str) -> None:
    p = parse_instruction(text)
    assert p.target_class == cls, p
    got = [ph for ph, _r in flat_anchors(text)]
    assert placed in got, got
    assert not any(withdrawn in ph for ph in got), got


@pytest.mark.parametrize(("text", "place", "rel"), [
    ("Blue van parked oposite Hollinwood Garage on Tannery Lane", "Hollinwood Garage",
     "across_from"),
    ("The bench bhind Marlow Lodge, by the gate", "Marlow Lodge", "behind"),
])
def test_a_slip_of_a_preposition_before_a_name(text: str, place: str, rel: str) -> None:
    assert (place, rel) in flat_anchors(text), flat_anchors(text)


@pytest.mark.parametrize(("text", "cls", "names"), [
    ("SILVER HATCHBACK PARKED OUTSIDE THE BAKERY ON THE CORNER OF MILLSTONE ROAD AND FELLGATE "
     "STREET", "vehicle", {"millstone road", "fellgate street"}),
    ("GREY STONE BARN WITH A RED ROOF AT THE END OF HOLLOWAY LANE NEXT TO THE DUCK POND",
     "building", {"holloway lane"}),
])
def test_a_text_all_in_capitals_is_read_as_in_lower_case(text: str, cls: str,
                                                          names: set[str]) -> None:
    p = parse_instruction(text)
    assert p.target_class == cls, p
    got = {ph.lower() for ph, _r in flat_anchors(text)}
    assert names <= got, got
    assert all(len(ph.split()) <= 4 for ph in got), got  # no one name of the whole text


@pytest.mark.parametrize(("text", "name"), [
    ("the blue van parked behind hollinwood garage with its doors open", "hollinwood garage"),
    ("go in the side gate of tanfield meadows and the bench is by the pond", "tanfield meadows"),
])
def test_a_bare_lower_case_name_after_a_preposition(text: str, name: str) -> None:
    got = [(a.phrase, a.named) for a in parse_instruction(text).anchors]
    assert (name, True) in got, got


def test_a_lower_case_generic_keeps_its_article() -> None:
    got = [(a.phrase, a.named) for a in parse_instruction(
        "the blue van parked behind the old garage with its doors open").anchors]
    assert ("old garage", False) in got, got


@pytest.mark.parametrize("text", [
    "Halfway along Tolley Road on the right, the red van outside the bakery",
    "Midway along Tolley Road, a red van outside the bakery",
])
def test_how_far_along_is_no_name(text: str) -> None:
    got = [ph for ph, _r in flat_anchors(text)]
    assert "Tolley Road" in got, got
    assert not any(ph.lower().startswith(("halfway", "midway")) for ph in got), got


@pytest.mark.parametrize(("text", "way"), [
    ("Halfway down Tolley Road, the red van outside the bakery", "Tolley Road"),
    ("ok the van is on the right as you go up haddon hill just past the chemist", "haddon hill"),
])
def test_a_way_gone_up_or_down_is_along(text: str, way: str) -> None:
    assert (way, "along") in flat_anchors(text), flat_anchors(text)


@pytest.mark.parametrize(("text", "place"), [
    ("The bench is on the left just before you get to the car park", "car park"),
    ("The red van on the left just after you reach the bridge", "bridge"),
])
def test_a_place_arrived_at_is_the_object_of_before_or_after(text: str, place: str) -> None:
    assert (place, "near") in flat_anchors(text), flat_anchors(text)


@pytest.mark.parametrize(("text", "road"), [
    ("The alley that comes out on Tanner Street by the chip shop", "Tanner Street"),
    ("Footpath past the allotments, it comes out halfway along Pike Lane", "Pike Lane"),
])
def test_a_way_that_comes_out_on_a_road_meets_it(text: str, road: str) -> None:
    assert (road, "next_to") in flat_anchors(text), flat_anchors(text)


@pytest.mark.parametrize("text", [
    "the small car park at the end of pike lane that the locals use",
    "the bench at the end of tarn lane that the postmen use",
])
def test_a_lower_case_relative_clause_is_no_name(text: str) -> None:
    got = [ph for ph, _r in flat_anchors(text)]
    assert not any(ph.endswith("use") for ph in got), got
    assert any(ph.endswith(("pike lane", "tarn lane")) for ph in got), got


@pytest.mark.parametrize(("text", "noun"), [
    ("The bench outside the almshouses on Tarn Lane", "almshouses"),
    ("The red car parked outside the maisonettes on Kell Street", "maisonettes"),
])
def test_british_dwellings_are_buildings(text: str, noun: str) -> None:
    got = [(a.phrase, a.head_class) for a in parse_instruction(text).anchors]
    assert (noun, "building") in got, got


@pytest.mark.parametrize(("text", "house", "rel"), [
    ("Front garden; low wall round it; number 14 Ashby Road", "number 14", "in_front_of"),
    ("Back garden, number 6 Pell Street, the one with the trampoline", "number 6", "behind"),
])
def test_a_street_number_listed_with_a_garden_is_its_house(text: str, house: str,
                                                           rel: str) -> None:
    assert (house, rel) in flat_anchors(text), flat_anchors(text)
