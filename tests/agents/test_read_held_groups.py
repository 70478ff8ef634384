"""Reading a place that holds several groups (issue 11, porto-unseen-v6 013): "X holds four
ponds and three lawns. Go to the biggest of the three lawns." - "holds" / "contains" is the
verb after the name, no word of it, and of the groups listed the pick's count or noun says which
one the member is picked from (not the first listed). Invented sentences and names."""

from __future__ import annotations

import pytest

from worlds_flow.agents.heuristic_interpret import interpret


@pytest.mark.parametrize("verb", ["holds", "contains"])
def test_a_holding_verb_is_no_word_of_the_name(verb: str) -> None:
    """Before: 'Elm Green holds three ponds' read the name as 'Elm Green holds' (an unknown
    lower-case word continues a name) and the pick had no place to be inside."""
    interp, _ = interpret(f"Elm Green {verb} three ponds. Go to the biggest of them.")
    assert interp.target_class == "water", interp
    assert [(a.phrase, a.relation) for a in interp.anchors] == [("Elm Green", "inside")], interp
    assert interp.superlative is not None and interp.superlative.kind == "largest", interp


@pytest.mark.parametrize(("text", "cls"), [
    ("Rowan Square has four ponds and three lawns. Go to the biggest of the three.", "grass"),
    ("Rowan Square has two lawns and five ponds. Take the smallest of the five ponds.", "water"),
    ("Rowan Square has four ponds and three lawns. Go to the biggest of the lawns.", "grass"),
])
def test_the_pick_names_which_listed_group(text: str, cls: str) -> None:
    """Before: the first group listed was the only one a pick could be from, so 'of the
    three' (a count the first group does not have) left the square as the target."""
    interp, _ = interpret(text)
    assert interp.target_class == cls, interp
    assert [(a.phrase, a.relation) for a in interp.anchors] == [("Rowan Square", "inside")], \
        interp
    assert interp.superlative is not None, interp


def test_the_first_group_stays_when_the_pick_says_neither() -> None:
    """Guard: 'the biggest of them' after two groups keeps the first listed."""
    interp, _ = interpret("Rowan Square has four ponds and three lawns. Go to the biggest of "
                          "them.")
    assert interp.target_class == "water", interp
