"""Heldout35 class (issue 11): two streets named together after "at" ("the corner house at
Elm Road and Oak Street", "parked at Elm Road and Oak Street") are where they meet: the target
is at their corner, one `at_corner_of` anchor with the second street. Read before, each street
was a way the target runs along. "On A and B" stays two streets. Invented sentences."""

from __future__ import annotations

import pytest

from worlds_flow.agents.heuristic_interpret import interpret

CORNERS = (
    "The red car outside the corner house at Elm Road and Oak Street",
    "A white van parked at Tanner Lane and Brook Street, by the post box",
    "The bakery at Mill Road and Station Street, with a green awning",
)


@pytest.mark.parametrize("text", CORNERS)
def test_two_streets_after_at_are_their_corner(text: str) -> None:
    interp, _ = interpret(text)
    roads = [a for a in interp.anchors if a.cls == "road" and a.named]
    assert len(roads) == 1, interp.anchors
    assert roads[0].relation == "at_corner_of" and roads[0].second is not None, roads


def test_two_streets_after_on_stay_two_ways() -> None:
    interp, _ = interpret("The red car on Elm Road and Oak Street")
    assert [a.relation for a in interp.anchors] == ["along", "along"], interp.anchors
