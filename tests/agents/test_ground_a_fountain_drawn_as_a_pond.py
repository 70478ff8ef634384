"""A fountain the map draws as a water area ("Chafariz dos Poveiros": natural=water, water=pond)
is a fountain by its name's class word, as "X Merkurbrunnen" is: the subtype fact holds for it
as for an amenity=fountain (issue 11, porto_centre-unseen-v7 003: the pond's subtype fact was
0.1, so the Reasoners asked of the fountain node 53 m off, and the Judge committed it).
Invented map."""

from __future__ import annotations

from shapely.geometry import Point, box

from tests.agents.invented_maps import tagged, world
from worlds_flow.agents.grounding.kinds import subtype_fact
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.sws.classify import classify_point


def _world():
    return world([
        tagged("w:square", box(0, 0, 60, 40), highway="pedestrian", area="yes",
               name="Largo Novo"),
        tagged("w:basin", box(10, 10, 18, 18), natural="water", water="pond",
               name="Chafariz do Largo"),
        tagged("w:pond", box(40, 10, 48, 18), natural="water", water="pond"),
        tagged("n:fountain", Point(30, 30), classify_point, amenity="fountain",
               name="Fonte do Largo"),
    ], "chafariz01")


def test_a_pond_named_as_a_fountain_is_a_fountain() -> None:
    """Before: 0.1 (a pond, no fountain); an unnamed pond stays no fountain."""
    sws = _world()
    assert subtype_fact(sws.get("w:basin"), "fountain") == 1.0
    assert subtype_fact(sws.get("w:pond"), "fountain") < 1.0


def test_the_fountain_basin_leads() -> None:
    """Before: the fountain node, of no area, led the basin of the stated size."""
    text = "Right in the middle of Largo Novo. It's the one fountain there, about 64 m2."
    sws = _world()
    interp, parse = interpret(text)
    for seed in range(2):
        g = ground(interp, parse, sws, seed=seed, instruction=text)
        assert g.candidates[0].object_id == "w:basin", g.candidates
        assert g.candidates[1].score < g.candidates[0].score - 0.2, g.candidates
