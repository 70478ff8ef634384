"""The lot of a place is its parking (issue 11, the American register of held-out set 31): a
vehicle "in the lot of the bakery" is in the bakery's parking, as one "in the parking lot of
X" is; "a lot of" stays a quantity. Invented sentences."""

from __future__ import annotations

import pytest

from worlds_flow.agents.heuristic_interpret import interpret


@pytest.mark.parametrize("text", [
    "Red hatchback in the lot of the bakery on Tallow Ave",
    "Silver minivan parked at the back of the lot of Ormsby Motors",
])
def test_the_lot_of_a_place_is_its_parking(text: str) -> None:
    i, _p = interpret(text)
    assert i.target_class == "vehicle" and i.anchors[0].relation == "in_parking_of", i


def test_a_lot_of_is_still_a_quantity() -> None:
    i, _p = interpret("a lot of trees by the bakery on Tallow Ave")
    assert i.target_class == "tree" and i.anchors[0].phrase == "bakery", i
