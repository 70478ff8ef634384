"""Street names of the North-American kind (issue 11, held-out set 4): numbered streets, route
numbers, compass affixes, abbreviated suffixes and descriptor words that name a street are one
name of class road; a compass letter before a part word is a direction; a comma list of names
ends in "and". Invented sentences, one failure class per test."""

from __future__ import annotations

import pytest

from worlds_flow.agents.heuristic_interpret import parse_instruction


def _names(text: str) -> list[tuple[str, str | None, str]]:
    p = parse_instruction(text)
    out = []
    for a in p.anchors:
        out.append((a.phrase, a.head_class, a.relation))
        if a.second is not None:
            out.append((a.second.phrase, a.second.head_class, a.second.relation))
    return out


@pytest.mark.parametrize(("text", "name"), [
    ("A grey van parked on 7th Ave near the bakery.", "7th Ave"),
    ("The hotel beside E 23rd street, with a flat roof.", "E 23rd street"),
    ("A red car on the shoulder of Hwy 12 next to the farm stand.", "Hwy 12"),
    ("The gas station just off Rte. 17 behind the motel.", "Rte. 17"),
    ("A white house facing Magnolia Ave SW.", "Magnolia Ave SW"),
    ("The diner on Route 66 across from the motel.", "Route 66"),
])
def test_numbered_streets_and_routes_are_one_road_name(text: str, name: str) -> None:
    names = _names(text)
    assert any(ph == name and cls == "road" for ph, cls, _rel in names), names


@pytest.mark.parametrize("text", [
    "A small shop at the junction of Back Lane and Mill Road.",
    "A small shop at the junction of Long Lane and Mill Road.",
])
def test_a_descriptor_word_before_a_street_suffix_is_part_of_the_name(text: str) -> None:
    names = _names(text)
    assert [(ph, rel) for ph, _c, rel in names][0][1] == "at_corner_of", names
    assert names[0][0] in ("Back Lane", "Long Lane"), names
    assert len(names) == 2, names


def test_a_compass_letter_before_a_part_word_is_a_direction() -> None:
    names = _names("The brick bank on the SW corner of 9th Street and Cedar Ave.")
    assert [(ph, rel) for ph, _c, rel in names] == [("9th Street", "at_corner_of"),
                                                     ("Cedar Ave", "at_corner_of")]


def test_on_an_abbreviated_boulevard_is_along_it() -> None:
    names = _names("A black SUV parked on Lakeshore Blvd outside the gym.")
    assert ("Lakeshore Blvd", "road", "along") in names, names


@pytest.mark.parametrize("text", [
    "Find the third row of the parking lot behind the shop.",
    "The car in the 2nd lane from the left.",
    "Take the 2nd road on the left after the church.",
])
def test_an_ordinal_before_a_counted_noun_is_no_street(text: str) -> None:
    assert not any(a.named for a in parse_instruction(text).anchors)


def test_a_comma_list_of_street_names_is_read_whole() -> None:
    names = _names("The tall tower on the block bounded by Ash St, Birch St and 4th Avenue.")
    assert {ph for ph, _c, _r in names} == {"Ash St", "Birch St", "4th Avenue"}, names


def test_a_comma_before_a_new_clause_ends_the_coordination() -> None:
    names = _names("The shop next to Hill Road, Mill Lane is behind it.")
    assert ("Hill Road", "road", "next_to") in names, names
    assert not any(ph == "Mill Lane" and rel == "next_to" for ph, _c, rel in names), names


@pytest.mark.parametrize(("text", "name"), [
    ("A red car parked on E Colfax Ave near the bank.", "E Colfax Ave"),
    ("The diner on N Main St.", "N Main St"),
])
def test_a_compass_letter_before_a_street_name_is_part_of_it(text: str, name: str) -> None:
    assert (name, "road", "along") in _names(text), _names(text)


@pytest.mark.parametrize(("text", "name"), [
    ("a blue car parked on the corner of oak lane and church st, facing the pub", "church st"),
    ("the grey van outside the library on school rd", "school rd"),
    ("the green hatchback on market ave near the bank", "market ave"),
])
def test_a_lower_case_street_abbreviation_ends_a_name_after_an_object_noun(
        text: str, name: str) -> None:
    names = _names(text)
    assert any(ph == name and cls == "road" for ph, cls, _rel in names), names
    assert not any(ph in ("church", "school", "market") for ph, _c, _r in names), names


def test_a_lower_case_close_after_a_name_word_is_a_street() -> None:
    names = _names("the white bungalow after the bend on ashdown close, past the bus stop")
    assert any(ph == "ashdown close" and cls == "road" for ph, cls, _rel in names), names


def test_close_to_stays_a_relation_after_a_lower_case_word() -> None:
    """Guard (passes before and after): "close to" is no Close."""
    names = _names("the red kiosk close to the fountain")
    assert [(ph, rel) for ph, _c, rel in names] == [("fountain", "near")], names


def test_a_side_stated_after_a_street_is_the_targets_side_of_it() -> None:
    names = _names("the 2nd house after the turn onto birch close on the right hand side")
    assert ("birch close", "road", "along") in names, names
