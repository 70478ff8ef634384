"""Two of a kind introduced, one picked in a later sentence (issue 11, held-out set 28): "A red
van and a white van stand outside X. The white one is the van": "The <words> one is the <noun>"
opening a later sentence points back, as "that white one" does (`pointed_back`), to the member
said with those words; the other member's words are not the target's, and the place said for the
pair places the target. Invented sentences, one failure class per test."""

from __future__ import annotations

import pytest

from tests.agents.reading_views import flat_anchors
from worlds_flow.agents.heuristic_interpret import parse_instruction


@pytest.mark.parametrize(("text", "attrs", "anchors"), [
    ("A blue van and a white van are parked outside the chapel on Hobart Street. The white one "
     "is the van", {"colour": "white"}, {"chapel": "in_front_of", "Hobart Street": "along"}),
    ("A green car and a red car are parked beside the garage. The red one is the car I mean",
     {"colour": "red"}, {"garage": "next_to"}),
])
def test_the_member_picked_by_its_words_is_sought(text: str, attrs: dict[str, str],
                                                  anchors: dict[str, str]) -> None:
    """Before: the first member said ("a blue van") stayed the target, with its colour."""
    p = parse_instruction(text)
    assert p.target_class == "vehicle", p.target
    for k, v in attrs.items():
        assert p.attributes.get(k) == v, p.attributes
    assert dict(flat_anchors(text)) == anchors, flat_anchors(text)


def test_a_pick_no_member_has_changes_nothing() -> None:
    """"The yellow one" said of no yellow member points back to none: the first stays."""
    p = parse_instruction("A blue van and a white van are parked beside the garage. The yellow "
                          "one is the van")
    assert p.attributes.get("colour") != "white", p.attributes


@pytest.mark.parametrize(("text", "kind"), [
    ("Beside the church are two lawns, a big one and a small one with a bench. The small one is "
     "the lawn I mean", "smallest"),
    ("Opposite the school are two car parks, a small one and a big one. The big one is the car "
     "park I mean", "largest"),
])
def test_a_member_picked_by_its_size_is_a_superlative(text: str, kind: str) -> None:
    """Before: "the small one" of two said with a big one gave a size only, no pick of the
    smaller of the pair."""
    p = parse_instruction(text)
    assert p.superlative is not None and p.superlative[0] == kind, p.superlative
