"""Leftovers of held-out set 32's reading (issue 11), one failure class per test, on invented
sentences: a ramp for skating is the skateboard pitch, no motorway slip road; what a garden
(a community garden, an allotment) is said to have in it is its own feature, the "the" of a
thing it has included; a colour said of a boundary wall ("a red compound wall") is the wall's,
not the target's; coloured glass on a building's front is its walls' colour."""

from __future__ import annotations

import pytest

from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.agents.reading.attributes import from_words, to_dict
from worlds_flow.agents.reading.predicated import appositive_attrs


@pytest.mark.parametrize("text", [
    "The small car park between Harrowby Library and the skate ramp",
    "the bench beside the skateboard ramp in Lowther Fields",
])
def test_a_skate_ramp_is_the_skateboard_pitch(text: str) -> None:
    i, _p = interpret(text)
    ramps = [a for a in i.anchors for a in (a, a.second) if a is not None and "ramp" in a.phrase]
    assert ramps and all((a.cls, a.subtype) == ("pitch", "skateboard") for a in ramps), i


@pytest.mark.parametrize("text", [
    "the community garden with the green shed in it, behind Harlow Court",
    "Behind Harlow Court, the allotment with a shed in it",
])
def test_what_a_garden_has_in_it_is_its_own(text: str) -> None:
    i, p = interpret(text)
    assert [a.phrase for a in i.anchors] == ["Harlow Court"], i
    assert any("shed" in c for c in p.context), p


def test_a_shed_a_garden_stands_by_is_still_a_place() -> None:
    i, _p = interpret("the community garden next to the shed, behind Harlow Court")
    assert ("shed", "next_to") in [(a.phrase, a.relation) for a in i.anchors], i


@pytest.mark.parametrize("text", [
    "The playground opposite Kellyvale Temple, having light green compound wall and three trees",
    "The school opposite Kellyvale Temple, having red boundary wall",
    "The house opposite Kellyvale Temple, with a pink garden wall",
])
def test_a_boundary_walls_colour_is_not_the_targets(text: str) -> None:
    i, _p = interpret(text)
    assert not {"colour", "wall_colour"} & set(i.attributes), i
    assert [a.phrase for a in i.anchors] == ["Kellyvale Temple"], i


def test_a_predicated_colour_before_a_surface_is_the_surfaces() -> None:
    assert to_dict(appositive_attrs(["red", "compound", "wall"]), vehicle=False) == {}
    assert to_dict(from_words(["red", "compound", "wall"], vehicle=False, post=True),
                   vehicle=False) == {}


@pytest.mark.parametrize(("text", "wall"), [
    ("Building is G+2 with dark green glass in front, near to Halloran Motors", "dark green"),
    ("Office block with blue glass in front, next to Halloran Motors", "blue"),
])
def test_coloured_glass_on_its_front_is_the_walls_colour(text: str, wall: str) -> None:
    i, _p = interpret(text)
    assert i.target_class == "building" and i.attributes.get("wall_colour") == wall, i
    assert [a.phrase for a in i.anchors] == ["Halloran Motors"], i


def test_a_glass_roofs_colour_stays_the_roofs() -> None:
    i, _p = interpret("The hall with a green glass roof, next to Halloran Motors")
    assert i.attributes.get("roof_colour") == "green" and "wall_colour" not in i.attributes, i


@pytest.mark.parametrize("text", [
    "The tallest one on Halloran Street, it is dark blue glass tower with a flat roof",
    "A dark blue glass tower next to Halloran Motors",
])
def test_a_glass_tower_is_all_glass_its_colour_the_wholes(text: str) -> None:
    i, _p = interpret(text)
    assert i.attributes.get("colour") == "dark blue" and "wall_colour" not in i.attributes, i


@pytest.mark.parametrize(("text", "levels", "wall"), [
    ("Ground plus one, grey pebbledash and a slate roof, the end one on Corrib Lane facing the "
     "school", "2", "gray"),
    ("Two storeys, red brick walls, facing the school on Corrib Lane", "2", "red"),
    ("White walls and a red tiled roof, the end one on Corrib Lane facing the school", None,
     "white"),
])
def test_an_opening_of_storeys_and_surfaces_alone_seeks_a_building(
        text: str, levels: str | None, wall: str) -> None:
    i, _p = interpret(text)
    assert i.target_class == "building" and i.attributes.get("levels") == levels, i
    assert i.attributes.get("wall_colour") == wall, i
    assert {a.phrase for a in i.anchors} == {"Corrib Lane", "school"}, i


def test_an_opening_place_alone_seeks_no_building() -> None:
    i, _p = interpret("Next to the school on Corrib Lane")
    assert i.target_class is None, i


@pytest.mark.parametrize(("text", "colour"), [
    ("there are two white cars parked outside Hallam Bakery and then a 3rd one which is "
     "silver, thats the one", "silver"),
    ("Two red vans outside Hallam Bakery and a third one, blue, that's it", "blue"),
])
def test_a_one_beyond_the_counted_group_has_none_of_its_words(text: str, colour: str) -> None:
    i, _p = interpret(text)
    assert i.target_class == "vehicle" and i.attributes.get("colour") == colour, i
    assert i.count == 1 and [a.phrase for a in i.anchors] == ["Hallam Bakery"], i


def test_a_member_of_the_counted_group_keeps_its_words() -> None:
    i, _p = interpret("there are two white cars parked outside Hallam Bakery, the 2nd one")
    assert i.attributes.get("colour") == "white", i
