"""A vehicle in or on the driveway of a place is in that place's own parking (issue 11, the
American register of held-out set 31), as one "on the drive of X" is; what else stands by a
driveway is only beside the place. Invented sentences."""

from __future__ import annotations

import pytest

from worlds_flow.agents.heuristic_interpret import interpret


@pytest.mark.parametrize("text", [
    "Red sedan in the driveway of the house with the big hedge on Tallow Close",
    "Blue pickup parked on the driveway of Ormsby Lodge",
])
def test_a_vehicle_in_a_driveway_is_in_its_parking(text: str) -> None:
    i, _p = interpret(text)
    assert i.target_class == "vehicle", i
    assert i.anchors[0].relation == "in_parking_of", i


def test_a_shed_by_a_driveway_is_beside_the_place() -> None:
    i, _p = interpret("the shed by the driveway of Ormsby Lodge")
    assert [(a.phrase, a.relation) for a in i.anchors] == [("Ormsby Lodge", "next_to")], i
