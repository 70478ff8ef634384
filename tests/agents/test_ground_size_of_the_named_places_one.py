"""A size stated against "the NAME one" (issue 11, vancouver-unseen-v9 017: "The skate park in
X, about a third the size of the Hastings Park one"): "one" stands for the target's kind, so
the yardstick is the thing of that kind at the place so named, not the place; read as the
park's area, the share asked for a skate park the size of a sports ground. Invented sentences
on an invented map."""

from __future__ import annotations

import pytest
from shapely.geometry import LineString, box

from tests.agents.invented_maps import mapped, world
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.sws.state import StructuredWorldState

TEXT = "The skate park in Tarrow Fields, about a third the size of the Kestrel Park one."


@pytest.fixture(scope="module")
def parks() -> StructuredWorldState:
    """'Kestrel Park' (12000 m²) holding a 1200 m² skate park; 'Tarrow Fields' (20000 m²),
    by Mill Road, holding a 400 m² and a 4000 m² skate park."""
    return world([
        mapped("w:kp", box(1000, 0, 1120, 100), {"leisure": "park", "name": "Kestrel Park"}),
        mapped("w:kps", box(1050, 50, 1090, 80), {"leisure": "pitch", "sport": "skateboard"}),
        mapped("w:tf", box(0, 0, 200, 100), {"leisure": "park", "name": "Tarrow Fields"}),
        mapped("w:small", box(10, 10, 30, 30), {"leisure": "pitch", "sport": "skateboard"}),
        mapped("w:large", box(100, 10, 180, 60), {"leisure": "pitch", "sport": "skateboard"}),
        mapped("w:mr", LineString([(0, -5), (200, -5)]), {"highway": "residential",
                                                         "name": "Mill Road"}),
    ], "size-of-the-named-places-one")


def test_the_named_places_one_is_read_as_such() -> None:
    interp, _parse = interpret(TEXT)
    assert interp.attributes.get("area_against", "").endswith(" x the Kestrel Park one"), interp


def test_the_yardstick_is_the_one_of_the_kind_at_the_place(parks: StructuredWorldState) -> None:
    """A third of the 1200 m² skate park asks about 400 m²: the small one (a third of the
    park's 12000 m² asks the large one's 4000 m²)."""
    interp, parse = interpret(TEXT)
    for seed in range(3):
        g = ground(interp, parse, parks, seed=seed, instruction=TEXT)
        assert g.candidates and g.candidates[0].object_id == "w:small", g.candidates
        assert "w:kps" not in {c.object_id for c in g.candidates}, g.candidates
