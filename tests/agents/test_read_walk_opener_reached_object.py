"""A walk's opener and then the object "you reach" (issue 11): "Walking from Alpha Square
towards Beta Square, the first of the little gardens on the circle you reach." The "you reach"
after the noun phrase that follows the opener's comma is said of that phrase (the garden is
what you reach); it is not the walker's main clause, as in "Walking along X you reach the
shed". Before: the opener was read to end at "you", so the sought object was "reach" and no
target was read. Blind munich-unseen-v10 009. Invented sentences."""

from __future__ import annotations

import pytest

from worlds_flow.agents.heuristic_interpret import interpret


@pytest.mark.parametrize(("text", "cls"), [
    ("Walking from Alpha Square towards Beta Square, the first of the four little parks you "
     "reach.", "park"),
    ("Walking from Alpha Square, the first fountain you reach.", "water"),
    ("Heading from Ostrow Gate towards the river, the small chapel on the circle you reach "
     "first.", "place_of_worship"),
])
def test_the_object_you_reach_after_the_opener_is_sought(text: str, cls: str) -> None:
    interp, _parse = interpret(text)
    assert interp.target_class == cls, interp


@pytest.mark.parametrize("text", [
    "Walking along Elm Road you reach the shed.",
    "Walking along Elm Road, the path bends and you reach the shed.",
])
def test_the_walkers_own_you_reach_still_opens_the_main_clause(text: str) -> None:
    interp, _parse = interpret(text)
    assert interp.target_class == "building" and interp.target == "shed", interp
