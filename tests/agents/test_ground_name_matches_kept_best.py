"""Grounding class of issue 11: an object matched twice by a name phrase (by the phrase as
written, and by the phrase without its class noun) keeps the better of its two scores, and of
objects the shorter phrase matches equally, the one the phrase as written matches best is the
place named (no seed picks among them). Before, the first, lower score was kept: "inside the
Tarrow Abbey grounds" lost the abbey itself (its name a poor match of the whole phrase) to a
church whose alt_name only holds the words. Invented map."""

from __future__ import annotations

from shapely.geometry import box

from tests.agents.invented_maps import tagged, world
from worlds_flow.agents.grounding.names import name_match
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.sws.state import StructuredWorldState


def _town() -> StructuredWorldState:
    return world([
        tagged("w:abbey", box(0, 0, 120, 100), amenity="school",
               name="Tarrow Abbey of Saint Brannoc and the Holy Well",
               alt_name="Tarrow Abbey School"),
        tagged("w:church", box(300, 0, 340, 40), amenity="place_of_worship",
               name="Church and College of Saint Ebba",
               alt_name="Church of Tarrow Abbey Lodge"),
        tagged("w:pitch", box(40, 30, 70, 50), leisure="pitch", sport="soccer"),
        tagged("w:pitch2", box(305, 50, 335, 70), leisure="pitch", sport="soccer"),
    ], "namebest01")


def test_the_better_match_of_an_object_is_kept() -> None:
    hits = name_match(_town(), "Tarrow Abbey grounds", [0])
    assert hits and hits[0][0].id == "w:abbey", hits
    assert "w:church" not in {o.id for o, _s in hits}, hits


def test_the_abbey_is_the_place_at_every_seed() -> None:
    sws = _town()
    text = "Inside the Tarrow Abbey grounds, there's a small football pitch."
    interp, parse = interpret(text)
    for seed in range(3):
        g = ground(interp, parse, sws, seed=seed, instruction=text)
        assert [o.id for v in g.anchor_objects.values() for o in v] == ["w:abbey"], \
            g.anchor_objects
        assert g.candidates[0].object_id == "w:pitch", g.candidates
