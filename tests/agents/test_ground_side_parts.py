"""A part on one side of a whole, grounded (issue 11): "the northern tower of X" is the tower
inside X on its north side, not any tower near X. Invented sentences and map."""

from __future__ import annotations

import pytest
from shapely.geometry import box

from tests.agents.invented_maps import mapped, world
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret


@pytest.mark.parametrize(("text", "expected"), [
    ("the northern tower of Holm Chapel", "w:north"),
    ("the southern tower of Holm Chapel", "w:south"),
])
def test_the_tower_on_the_stated_side_of_the_whole_leads(text: str, expected: str) -> None:
    """Before: both towers were only 'near' the chapel, so the side picked neither."""
    sws = world([
        mapped("w:chapel", box(0, 0, 40, 80), {"building": "church",
                                                "amenity": "place_of_worship",
                                                "name": "Holm Chapel"}),
        mapped("w:north", box(10, 65, 30, 80), {"building": "yes", "man_made": "tower"}),
        mapped("w:south", box(10, 0, 30, 15), {"building": "yes", "man_made": "tower"}),
        mapped("w:other", box(60, 100, 80, 120), {"building": "yes"}),
    ], f"fixl37b-side-parts-{expected}")
    interp, parse = interpret(text)
    g = ground(interp, parse, sws, seed=0, instruction=text)
    assert g.candidates and g.candidates[0].object_id == expected, g.candidates
    assert "satisfies all" in g.candidates[0].justification, g.candidates
