"""Reading classes that blind set 22 found misread (issue 11), on invented sentences: a street
named as the road in front of an anchor building, a row of trees along the target (its edge),
a compass side opening the sentence with no article, a slip of "infront", a lower-case name of
two words, a barrier in a lower-case text, a car park named without its preposition after a
comma, and "its car park" after a named place."""

from __future__ import annotations

import pytest

from tests.agents.reading_views import flat_anchors
from worlds_flow.agents.heuristic_interpret import parse_instruction


@pytest.mark.parametrize("text", [
    "the blue van parked infornt of the Co-op",
    "the blue van parked infrnot the Co-op",
])
def test_a_slip_of_infront_is_in_front_of(text: str) -> None:
    assert flat_anchors(text) == [("Co-op", "in_front_of")], flat_anchors(text)
