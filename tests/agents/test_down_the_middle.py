"""A strip "down the middle of" a way runs along it ("the grass median down the middle of X
Blvd"), as "in the middle of" a road is (heldout31 #3; invented sentences)."""

from __future__ import annotations

import pytest

from tests.agents.reading_views import anchors_of


@pytest.mark.parametrize(("text", "phrase"), [
    ("the strip of grass down the middle of Penhallow Avenue", "Penhallow Avenue"),
    ("a row of trees running up the centre of Tilbury Road", "Tilbury Road"),
])
def test_down_the_middle_of_a_way_is_along_it(text: str, phrase: str) -> None:
    got = anchors_of(text)
    assert (phrase, "along") in [(p, r) for p, r, _c in got], got
