"""Reading classes of issue 11 found by blind reading set 20. Invented sentences."""

from __future__ import annotations

import pytest

from worlds_flow.agents.heuristic_interpret import interpret


def _anchors(text: str) -> list[tuple[str, str]]:
    interp, _ = interpret(text)
    return [(a.phrase, a.relation) for a in interp.anchors]


@pytest.mark.parametrize(("text", "name"), [
    ("The grey van in the car park of the Three Crowns on Elm Road.", "Three Crowns"),
    ("A red car parked outside the Two Brewers, next to a bin.", "Two Brewers"),
])
def test_a_name_may_open_with_a_number_word(text: str, name: str) -> None:
    """Before: a number word never opened a name, so "the Three Crowns" was read as "Crowns"."""
    assert name in [p for p, _ in _anchors(text)], _anchors(text)


@pytest.mark.parametrize("text", [
    "There are three cars next to the church; it is the blue one.",
    "There are Three cars next to the church.",
])
def test_a_number_word_before_a_noun_is_still_a_count(text: str) -> None:
    assert [p for p, _ in _anchors(text)] == ["church"], _anchors(text)


@pytest.mark.parametrize(("text", "colour"), [
    ("blu car parked on the road outside the bank, a black car behind it", "blue"),
    ("the whit van next to the church on Elm Road", "white"),
])
def test_a_slip_of_a_colour_before_an_object_noun_is_the_colour(text: str, colour: str) -> None:
    """Before: "blu" was no word of the vocabulary, so the target lost its colour."""
    interp, _ = interpret(text)
    assert interp.attributes.get("colour") == colour, interp.attributes


@pytest.mark.parametrize(("text", "pair"), [
    ("This is the path that runs between the bowling green and Elm Street.",
     ("bowling green", "Elm Street")),
    ("The tree between the village green and the church.", ("village green", "church")),
])
def test_green_before_and_a_second_place_is_a_noun(text: str, pair: tuple[str, str]) -> None:
    """Before: "green" before "and" was always read as the first of two colours ("green and
    white"), so the place between a green and another lost both anchors or the first."""
    interp, _ = interpret(text)
    a = interp.anchors[0]
    assert (a.phrase, a.relation, a.second and a.second.phrase) == (pair[0], "between",
                                                                     pair[1]), interp.anchors


def test_green_and_a_colour_is_still_two_colours() -> None:
    interp, _ = interpret("The green and white car next to the church.")
    assert interp.attributes.get("colour") == "green and white", interp.attributes


@pytest.mark.parametrize("text", [
    "Walking down Mill Lane from the school, the tree is on your left just before the bus stop",
    "Coming up Elm Road, the bench by the bus stop.",
])
def test_a_bus_stop_is_no_road_said_before(text: str) -> None:
    """Before: "the bus stop" (filed under roads) was taken to refer back to the street named
    before it, so it was no anchor at all."""
    assert "bus stop" in [p for p, _ in _anchors(text)], _anchors(text)


@pytest.mark.parametrize(("text", "name"), [
    ("If you come up Moss Bank from the church, it is the car outside the third house.",
     "Moss Bank"),
    ("Walking down Mill Brow, the tree is on your left.", "Mill Brow"),
])
def test_a_name_one_goes_up_or_down_is_a_way(text: str, name: str) -> None:
    """Before: a name whose last word is no street word ("Bank") lost "along" and was only
    near, though the viewer goes up it."""
    assert (name, "along") in _anchors(text), _anchors(text)


@pytest.mark.parametrize(("text", "relation"), [
    ("This is the back garden of the second house on Elm Road.", "behind"),
    ("The rear garden of Ash House, with a shed in it.", "behind"),
    ("The front garden of the white house on Elm Road.", "in_front_of"),
])
def test_the_side_named_by_the_sought_x_of_y(text: str, relation: str) -> None:
    """Before: "the back garden of X" was only on X's grounds (near); the back garden lies
    behind its house."""
    interp, _ = interpret(text)
    assert interp.anchors[0].relation == relation, interp.anchors
