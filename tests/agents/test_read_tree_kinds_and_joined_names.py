"""Trees by their kind and names joined by "and" (issue 11, held-out set 7): "the huge old oak"
is a tree, while "oak grove road" and "Elm Close" stay street names; "the Rose and Crown" is one
name, while "between the Odeon and Boots" and "Birchfield Road and Wellington Road" name two.
Invented sentences, one failure class per test."""

from __future__ import annotations

from tests.agents.reading_views import anchors_of, flat_anchors
from worlds_flow.agents.heuristic_interpret import parse_instruction


def test_a_tree_kind_is_a_tree_but_not_inside_a_street_name() -> None:
    p = parse_instruction("Can you spot the big old beech in the churchyard, by the gate?")
    assert (p.target_class, p.target_subtype, p.attributes.get("size")) == (
        "tree", "beech", "large"), p.target
    anchors = anchors_of("the white van on willow road near the corner of oak grove road")
    assert [a for a, _r, _c in anchors] == ["willow road", "oak grove road"], anchors


def test_the_a_and_b_is_one_name() -> None:
    anchors = anchors_of("The bench next to the Horse and Groom on Mill Lane.")
    assert [a for a, _r, _c in anchors] == ["Horse and Groom", "Mill Lane"], anchors
    # Guards: between two places, and two street names, stay two
    flat = flat_anchors("The kiosk between the Odeon and Boots.")
    assert [a for a, _r in flat] == ["Odeon", "Boots"], flat
    flat = flat_anchors("the car at Birchfield Road and Wellington Road")
    assert [a for a, _r in flat] == ["Birchfield Road", "Wellington Road"], flat
