"""Held-out set 30's British vehicle words, shaded colours and sizes (issue 11): a people
carrier, an MPV, a four-by-four, a car named by its doors or seats ("a two-door", "a
seven-seater") are vehicles of their type; a van's or pickup's model ("a white Transit", "Ford
Transit") says the type as its noun would, and "sat" places it rather than ending a name.
Invented sentences, one failure class per test."""

from __future__ import annotations

import pytest

from worlds_flow.agents.heuristic_interpret import interpret


@pytest.mark.parametrize(("text", "vtype", "colour"), [
    ("Silver people carrier on the drive of the vicarage on Tallow Road", "van", "silver"),
    ("Red MPV parked outside the post office on Tallow Road", "van", "red"),
    ("Black four-by-four by the post office on Tallow Road", "suv", "black"),
    ("Blue three-door by the post office on Tallow Road", None, "blue"),
    ("Grey eight-seater by the post office on Tallow Road", None, "gray"),
])
def test_british_body_words_name_a_vehicle(text: str, vtype: str | None, colour: str) -> None:
    i, _p = interpret(text)
    assert i.target_class == "vehicle", i
    assert i.attributes.get("vehicle_type") == vtype and i.attributes.get("colour") == colour, i


@pytest.mark.parametrize("text", [
    "Yellow Ford Transit sat by the gate of Ormsby Timber Yard",
    "A yellow Transit sat by the gate of Ormsby Timber Yard",
    "yellow ford transit parked by the gate of Ormsby Timber Yard",
    "Yellow Mercedes Sprinter parked by the gate of Ormsby Timber Yard",
])
def test_a_van_model_says_the_vehicle_type(text: str) -> None:
    i, _p = interpret(text)
    assert i.target_class == "vehicle", i
    assert i.attributes.get("vehicle_type") == "van" and i.attributes.get("colour") == "yellow", i
    assert all("Transit" not in a.phrase and "Sprinter" not in a.phrase for a in i.anchors), i


@pytest.mark.parametrize(("text", "vtype"), [
    ("White pick-up by the post office on Tallow Road", "truck"),
    ("Blue HGV by the post office on Tallow Road", "truck"),
    ("Orange tipper by the post office on Tallow Road", "truck"),
    ("Cream campervan by the post office on Tallow Road", "van"),
    ("Red convertible by the post office on Tallow Road", None),
])
def test_british_trade_and_body_words_name_a_vehicle(text: str, vtype: str | None) -> None:
    i, _p = interpret(text)
    assert i.target_class == "vehicle" and i.attributes.get("vehicle_type") == vtype, i


@pytest.mark.parametrize(("text", "vtype"), [
    ("Grey Nissan Qashqai by the gate of Ormsby Timber Yard", "suv"),
    ("a grey qashqai by the gate of Ormsby Timber Yard", "suv"),
    ("Silver Ford Galaxy by the gate of Ormsby Timber Yard", "van"),
    ("Black Porsche Cayenne by the gate of Ormsby Timber Yard", "suv"),
])
def test_an_suv_or_people_carrier_model_says_its_type(text: str, vtype: str) -> None:
    i, _p = interpret(text)
    assert i.target_class == "vehicle" and i.attributes.get("vehicle_type") == vtype, i


def test_a_car_model_stays_a_car() -> None:
    i, _p = interpret("Yellow Ford Fiesta sat by the gate of Ormsby Timber Yard")
    assert i.target_class == "vehicle" and "vehicle_type" not in i.attributes, i


# --- colours with a shade or a tint --------------------------------------------------------
@pytest.mark.parametrize(("text", "key", "colour"), [
    ("Small hatchback, pale silvery blue, parked by the gate of Ormsby Timber Yard", "colour",
     "light blue"),
    ("Small hatchback, light greeny blue, parked by the gate of Ormsby Timber Yard", "colour",
     "light blue"),
    ("Small hatchback, dark navy, parked by the gate of Ormsby Timber Yard", "colour",
     "dark blue"),
    ("The cottage with the dark slate roof across the lane from Ormsby Timber Yard",
     "roof_colour", "dark gray"),
])
def test_a_shade_or_tint_before_a_colour_shades_it(text: str, key: str, colour: str) -> None:
    i, _p = interpret(text)
    assert i.attributes.get(key) == colour, i


@pytest.mark.parametrize(("words", "colour"), [
    ("pale blue", "light blue"), ("deep red", "dark red"), ("metallic blue", "blue"),
    ("matt black", "black"), ("light brown", "beige"), ("metallic", "silver"),
])
def test_pale_deep_and_a_paint_finish_before_a_hue(words: str, colour: str) -> None:
    i, _p = interpret(f"A {words} hatchback by the gate of Ormsby Timber Yard")
    assert i.attributes.get("colour") == colour, i


def test_a_house_with_its_roof_stated_has_its_colour_on_the_walls() -> None:
    i, _p = interpret("The cream cottage with the dark slate roof beside Ormsby Timber Yard")
    assert i.attributes.get("wall_colour") == "beige" and "colour" not in i.attributes, i
    assert i.attributes.get("roof_colour") == "dark gray", i


# --- a vehicle's colour said apart from its noun phrase --------------------------------------
@pytest.mark.parametrize(("text", "colour"), [
    ("A long estate car in dark red, parked by the gate of Ormsby Timber Yard", "dark red"),
    ("A hatchback painted in yellow on Tallow Road by the post office", "yellow"),
    ("Counting the cars parked along Tallow Road its the second one from the right, silver",
     "silver"),
])
def test_a_colour_said_apart_is_the_vehicles(text: str, colour: str) -> None:
    i, _p = interpret(text)
    assert i.target_class == "vehicle" and i.attributes.get("colour") == colour, i


def test_a_name_after_in_is_no_colour() -> None:
    i, _p = interpret("The hatchback in White Hart Lane by the post office")
    assert "colour" not in i.attributes, i


# --- a building's surfaces listed as facts ---------------------------------------------------
def test_a_roof_shape_before_the_roofs_colour_is_the_roofs() -> None:
    i, _p = interpret("Shed with a flat dark green roof behind Ormsby Timber Yard")
    assert i.attributes.get("roof_shape") == "flat", i
    assert i.attributes.get("roof_colour") == "dark green", i


def test_a_listed_brick_colour_is_the_walls() -> None:
    i, _p = interpret("House; three storeys; yellow brick; next to Ormsby Timber Yard")
    assert i.attributes.get("wall_colour") == "yellow" and "colour" not in i.attributes, i
    assert i.attributes.get("material") == "brick", i
