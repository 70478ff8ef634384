"""Failure classes found by blind set 11 (the plain CityNav annotator register), each read on
invented sentences (issue 11)."""

from __future__ import annotations

import pytest

from tests.agents.reading_views import flat_anchors


@pytest.mark.parametrize(("text", "side"), [
    ("It is the small shed to the right of the footpath near the allotments.", "right_of"),
    ("this is the hut to the left of the towpath.", "left_of"),
])
def test_to_the_side_of_a_way_places_the_target_beside_it(text: str, side: str) -> None:
    """"to the left of the path" puts the target beside the way (its side), where "on the left
    side of X Road" puts it on the road's kerb (along)."""
    assert flat_anchors(text)[0][1] == side, flat_anchors(text)


def test_on_the_side_of_a_road_stays_along_it() -> None:
    text = "A blue car parked on the left side of Fenwick Road."
    assert flat_anchors(text) == [("Fenwick Road", "along")], flat_anchors(text)
