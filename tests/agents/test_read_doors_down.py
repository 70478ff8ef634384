"""A count of doors from a place (issue 11, held-out set 7): "two doors down from X" is the
second building from X, and X (or what "it" names: "that's the bank - it's the one two doors down
from it") is an anchor near the target, the ordinal's anchor. Invented sentences."""

from __future__ import annotations

from worlds_flow.agents.heuristic_interpret import parse_instruction


def test_doors_down_from_a_place_count_buildings_from_it() -> None:
    p = parse_instruction("The cottage three doors up from the post office.")
    assert [(a.phrase, a.relation) for a in p.anchors] == [("post office", "near")], p.anchors
    assert [(o.n, o.unit, o.anchor) for o in p.ordinals] == [(3, "building", 0)], p.ordinals
    p = parse_instruction("The house two buildings down from the pub.")
    assert [a.phrase for a in p.anchors] == ["pub"], p.anchors


def test_doors_from_it_count_from_the_object_it_names() -> None:
    p = parse_instruction("The shop on Elm Road. It's not the one with the clock - that's the "
                          "bank - it's the small one two doors down from it.")
    assert [a.phrase for a in p.anchors] == ["Elm Road", "bank"], p.anchors
    assert [(o.n, o.anchor) for o in p.ordinals] == [(2, 1)], p.ordinals
