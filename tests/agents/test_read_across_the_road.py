"""A neighbour "on the opposite side of the road" / "across the street" in a "there is" clause
stands across the road from the target: the generic road only parts them, it is no anchor of
its own (issue 11). Invented sentences."""

from __future__ import annotations

import pytest

from tests.agents.reading_views import flat_anchors


@pytest.mark.parametrize("text", [
    "a red car parked on Mill Lane. there is a bakery on the opposite side of the road.",
    "a red car parked on Mill Lane. there is a bakery across the street.",
])
def test_a_neighbour_across_the_road_is_across_from_the_target(text: str) -> None:
    assert flat_anchors(text) == [("Mill Lane", "along"), ("bakery", "across_from")], \
        flat_anchors(text)
