"""Generic anchors outside the old vocabulary (issue 11, read4): places people locate by, read
as the map class that tags them, and "backing onto" / "overlooking" as relations. Invented
sentences."""

from __future__ import annotations

import pytest

from worlds_flow.agents.heuristic_interpret import parse_instruction


@pytest.mark.parametrize(("text", "cls", "relation"), [
    ("A narrowboat shed on the towpath.", "road", "along"),
    ("The greenhouse next to the allotments.", "landuse", "next_to"),
    ("A white car beside the clubhouse.", "building", "next_to"),
    ("A van next to the corner shop on Dale Street.", "shop", "next_to"),
    ("The red car near the bus stop.", "road", "near"),
    ("A tree beside the war memorial.", "poi", "next_to"),
    ("A warehouse backing onto the railway line.", "railway", "next_to"),
    ("The cottage overlooking the playing fields.", "pitch", "facing"),  # set 7, 28 gold
])
def test_generic_anchor_is_read_with_its_class(text: str, cls: str, relation: str) -> None:
    p = parse_instruction(text)
    got = [(a.head_class, a.relation) for a in p.anchors if not a.named]
    assert (cls, relation) in got, got


def test_a_bus_stop_is_not_a_bus() -> None:
    p = parse_instruction("The red car near the bus stop.")
    assert p.target_class == "vehicle" and "context" not in p.attributes


@pytest.mark.parametrize(("text", "key", "value"), [
    ("A navy-blue van behind the pub.", "colour", "dark blue"),
    ("A light-blue car on Mill Road.", "colour", "light blue"),
    ("A grey-stone chapel by the river.", "material", "stone"),
])
def test_hyphenated_colour_compounds(text: str, key: str, value: str) -> None:
    assert parse_instruction(text).attributes.get(key) == value


def test_a_participle_opener_ending_in_theres() -> None:
    p = parse_instruction("Parked at the end of Kiln Road, next to a patch of grass, there's a "
                          "white hatchback.")
    assert p.target_class == "vehicle" and p.attributes.get("colour") == "white"


@pytest.mark.parametrize(("text", "relation"), [
    ("A grey van parked on the side of Quarry Road.", "along"),
    ("A car on the side of the road near the school.", "along"),
])
def test_on_the_side_of_a_road_is_along_it(text: str, relation: str) -> None:
    p = parse_instruction(text)
    assert p.anchors[0].head_class == "road" and p.anchors[0].relation == relation


def test_on_the_side_of_a_building_stays_on_its_side() -> None:
    p = parse_instruction("A van parked on the side of the warehouse.")
    assert p.anchors[0].relation != "along"


@pytest.mark.parametrize("text", [
    "A green van (maybe dark teal?) behind the pub.",
    "A silver car (or perhaps grey) behind the pub.",
])
def test_a_hedged_aside_keeps_the_relation_after_it(text: str) -> None:
    p = parse_instruction(text)
    assert [(a.head_class, a.relation) for a in p.anchors] == [("amenity", "behind")]
    assert p.target_class == "vehicle"


def test_a_school_yard_is_the_schools_and_of_a_name_that_names_it() -> None:
    """(issue 11) "inside the school yard of X": the yard is X's ground, one anchor (X); with no
    owner, "the school yard" is the school."""
    p = parse_instruction("the pitch inside the school yard of Elm Academy, near the church")
    assert sorted(a.phrase for a in p.anchors) == ["Elm Academy", "church"], p.anchors
    p = parse_instruction("the pitch in the school yard near the church")
    assert [(a.phrase, a.head_class) for a in p.anchors][0] == ("school yard", "school"), p.anchors


@pytest.mark.parametrize("noun", ["statue", "monument"])
def test_a_statue_or_monument_is_a_poi_as_the_map_tags_it(noun: str) -> None:
    """(issue 11) OSM tags statues and monuments historic=* or tourism=artwork, which the SWS
    classes as poi; no map has amenity=statue."""
    p = parse_instruction(f"the bench next to the old {noun} in the square")
    assert [a.head_class for a in p.anchors if a.phrase.endswith(noun)] == ["poi"], p.anchors
