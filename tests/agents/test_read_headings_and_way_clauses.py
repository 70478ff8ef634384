"""Headings and way clauses that end at a colon (issue 11, blind helsinki-unseen-v7): "On X at the
corner of Y: the small lawn ...", "Walk north on X and turn right into Y: the ...". Invented
sentences, one failure class per test."""

from __future__ import annotations

from tests.agents.reading_views import flat_anchors
from worlds_flow.agents.heuristic_interpret import parse_instruction


def test_a_locating_opener_ended_by_a_colon_sets_off_the_sought_object() -> None:
    text = "On Elm Road at the corner of Oak Lane: the small lawn by the Old Mill, about 90 m2."
    p = parse_instruction(text)
    assert p.target_class == "grass" and p.attributes.get("size") == "small", (p.target,
                                                                               p.attributes)
    got = flat_anchors(text)
    assert {("Elm Road", "along"), ("Oak Lane", "at_corner_of")} <= set(got), got
    # Guard: an opener ended by its comma is read as before
    p = parse_instruction("On Elm Road, the small lawn by the Old Mill: about 90 m2.")
    assert p.target_class == "grass", p.target


def test_the_street_walked_before_a_turn_is_passed_through() -> None:
    for text in ("Walk north on Elm Road and turn right into Oak Lane: the small lawn by the "
                 "library.",
                 "Head down Elm Road, then turn left into Oak Lane; the small lawn by the "
                 "library."):
        got = flat_anchors(text)
        assert ("Oak Lane", "along") in got, (text, got)
        assert "Elm Road" not in [phrase for phrase, _ in got], (text, got)
    # Guard: a way with no colon or semicolon runs on, its first street read as before
    got = flat_anchors("Walk north on Elm Road and turn right into Oak Lane and find the small "
                       "lawn by the library.")
    assert ("Elm Road", "along") in got, got


def test_a_lower_case_name_heading_is_the_street_that_points_back_to() -> None:
    text = "marjan kotikuja: the five-storey block, tallest on that street"
    p = parse_instruction(text)
    assert (p.target_class, p.attributes.get("levels")) == ("building", "5"), p.target
    got = flat_anchors(text)
    assert got == [("marjan kotikuja", "along")], got
    # Guard: a heading of known words is a field's label, no place
    p = parse_instruction("drop-off point: the grey van")
    assert p.target_class == "vehicle" and not p.anchors, p.anchors


def test_a_place_where_a_named_bridge_lands_then_a_dash_sets_off_the_sought_object() -> None:
    text = ("Elm Quay, where Ostbrücke lands on the harbour side - a lawn of about 400 m2 right "
            "against the bridge.")
    p = parse_instruction(text)
    assert p.target_class == "grass" and p.target_name is None, (p.target, p.target_name)
    got = flat_anchors(text)
    # the -s verb after "where NAME" ends the name; "the bridge" is the bridge named before it
    assert ("Ostbrücke", "next_to") in got and ("Elm Quay", "near") in got, got
    assert not any(phrase in ("bridge", "Ostbrücke lands") for phrase, _ in got), got
    # Guard: a dash after a name with no "where" clause sets off the named target's description
    p = parse_instruction("Elm Quay - the long street by the harbour.")
    assert p.target_name == "Elm Quay", p.target_name


def test_the_held_object_meant_not_the_place_that_has_it_is_sought_beside_it() -> None:
    text = ("Elm Chapel has a lawn right beside it, the biggest of the three lawns round the Old "
            "Mill. The lawn, not the chapel.")
    p = parse_instruction(text)
    assert (p.target_class, p.target_name) == ("grass", None), (p.target, p.target_name)
    assert p.superlative is not None and p.superlative[0] == "largest", p.superlative
    got = flat_anchors(text)
    assert ("Elm Chapel", "next_to") in got and ("Old Mill", "near") in got, got
    # Guard: with no sentence saying which is meant, the named place is read as before
    p = parse_instruction("Elm Chapel has a lawn right beside it.")
    assert p.target_name == "Elm Chapel", (p.target, p.target_name)
