"""Reading classes that blind set 16 found misread (issue 11), on invented sentences: a
"between" whose pair is already closed does not split a later "the X and Y" name; a focusing
"only" / "just" before a predicative adjective; a field sport before "ground" / "field" names
a pitch; a part of a car park named for its owner ("at the back of the Lidl car park") holds a
vehicle in the owner's parking;
a feature coordinated after a "has / with" phrase that a relation cut ("that has a van parked
in front of it and the flat roof") is the target's too."""

from __future__ import annotations

import pytest

from tests.agents.reading_views import flat_anchors
from worlds_flow.agents.heuristic_interpret import parse_instruction


@pytest.mark.parametrize(("text", "name"), [
    ("A grey car in between a white van and a blue car, in the car park of the Horse and Groom "
     "on Mill Road.", "Horse and Groom"),
    ("The red hatchback parked between two vans behind the Plough and Harrow.",
     "Plough and Harrow"),
])
def test_a_closed_between_leaves_a_paired_name_whole(text: str, name: str) -> None:
    got = flat_anchors(text)
    assert any(p == name for p, _r in got), got
    assert not any(p in name.split(" and ") for p, _r in got), got


def test_an_open_between_still_names_two_places() -> None:
    got = flat_anchors("The blue car parked between the Odeon and Boots.")
    assert ("Odeon", "between") in got and ("Boots", "between") in got, got


@pytest.mark.parametrize(("text", "size"), [
    ("This is the playground beside the church hall. It is only small, with a slide.", "small"),
    ("The house on Kent Street. It's just tiny and white.", "small"),
    ("This is the pond behind the school. It is only small.", "small"),
])
def test_a_focusing_adverb_before_a_predicate_size(text: str, size: str) -> None:
    assert parse_instruction(text).attributes.get("size") == size, \
        parse_instruction(text).attributes


def test_only_as_a_determiner_word_states_no_size() -> None:
    p = parse_instruction("It is the only red car in the row behind the bank.")
    assert "size" not in p.attributes and p.attributes.get("colour") == "red", p.attributes


@pytest.mark.parametrize(("text", "sport"), [
    ("A cricket ground behind the church on Elm Road.", "cricket"),
    ("The rugby field next to the leisure centre.", None),
    ("The hockey ground at the end of Park Lane.", None),
    ("A baseball field beside the high school.", "baseball"),
])
def test_a_field_sport_before_ground_names_a_pitch(text: str, sport: str | None) -> None:
    p = parse_instruction(text)
    assert (p.target_class, p.target_subtype) == ("pitch", sport), (p.target_class,
                                                                     p.target_subtype)


def test_a_ground_of_no_sport_stays_open_land() -> None:
    p = parse_instruction("The grass field behind the church.")
    assert p.target_class == "grass", p.target_class


@pytest.mark.parametrize(("text", "owner"), [
    ("A black car parked at the back of the Lidl car park next to the bottle bank.", "Lidl"),
    ("The red hatchback at the front of the Morrisons car park on Park Road.", "Morrisons"),
    ("A silver estate car in the far corner of the Aldi car park.", "Aldi"),
])
def test_a_part_of_a_named_car_park_holds_the_vehicle(text: str, owner: str) -> None:
    got = flat_anchors(text)
    assert (owner, "in_parking_of") in got and not any(p == "car park" for p, _r in got), got


def test_a_vehicle_behind_a_named_car_park_is_placed_beside_it() -> None:
    got = flat_anchors("A black car parked behind the Lidl car park.")
    assert ("car park", "behind") in got and ("Lidl", "in_parking_of") in got, got


@pytest.mark.parametrize(("text", "key", "value"), [
    ("The house on Mill Lane that has a blue car parked in front of it and the flat roof.",
     "roof_shape", "flat"),
    ("The shop on Kent Street with a bench outside it and a red roof.", "roof_colour", "red"),
    ("The bungalow that has a hedge in front of it and a gabled roof, next to the church.",
     "roof_shape", "gable"),
])
def test_a_feature_coordinated_after_a_placed_thing_is_the_targets(text: str, key: str,
                                                                   value: str) -> None:
    p = parse_instruction(text)
    assert p.attributes.get(key) == value, p.attributes


def test_a_map_object_coordinated_after_a_placed_thing_is_no_feature() -> None:
    got = flat_anchors("The house that has a van in front of it and the church behind it.")
    assert any(p == "church" for p, _r in got), got
