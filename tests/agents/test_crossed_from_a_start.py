"""A route that starts "From X" and looks or walks straight across a road or a square puts the
target across from X, even from a part of X ("From the front doors of X look straight across
the square"); a car make with its lower-case body word ("a grey Volvo estate") is the car, no
housing estate's name (heldout31 #29; invented sentences)."""

from __future__ import annotations

import pytest

from tests.agents.reading_views import anchors_of
from worlds_flow.agents.heuristic_interpret import parse_instruction


@pytest.mark.parametrize(("text", "phrase"), [
    ("From the front door of Kessock Library look straight across the square, a red van",
     "Kessock Library"),
    ("From Alder Mill look straight across the road, the white cottage", "Alder Mill"),
    ("From the front entrance of Ellery School look across the road to the blue van",
     "Ellery School"),
])
def test_crossing_from_the_start(text: str, phrase: str) -> None:
    got = anchors_of(text)
    assert (phrase, "across_from") in [(p, r) for p, r, _c in got], got


@pytest.mark.parametrize("text", [
    "a green Skoda estate parked outside Marlow Hall",
    "the silver Audi estate by the bus stop on Fenby Road",
])
def test_a_make_with_its_body_word_is_the_car(text: str) -> None:
    p = parse_instruction(text)
    assert p.target_class == "vehicle", (p.target, p.target_class)
    assert all("estate" not in a.phrase.lower() for a in p.anchors), anchors_of(text)
