"""'Next to' of a mapped point (issue 11, porto-unseen-v8 012 "the X statue in Y Square, right
next to the Z hotel", the statue's node 11 m from the hotel's outline): a node marks a thing
whose outline the map does not draw (a statue on its plinth, a kiosk), reaching up to
POINT_EDGE_M round it, the allowance "inside" already gives a point. Measured from the bare
point, the statue failed "next to" (gap over 9 m) for every Reasoner, and the Judge committed
to an unrelated building.
"""

from __future__ import annotations

from shapely.geometry import Point, box

from tests.agents.invented_maps import mapped, world
from worlds_flow.agents.geometry import check_relation
from worlds_flow.records import Outcome
from worlds_flow.sws.state import StructuredWorldState


def _square() -> StructuredWorldState:
    return world([
        mapped("w:square", box(0, 0, 100, 60), {"place": "square", "highway": "pedestrian",
                                                "area": "yes", "name": "Praça do Sino"}),
        mapped("w:hotel", box(100, 0, 140, 60), {"building": "hotel", "tourism": "hotel",
                                                 "name": "Hotel Aurora"}),
        mapped("n:statue", Point(89, 30), {"historic": "memorial", "memorial": "statue",
                                           "name": "Estátua do Navegador"}),
        mapped("n:far", Point(40, 30), {"historic": "memorial", "memorial": "statue",
                                        "name": "Estátua do Poeta"}),
        mapped("w:kiosk", box(75, 25, 86, 35), {"building": "kiosk"}),
    ], "p40-statue-square")


def _next_to(sws: StructuredWorldState, oid: str, anchor: str) -> Outcome:
    return check_relation(sws.get(oid), [sws.get(anchor)], "next_to", None, sws)[0]


def test_a_statue_node_11_m_from_the_hotel_is_next_to_it() -> None:
    assert _next_to(_square(), "n:statue", "w:hotel") is Outcome.PASS


def test_a_statue_node_60_m_off_is_not_and_outlines_keep_their_gap() -> None:
    """Guards: the allowance is the point's, not a wider 'next to': a statue 60 m off still
    fails, and a drawn outline 14 m off (the kiosk) is measured as drawn."""
    sws = _square()
    assert _next_to(sws, "n:far", "w:hotel") is Outcome.FAIL
    assert _next_to(sws, "w:kiosk", "w:hotel") is Outcome.FAIL


def test_an_anchor_node_is_not_widened() -> None:
    """Guard: 'the building beside the X shop' (the shop a node inside its own building): the
    buildings 11 m from the node do not pass, only the node's point as drawn is measured."""
    sws = world([
        mapped("w:shopblock", box(0, 0, 20, 20), {"building": "retail"}),
        mapped("n:shop", Point(10, 10), {"shop": "bakery", "name": "Padaria Lua"}),
        mapped("w:other", box(21, 0, 40, 20), {"building": "yes"}),
    ], "p40-shop-node")
    assert _next_to(sws, "w:other", "n:shop") is Outcome.FAIL
