"""A skate park is the map's pitch for skateboarding (leisure=pitch, sport=skateboard; issue 11,
vancouver-unseen-v9 017), as a bike park is the cycling one: read by its head word alone it was a
park, and the park around it led. Invented sentences."""

from __future__ import annotations

import pytest

from worlds_flow.agents.heuristic_interpret import interpret


@pytest.mark.parametrize("text", [
    "The skate park in Tarrow Fields, just off Mill Road.",
    "Find the small skatepark behind the leisure centre on Quayle Street.",
])
def test_a_skate_park_is_the_skateboard_pitch(text: str) -> None:
    i, _p = interpret(text)
    assert (i.target_class, i.target_subtype) == ("pitch", "skateboard"), i
