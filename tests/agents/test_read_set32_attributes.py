"""Attributes said the way held-out set 32's annotators said them (issue 11): a hedged colour
with its "-ish" said apart ("silver-ish", "Red-ish") is that colour, and opening a sentence it is
no name; storeys counted as the ground floor plus the upper ones ("ground plus one", "G+4") are
the storeys in all; a wall covering ("grey roughcast") or a wash ("whitewashed") gives the
walls' colour; a thing "either side of it" is one generic "between" anchor; a bracketed aside
about an anchor ("(the hut is the big one)") gives the target nothing; a pick named in
apposition ("the maroon one, small estate car") gives the target its colour; the storeys of what
the target is compared with ("as tall as the three storey house") are not its own. Invented
sentences, one failure class per test."""

from __future__ import annotations

import pytest

from worlds_flow.agents.heuristic_interpret import interpret


@pytest.mark.parametrize(("text", "colour"), [
    ("a silver-ish saloon by the gate of Ormsby Timber Yard", "silver"),
    ("Red-ish hatchback by the gate of Ormsby Timber Yard", "red"),
    ("Blue-ish estate car by the gate of Ormsby Timber Yard", "blue"),
])
def test_a_colour_with_ish_said_apart_is_that_colour(text: str, colour: str) -> None:
    i, _p = interpret(text)
    assert i.target_class == "vehicle" and i.attributes.get("colour") == colour, i
    assert [a.phrase for a in i.anchors] == ["Ormsby Timber Yard"], i


@pytest.mark.parametrize(("text", "levels"), [
    ("A ground plus one house with a red roof by the gate of Ormsby Timber Yard", 2),
    ("The block is G+4, flat roof, by the gate of Ormsby Timber Yard", 5),
    ("a G + 2 office block with a flat roof by the gate of Ormsby Timber Yard", 3),
])
def test_ground_plus_upper_floors_is_the_storeys_in_all(text: str, levels: int) -> None:
    i, _p = interpret(text)
    assert i.target_class == "building" and str(i.attributes.get("levels")) == str(levels), i
    assert [a.phrase for a in i.anchors] == ["Ormsby Timber Yard"], i


@pytest.mark.parametrize(("text", "wall"), [
    ("A bungalow with grey roughcast by the gate of Ormsby Timber Yard", "gray"),
    ("a cottage with cream weatherboards by the gate of Ormsby Timber Yard", "beige"),
    ("Whitewashed bungalow by the gate of Ormsby Timber Yard", "white"),
    ("a cottage with limewashed walls by the gate of Ormsby Timber Yard", "white"),
])
def test_a_wall_covering_or_wash_gives_the_walls_colour(text: str, wall: str) -> None:
    i, _p = interpret(text)
    assert i.target_class == "building" and i.attributes.get("wall_colour") == wall, i
    assert [a.phrase for a in i.anchors] == ["Ormsby Timber Yard"], i


@pytest.mark.parametrize(("text", "cls"), [
    ("A bowls green with a tennis court either side of it, inside Ormsby Recreation Ground",
     "pitch"),
    ("a barn at the edge of Ormsby Recreation Ground, either side of it are car parks", "parking"),
    ("A chapel with car parks on both sides, inside Ormsby Recreation Ground", "parking"),
])
def test_a_thing_either_side_is_one_between_anchor(text: str, cls: str) -> None:
    i, _p = interpret(text)
    between = [a for a in i.anchors if a.relation == "between"]
    assert len(between) == 1 and between[0].cls == cls and not between[0].named, i
    assert "Ormsby Recreation Ground" in [a.phrase for a in i.anchors], i


def test_a_way_lined_with_things_on_both_sides_is_not_between_them() -> None:
    i, _p = interpret("A footpath across Ormsby Recreation Ground, lined with trees on both sides")
    assert [a.relation for a in i.anchors if a.relation == "between"] == [], i


@pytest.mark.parametrize("text", [
    "A birch behind the scout hut (the hut is the big one with the green roof) on Ormsby Lane",
    "A bench beside the bandstand on Ormsby Lane (the bandstand is the large white one)",
])
def test_a_bracketed_aside_about_an_anchor_gives_the_target_nothing(text: str) -> None:
    i, _p = interpret(text)
    assert i.target_class in ("tree", "amenity"), i
    assert not {"size", "colour", "roof_colour"} & set(i.attributes), i
    assert "Ormsby Lane" in [a.phrase for a in i.anchors], i


def test_an_aside_about_the_target_still_gives_its_size() -> None:
    i, _p = interpret("A van parked on Ormsby Lane (it is the big one)")
    assert i.attributes.get("size") == "large", i


@pytest.mark.parametrize(("text", "colour"), [
    ("Not the red one, the maroon one, small estate car by the gate of Ormsby Timber Yard",
     "dark red"),
    ("The green one, a little pickup by the gate of Ormsby Timber Yard", "green"),
])
def test_a_pick_named_in_apposition_gives_the_target_its_colour(text: str, colour: str) -> None:
    i, _p = interpret(text)
    assert i.target_class == "vehicle" and i.attributes.get("colour") == colour, i
    assert [a.phrase for a in i.anchors] == ["Ormsby Timber Yard"], i


@pytest.mark.parametrize("text", [
    "A birch on Ormsby Lane, about as tall as the three storey house behind it",
    "A hut on Ormsby Lane, about as high as the two storey cottage opposite",
])
def test_a_storey_count_of_what_the_target_is_compared_with_is_not_its_own(text: str) -> None:
    i, _p = interpret(text)
    assert "levels" not in i.attributes, i
    assert "Ormsby Lane" in [a.phrase for a in i.anchors], i
