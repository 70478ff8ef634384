"""A side and a part noun written with capitals ("the North East Tower of X", "the East Wing of
X") are still the part on that side of X (issue 11): read as one name running into X's, the
whole was sought near that name. Invented sentences; the grounding of the capitalised forms is
in test_part_sides.py beside the lower-case ones."""

from __future__ import annotations

import pytest

from worlds_flow.agents.heuristic_interpret import parse_instruction


@pytest.mark.parametrize(("text", "whole", "relations", "side"), [
    ("the North East Tower of Holm Chapel", "Holm Chapel", {"inside"}, "northeast"),
    ("The Northern Tower of Holm Chapel", "Holm Chapel", {"inside"}, "north"),
    ("the East Wing of Marlow House", "Marlow House", {"inside"}, "east"),
    ("South-West Spire of Holm Chapel, please", "Holm Chapel", {"inside"}, "southwest"),
    ("the West Annex of Marlow House", "Marlow House", {"attached_to", "west_of"}, None),
])
def test_a_capitalised_side_part_is_the_part_on_that_side(text: str, whole: str,
                                                          relations: set[str],
                                                          side: str | None) -> None:
    """Before: 'North East Tower of Holm Chapel' was one name, the chapel sought near it."""
    p = parse_instruction(text)
    assert p.target_class == "building", (p.target, p.target_class)
    assert {(a.phrase, a.relation) for a in p.anchors} == {(whole, r) for r in relations}, \
        p.anchors
    assert [(o.n, o.side) for o in p.ordinals] == ([(1, side)] if side else []), p.ordinals


def test_a_capitalised_side_part_with_no_whole_stays_a_name() -> None:
    """Guard: "the East Wing" with no "of X" may be the map's own name for it."""
    p = parse_instruction("Fly to the East Wing.")
    assert p.target_name == "East Wing" or any(a.phrase == "East Wing" for a in p.anchors), p
