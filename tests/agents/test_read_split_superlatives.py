"""A superlative split around its noun ("the closest park to X") takes the anchor after "to" /
"from" also when that anchor is a name, and also when the noun carries an "of" phrase before it
("the closest park of that size to X"): blind munich-unseen-v2 (issue 11) read both as "near X",
so the nearer look-alike of the wrong size passed and the stated ranking was lost."""

from __future__ import annotations

import pytest

from worlds_flow.agents.heuristic_interpret import parse_instruction


@pytest.mark.parametrize(("text", "kind", "phrase"), [
    ("The closest park to Hale Square.", "closest_to", "Hale Square"),
    ("the nearest bench to Carver Street, by the wall", "closest_to", "Carver Street"),
    ("The furthest tree from Orchard House.", "farthest_from", "Orchard House"),
])
def test_a_split_superlative_is_measured_from_a_named_anchor(
        text: str, kind: str, phrase: str) -> None:
    p = parse_instruction(text)
    assert p.superlative is not None and p.superlative[0] == kind and \
        p.superlative[1] is not None and p.anchors[p.superlative[1]].phrase == phrase, p


@pytest.mark.parametrize(("text", "kind", "phrase"), [
    ("A pond of about 900 m2, the closest pond of that size to the chapel.", "closest_to",
     "chapel"),
    ("It is the nearest garden of about that size to Linden Road.", "closest_to", "Linden Road"),
    ("The farthest house of the terrace from the church.", "farthest_from", "church"),
])
def test_a_split_superlative_whose_noun_carries_an_of_phrase_keeps_its_anchor(
        text: str, kind: str, phrase: str) -> None:
    p = parse_instruction(text)
    assert p.superlative is not None and p.superlative[0] == kind and \
        p.superlative[1] is not None and phrase in p.anchors[p.superlative[1]].phrase, p


def test_no_noun_phrase_before_to_still_gives_no_split_superlative() -> None:
    p = parse_instruction("The closest I got to the car park was the gate.")
    assert p.superlative is None or p.superlative[1] is None, p
