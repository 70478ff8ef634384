""""At A & B" where A is a divided road: A is mapped as two one-way carriageways of one name a
median apart, and B crosses both. The corner is where any way of A meets B, not only the way
grounding took as A's lead: a lot beside the other carriageway is at that corner too."""

from __future__ import annotations

import pytest
from shapely.geometry import LineString, box

from tests.agents.invented_maps import mapped, world
from worlds_flow.agents.geometry import check_relation
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.records import Outcome
from worlds_flow.sws.state import StructuredWorldState

LOT = {"amenity": "parking", "parking": "surface"}


@pytest.fixture(scope="module")
def divided() -> StructuredWorldState:
    """Cedar Avenue's two carriageways at y = 0 and y = -24, Fir Street crossing both at x = 0;
    a 1,300 m2 lot south of the southern carriageway (12.8 m from where it meets Fir, 34.9 m from
    where the northern one does), a 1,200 m2 lot north of the northern one, and a 3,000 m2 lot
    400 m away on Cedar Avenue."""
    road = {"highway": "primary", "oneway": "yes", "name": "Cedar Avenue"}
    return world([
        mapped("w:cedar_n", LineString([(-500, 0), (500, 0)]), road),
        mapped("w:cedar_s", LineString([(500, -24), (-500, -24)]), road),
        mapped("w:fir", LineString([(0, -400), (0, 400)]),
               {"highway": "residential", "name": "Fir Street"}),
        mapped("w:lot_south", box(8, -60, 58, -34), LOT),
        mapped("w:lot_north", box(8, 10, 48, 40), LOT),
        mapped("w:lot_far", box(400, 10, 460, 60), LOT),
    ], "divided-road-corner")


@pytest.mark.parametrize("lead", ["w:cedar_n", "w:cedar_s"])
def test_every_carriageway_counts_at_the_corner(divided: StructuredWorldState,
                                                lead: str) -> None:
    """Before: only the lead carriageway met Fir Street, so with the northern one leading the
    southern lot was 34.9 m from "the corner" against the 30 m limit."""
    ways = [divided.get(lead), divided.get("w:fir")]
    for lot in ("w:lot_south", "w:lot_north"):
        out, _conf, text = check_relation(divided.get(lot), ways, "at_corner_of", None, divided)
        assert out is Outcome.PASS, (lot, text)
    out, _conf, _text = check_relation(divided.get("w:lot_far"), ways, "at_corner_of", None,
                                       divided)
    assert out is Outcome.FAIL


def test_the_bigger_lot_at_a_divided_roads_corner(divided: StructuredWorldState) -> None:
    text = "two lots at Cedar & Fir right by the crossing -- the bigger one"
    interp, parse = interpret(text)
    leads = {ground(interp, parse, divided, seed=s, instruction=text).candidates[0].object_id
             for s in range(3)}
    assert leads == {"w:lot_south"}
