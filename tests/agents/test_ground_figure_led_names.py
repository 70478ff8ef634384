"""A figure before a capitalised word is a name's, not a count (synthetic london_city-v1 009 and
013: "There is a red SUV parked in a parking area near to 3 Store; take me to that parking
area"). The reading takes "3 Store" as a generic shop, every word known; with no place named the
shops were then sought by the car parks, any shop by any car park, and the tour flew to seven
car parks across the map until the budget was spent. Invented map."""

from __future__ import annotations

import pytest
from shapely.geometry import box

from tests.agents.invented_maps import mapped, world
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.sws.state import StructuredWorldState


@pytest.fixture(scope="module")
def shops_and_lots() -> StructuredWorldState:
    """The shop named "3 Store" with a car park beside it; far off, another shop with a car park
    beside it (first by id); no name read as a name would reach either."""
    return world([
        mapped("k:three", box(0, 0, 10, 10), {"shop": "mobile_phone", "name": "3 Store"}),
        mapped("t:lot", box(20, 0, 40, 20), {"amenity": "parking", "parking": "surface"}),
        mapped("a:shop", box(900, 0, 910, 10), {"shop": "gift", "name": "Cards Galore"}),
        mapped("a:lot", box(920, 0, 940, 20), {"amenity": "parking", "parking": "surface"}),
    ], "figureled01")


TEXT = "There is a red SUV parked in a parking area near to 3 Store; take me to that parking area"


def test_a_figure_before_a_capitalised_word_is_the_named_object(
        shops_and_lots: StructuredWorldState) -> None:
    """Before: "3 Store" stood for both shops and the far lot led (first by id)."""
    interp, parse = interpret(TEXT)
    assert [a.named for a in parse.anchors] == [False], parse.anchors  # every word known
    for seed in range(3):
        g = ground(interp, parse, shops_and_lots, seed=seed, instruction=TEXT)
        assert [o.id for o in g.anchor_objects["3 Store"]] == ["k:three"], g.anchor_objects
        assert g.candidates[0].object_id == "t:lot", g.candidates


def test_a_count_before_a_plural_stays_a_count(shops_and_lots: StructuredWorldState) -> None:
    """"near 3 stores" names nothing, whatever the map calls so."""
    text = "a parking area near 3 stores"
    interp, parse = interpret(text)
    g = ground(interp, parse, shops_and_lots, seed=0, instruction=text)
    assert not any(a.named for a in g.anchors), g.anchors
