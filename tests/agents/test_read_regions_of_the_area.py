"""A compass part of the searched area that places the target with no landmark ("two car parks
sit side by side up in the north-west"): read as the attribute ``region`` and ranked softly over
the candidates' spread, never a filter, never over a superlative (the words place the group, not
its member). Issue 11, blind london-unseen-v11 016. Invented sentences and maps."""

from __future__ import annotations

import pytest
from shapely.geometry import box

from tests.agents.invented_maps import mapped, world
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret


@pytest.mark.parametrize(("text", "region"), [
    ("Two small private car parks with asphalt surface sit side by side up in the north-west; "
     "I want the larger of the two, about 200 m2.", "northwest"),
    ("The little playground is over in the east.", "east"),
    ("Find the tennis court down in the south.", "south"),
])
def test_a_part_of_the_area_is_read_as_the_region(text: str, region: str) -> None:
    """Before: the region went unread (no anchor, no attribute)."""
    interp, _ = interpret(text)
    assert interp.attributes.get("region") == region, interp.attributes
    assert not interp.anchors, interp.anchors


@pytest.mark.parametrize("text", [
    "The playground in the north of the park.",  # a part of the park: a relation to it
    "A house with a garden in the east.",  # the garden's place, not the house's
    "There is a black car in the north. Find the white house beside the church.",  # a car's
    "The white van in the north.",  # a vehicle is sought around its context, not the area's
    "The car park in the north corner of Elm Park.",
])
def test_no_region_where_the_direction_is_of_something_else(text: str) -> None:
    interp, _ = interpret(text)
    assert "region" not in interp.attributes, interp.attributes


def _car_parks():
    """Three car parks of one size: one in the north-west, one in the middle, one in the
    south-east; and a larger one beside the north-west one, a little to its south-east."""
    return world([
        mapped("w:nw", box(0, 200, 20, 210), {"amenity": "parking"}),
        mapped("w:mid", box(100, 100, 120, 110), {"amenity": "parking"}),
        mapped("w:se", box(200, 0, 220, 10), {"amenity": "parking"}),
        mapped("w:nw-big", box(30, 185, 55, 195), {"amenity": "parking"}),
    ], "region-carparks")


def test_the_region_ranks_the_candidates_that_lie_that_way_first() -> None:
    text = "A car park up in the north-west."
    interp, parse = interpret(text)
    g = ground(interp, parse, _car_parks(), seed=0, instruction=text)
    order = [c.object_id for c in g.candidates]
    assert order[0] == "w:nw" and order.index("w:mid") < order.index("w:se"), g.candidates
    assert len(order) == 4  # a soft rank: none is dropped


def test_a_superlative_still_picks_the_member_of_the_group_the_region_places() -> None:
    """The larger of the two lies a little south-east of the smaller: the region places the
    pair, the superlative picks within it."""
    text = "Two car parks sit side by side up in the north-west; I want the larger of the two."
    interp, parse = interpret(text)
    g = ground(interp, parse, _car_parks(), seed=0, instruction=text)
    assert g.candidates[0].object_id == "w:nw-big", g.candidates


def test_the_region_lowers_what_lies_away_and_lifts_nothing() -> None:
    """A lift brought the look-alikes beside a leader already at the capped top of the scale up
    to it (london-unseen-v11 016: the untagged 204 m2 car park beside the asphalt one came within
    the asking band, passed "the largest" and was committed): no candidate scores higher for
    the region said than without it, and the one farthest from it scores lower."""
    plain, said = "A car park.", "A car park up in the north-west."
    scores = []
    for text in (plain, said):
        interp, parse = interpret(text)
        g = ground(interp, parse, _car_parks(), seed=0, instruction=text)
        scores.append({c.object_id: c.score for c in g.candidates})
    assert all(scores[1][k] <= scores[0][k] + 0.02 for k in scores[0]), scores  # jitter aside
    assert scores[1]["w:se"] < scores[0]["w:se"] - 0.05, scores
