"""Attribute words, comparatives and point relations (issue 11, held-out set 6, classes D, E and
F): texting sizes ("lil"), any "<thing>-shaped", how a material is left ("bare concrete"),
vehicles named by their body ("box truck"), "the wider one" and waiting "at the bus stop".
Invented sentences, one failure class per test."""

from __future__ import annotations

from tests.agents.reading_views import anchors_of
from worlds_flow.agents.heuristic_interpret import parse_instruction


def test_a_texting_size_word_is_a_size() -> None:
    p = parse_instruction("its the lil green hut next to the pond lol")
    assert (p.target_class, p.attributes.get("size")) == ("building", "small"), p.attributes


def test_any_thing_shaped_word_is_a_shape() -> None:
    p = parse_instruction("The lawn in front of the library, heart-shaped, beside a bench.")
    assert (p.target_class, p.attributes.get("shape")) == ("grass", "heart_shaped"), p.attributes
    p = parse_instruction("A pear-shaped pond behind the school.")
    assert (p.target_class, p.attributes.get("shape")) == ("water", "pear_shaped"), p.attributes
    assert parse_instruction("An L-shaped block on Elm Road.").attributes.get("shape") == \
        "l_shaped"


def test_a_left_bare_material_in_a_fragment_is_the_material() -> None:
    p = parse_instruction("The car park next to the station: three levels, exposed concrete.")
    assert (p.attributes.get("levels"), p.attributes.get("material")) == ("3", "concrete"), \
        p.attributes


def test_a_vehicle_named_by_its_body_has_its_type_and_colour() -> None:
    p = parse_instruction("A red box truck parked on Mill Road outside the bakery.")
    assert (p.target_class, p.attributes.get("vehicle_type"), p.attributes.get("colour")) == (
        "vehicle", "truck", "red"), p.attributes
    p = parse_instruction("the grey delivery van behind the pub")
    assert (p.attributes.get("vehicle_type"), p.attributes.get("colour")) == ("van", "gray")


def test_the_wider_one_picks_the_widest() -> None:
    p = parse_instruction("The path across the meadow by the mill, the wider one of the pair.")
    assert p.superlative is not None and p.superlative[0] == "widest", p.superlative
    p = parse_instruction("Two lanes run behind the church; find the narrower of them.")
    assert p.superlative is not None and p.superlative[0] == "narrowest", p.superlative


def test_waiting_at_a_bus_stop_is_near_it() -> None:
    anchors = anchors_of("A white coach waiting at the bus stop on Mill Road.")
    assert ("bus stop", "near", "road") in anchors, anchors
    assert ("Mill Road", "along", "road") in anchors, anchors


def test_a_closing_fragment_after_another_nouns_comma_is_that_nouns() -> None:
    """Guard: the sentence's last fragment counts, but not one set off right after another
    object's noun ("... there are two vans, blue and red.")."""
    p = parse_instruction("This is a grey house, in the yard next to it there are two vans, blue "
                          "and red.")
    assert p.attributes.get("colour") == "gray" and "wall_colour" not in p.attributes, \
        p.attributes


def test_a_count_before_a_superlative_picks_that_many() -> None:
    """(counts, outside whole reading) "I want the three largest": three of the group."""
    p = parse_instruction("Of all the sheds behind the farmhouse, I want the three largest.")
    assert (p.count, p.superlative and p.superlative[0]) == (3, "largest"), p


def test_one_ordinal_of_a_plural_group_picks_one() -> None:
    p = parse_instruction("Of the terraced houses along Elm Road, pick the third from the left.")
    assert p.count == 1 and [o.n for o in p.ordinals] == [3], p
    p = parse_instruction("The two red cars in the 3rd row of the car park.")
    assert p.count == 2, p  # Guard: a row is where the group stands, no pick
