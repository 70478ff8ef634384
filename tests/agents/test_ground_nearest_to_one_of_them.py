"""'The one nearest X' where X is itself one of the kind sought (issue 11, porto-unseen-v8 019
"of the four memorials in the garden, the one nearest the Y -- not that one itself, the one
beside it"): the reference object is never a member of the set the distance superlative ranks.
Counted in, it was the nearest to itself (0 m): grounding ranked the reference first, and the
Reasoners' "is it the closest of the set?" check failed the true nearest (number 2 of the set,
behind the reference), so the Judge took a farther one.
"""

from __future__ import annotations

from shapely.geometry import Point, box

from tests.agents.invented_maps import mapped, world
from worlds_flow.agents.geometric_requests import parse_geo
from worlds_flow.agents.geometry import check_relation
from worlds_flow.agents.heuristic_ask import ask
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.records import Outcome
from worlds_flow.sws.state import StructuredWorldState

_MEMORIAL = {"historic": "memorial"}


def _park() -> StructuredWorldState:
    return world([
        mapped("w:park", box(0, 0, 200, 120), {"leisure": "park", "name": "Jardim das Oliveiras"}),
        mapped("n:ref", Point(50, 60), {**_MEMORIAL, "name": "O Pescador"}),
        mapped("n:beside", Point(80, 60), {**_MEMORIAL, "name": "A Ceifeira"}),
        mapped("n:mid", Point(120, 60), {**_MEMORIAL, "name": "O Poeta"}),
        mapped("n:far", Point(180, 60), {**_MEMORIAL, "name": "Os Remadores"}),
    ], "p40-memorials")


TEXT = ("In the Oliveiras garden there are four memorials; go to the one nearest the O Pescador "
        "-- not that one itself, the one beside it.")


def test_the_nearest_to_a_member_is_another_member() -> None:
    sws = _park()
    interp, parse = interpret(TEXT)
    assert interp.superlative is not None and interp.superlative.kind == "closest_to", interp
    for seed in range(3):
        g = ground(interp, parse, sws, seed=seed, instruction=TEXT)
        ranked = [c.object_id for c in g.candidates if c.object_id != "n:ref"]
        assert ranked[0] == "n:beside", g.candidates


def test_the_closest_check_does_not_count_the_reference() -> None:
    """The Reasoner's superlative check of the true nearest passes: the reference object is not
    among the 'others' it is ranked against."""
    sws = _park()
    interp, parse = interpret(TEXT)
    g = ground(interp, parse, sws, seed=0, instruction=TEXT)
    reqs = ask(interp, g.anchors, g.candidates, sws, reasoner_id="r0")
    sup = [r for r in reqs if r.object_id == "n:beside" and "closest_to" in r.question]
    assert sup, reqs
    for r in sup:
        geo = parse_geo(r.question)
        assert geo is not None
        rel, ids, param = geo
        out, _conf, why = check_relation(sws.get("n:beside"), [sws.get(i) for i in ids], rel,
                                         param, sws)
        assert out is Outcome.PASS, why
