"""Australian, Irish and Indian English relation phrases (issue 11, heldout32): "beside to X"
is beside X, "down / out the back of X" is behind X, "(way) down the end of X" is at its end,
and the typed "acros from X" is across from it. Invented sentences."""

from __future__ import annotations

import pytest

from worlds_flow.agents.heuristic_interpret import interpret


@pytest.mark.parametrize(("text", "phrase", "relation"), [
    ("Grey car parked beside to Ormsby Bakery on Tallow Road", "Ormsby Bakery", "next_to"),
    ("The shed down the back of the Ormsby Arms", "Ormsby Arms", "behind"),
    ("Blue van out the back of Ormsby Bakery", "Ormsby Bakery", "behind"),
    ("The shed way down the end of Tallow Lane", "Tallow Lane", "at_end_of"),
    ("A white van down the far end of Tallow Lane", "Tallow Lane", "at_end_of"),
    ("Grey car parked acros from Ormsby Bakery", "Ormsby Bakery", "across_from"),
])
def test_a_regional_relation_phrase_reads_as_its_standard_form(text: str, phrase: str,
                                                               relation: str) -> None:
    i, _p = interpret(text)
    found = [a for a in i.anchors if a.phrase == phrase]
    assert found and found[0].relation == relation, i
