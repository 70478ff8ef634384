"""Negations and elimination that pick the sought object (issue 11, held-out set 7): "Not the X,
the <mods> one ..." (a correction: the look-alike's class, the new modifiers), a group listed and
then one member picked ("...: a blue minibus and a white van. ...; it's the van I mean"), and
an acronym of a vehicle type ("the SUV") that is no name. Invented sentences, one failure class
per test."""

from __future__ import annotations

from worlds_flow.agents.heuristic_interpret import parse_instruction


def test_not_x_the_other_one_is_a_correction() -> None:
    p = parse_instruction("Not the black van, the green one behind the chemist on Mill Lane.")
    assert (p.target_class, p.attributes.get("colour")) == ("vehicle", "green"), p.attributes
    assert [a.phrase for a in p.anchors] == ["chemist", "Mill Lane"], p.anchors
    p = parse_instruction("Not the big house, the small one, on Elm Road.")
    assert (p.target_subtype, p.attributes.get("size")) == ("house", "small"), p.attributes


def test_a_member_picked_out_of_a_listed_group() -> None:
    p = parse_instruction("Two vans outside the pub: a blue minibus and a white transit van. "
                          "Not the minibus - I mean the transit van.")
    assert (p.count, p.attributes.get("colour")) == (1, "white"), (p.count, p.attributes)
    p = parse_instruction("There are four cars in the yard of the garage: a grey sedan, a red "
                          "coupe and two taxis. Forget the taxis; it's the coupe.")
    assert (p.count, p.attributes.get("colour")) == (1, "red"), (p.count, p.attributes)
    # Guard: a group with no member picked stays a group
    assert parse_instruction("Two cars by the shop, a red one and a blue one.").count == 2


def test_a_vehicle_acronym_is_no_name() -> None:
    p = parse_instruction("The black SUV I saw behind the Odeon.")
    assert p.attributes.get("vehicle_type") == "suv", p.attributes
    assert [a.phrase for a in p.anchors] == ["Odeon"], p.anchors
