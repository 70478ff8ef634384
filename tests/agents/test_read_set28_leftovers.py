"""Classes left over from the blind held-out set 28 (issue 11): street furniture beside a parked
vehicle, a side said in a walker's frame. Invented sentences, one failure class per test."""

from __future__ import annotations

from worlds_flow.agents.heuristic_interpret import parse_instruction


def test_a_shelter_beside_a_vehicle_is_context() -> None:
    """Before: "by the bus shelter" made the shelter a next_to anchor of a parked car (the golds
    read a shelter beside a vehicle as context, as they do its neighbour cars)."""
    p = parse_instruction("the blue hatchback by the bus shelter at the top of Orrin Lane")
    assert all(a.phrase != "bus shelter" for a in p.anchors), p.anchors
    assert "bus shelter" in p.context, p.context
    assert any(a.phrase == "Orrin Lane" for a in p.anchors), p.anchors
    # Guard: a kiosk beside a shelter stands against it as one mapped object against another
    p = parse_instruction("the kiosk next to the bus shelter on Orrin Lane")
    assert any(a.phrase == "bus shelter" and a.relation == "next_to" for a in p.anchors), \
        p.anchors


def test_a_side_in_a_walkers_frame_places_no_anchor_beside_the_target() -> None:
    """Before: "you're heading up X and there are some cottages on the left" made the cottages
    a right_of anchor beside the counted one the van stands in front of (the side is the side
    of the way the cottages lie on; the van's relation is its own phrase's)."""
    p = parse_instruction("so you're heading up Parnell Street and there are some cottages on "
                          "the left, the van is parked in front of the second cottage")
    got = {(a.phrase, a.relation) for a in p.anchors}
    assert got == {("Parnell Street", "along"), ("second cottage", "in_front_of")}, got
    # Guard: with no walk told, "there is X to the left" still places the target beside X
    p = parse_instruction("The red shed at the end of Parnell Street. There is a chapel to the "
                          "left.")
    assert ("chapel", "right_of") in {(a.phrase, a.relation) for a in p.anchors}, p.anchors


def test_a_street_name_heading_of_everyday_words_is_the_street_the_target_is_on() -> None:
    """Before: "Market Street:", "Mill Road:" (every word an everyday one, the last a label's
    word) stayed a form field's label, so the street the van is on was no anchor; "Harlow
    Street:" (a name's own word) already was one."""
    for text, street in (("Market Street: the white van outside the bakery", "Market Street"),
                         ("Mill Road: the white van outside the bakery", "Mill Road")):
        p = parse_instruction(text)
        got = {(a.phrase, a.relation) for a in p.anchors}
        assert (street, "along") in got, got
        assert p.target_class == "vehicle", p.target_class
    # Guard: everyday words that end in no way word, or a label before the way word, are labels
    for text in ("Car Park: the white van outside the bakery",
                 "Target Street: the white van outside the bakery"):
        p = parse_instruction(text)
        assert {a.phrase for a in p.anchors} == {"bakery"}, (text, p.anchors)


def test_a_part_on_one_side_of_a_whole_is_sought_inside_it_on_that_side() -> None:
    """Before: "the east wing of Marlow House" sought the house itself (near its own name), and
    "the southern tower of the cathedral" a tower near the cathedral with no side."""
    p = parse_instruction("the east wing of Marlow House")
    got = {(a.phrase, a.relation) for a in p.anchors}
    assert got == {("Marlow House", "inside")}, got  # on the east side within it:
    assert [(o.n, o.side) for o in p.ordinals] == [(1, "east")], p.ordinals  # fixl38b
    assert p.target_class == "building", p.target_class
    p = parse_instruction("the southern tower of the cathedral on Quay Street")
    got = {(a.phrase, a.relation) for a in p.anchors}
    assert {("cathedral", "inside"), ("Quay Street", "along")} <= got, got
    assert [(o.n, o.side) for o in p.ordinals] == [(1, "south")], p.ordinals
    assert p.target.endswith("tower") and p.target_class == "building", p.target
    # Guard: a part with no side keeps its reading ("the centre part of X": inside X only)
    p = parse_instruction("the centre part of Marlow House")
    assert {(a.phrase, a.relation) for a in p.anchors} == {("Marlow House", "inside")}, p.anchors
