"""An ordinal counted from an anchor by an object noun outside the count units ("the second
tree from the fountain", "the third bench from the gate of X": from X, what the gate belongs to,
as the golds anchor a gate): the n-th of those nouns counted from the object after "from", as
"the second house from the fountain" is. Before, a unit word ("house", "car") gave the count and
the anchor, another object noun gave neither. Invented sentences."""

from __future__ import annotations

import pytest

from worlds_flow.agents.heuristic_interpret import interpret


@pytest.mark.parametrize(("text", "n", "unit", "anchor"), [
    ("the second tree from the fountain", 2, "tree", "fountain"),
    ("The third bench from the gate of Brindle Park", 3, "bench", "brindle park"),
    ("Find the 4th oak from the bandstand on Orwell Green", 4, "tree", "bandstand"),
    ("the 2nd statue from the chapel", 2, "statue", "chapel"),
    ("the first one from the fountain, a small cherry tree", 1, None, "fountain"),
])
def test_a_count_from_an_object_is_an_ordinal_from_that_anchor(
        text: str, n: int, unit: str | None, anchor: str) -> None:
    i, _ = interpret(text)
    assert [(o.n, o.unit, o.side) for o in i.ordinals] == [(n, unit, None)], i.ordinals
    o = i.ordinals[0]
    assert o.anchor is not None and anchor in i.anchors[o.anchor].phrase.lower(), i.anchors


@pytest.mark.parametrize("text", [
    "the second tree from the right in the row along Tamsin Walk",
    "the third house from the corner of Elm Road",
])
def test_counts_from_a_side_or_with_a_unit_are_read_as_before(text: str) -> None:
    i, _ = interpret(text)
    assert len(i.ordinals) == 1, i.ordinals


def test_what_is_seen_from_a_place_is_no_count() -> None:
    """"the first thing you see from the bridge": where one looks from, not a count."""
    i, _ = interpret("the first thing you see from the bridge is a tall red mast")
    assert not i.ordinals, i.ordinals
