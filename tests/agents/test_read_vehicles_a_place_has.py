"""The vehicles a target the map holds is said to have ("a large building ..., with a fair amount
of cars parked on the ground"): where a later sentence puts them ("The parked cars are above X and
the Y building") is where the target is, and "the ground" they are parked on is the surface, no
map object. Issue 11, CityNav dev #79. Invented sentences."""

from __future__ import annotations

import pytest

from worlds_flow.agents.heuristic_interpret import interpret


def test_where_the_vehicles_it_has_stand_is_where_it_stands() -> None:
    """Before: the later sentence was a neighbour car's (its anchors dropped) and "the ground"
    an open area the warehouse was inside."""
    interp, _ = interpret("The big warehouse with a lot of vans parked on the ground. The "
                          "parked vans are north of Elm Road and the Kiasma building.")
    got = {(a.phrase, a.relation) for a in interp.anchors}
    assert got == {("Elm Road", "north_of"), ("Kiasma building", "north_of")}, interp.anchors


@pytest.mark.parametrize("text", [
    "The red car next to a white house. The parked cars are north of Elm Road.",  # a car sought
    "The building on Mill Road. The parked cars are north of Elm Road.",  # cars it was not given
])
def test_other_vehicles_stay_the_neighbours_they_are(text: str) -> None:
    interp, _ = interpret(text)
    assert all(a.phrase != "Elm Road" for a in interp.anchors), interp.anchors
