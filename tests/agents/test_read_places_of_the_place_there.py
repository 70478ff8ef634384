"""The place's own locating phrase, said in its sentence before "the <noun> there" (issue 11,
vancouver-unseen-v8 007 "Harbour Green Park, by the Seawall. The kids' water playground there,
roughly 400 m2."). Before, the park was read as where the playground is, and "by the Seawall"
was dropped with the park's sentence. Now what that sentence says of where the place is places
the object there too (the flat reading of an anchor's anchor, as for "it"). Invented sentences
and an invented map."""

from __future__ import annotations

import pytest
from shapely.geometry import LineString, box

from tests.agents.invented_maps import tagged, world
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.sws.classify import classify_line
from worlds_flow.sws.state import StructuredWorldState

TEXT = "Alder Green Park, by the Harbourwalk. The little pond there, about 300 m2."


@pytest.mark.parametrize(("text", "anchors"), [
    (TEXT, [("Alder Green Park", "inside"), ("Harbourwalk", "near")]),
    ("Birch Park, near Elm Street. The playground there, roughly 400 m2.",
     [("Birch Park", "inside"), ("Elm Street", "near")]),
    ("Birch Park. The playground there, roughly 400 m2.", [("Birch Park", "inside")]),
])
def test_the_places_own_phrase_places_the_object_there(
        text: str, anchors: list[tuple[str, str]]) -> None:
    """Before: only the place itself ('inside'), its own 'by' / 'near' phrase dropped."""
    interp, _parse = interpret(text)
    assert [(a.phrase, a.relation) for a in interp.anchors] == anchors, interp.anchors


@pytest.fixture(scope="module")
def park() -> StructuredWorldState:
    """A park with two 300 m2 ponds, one beside the Harbourwalk along its south edge, one in its
    north corner, 150 m from the walk (the first by id)."""
    return world([
        tagged("k:park", box(0, 0, 300, 200), leisure="park", name="Alder Green Park"),
        tagged("p:a_north", box(250, 170, 270, 185), natural="water", water="pond"),
        tagged("p:b_south", box(100, 5, 120, 20), natural="water", water="pond"),
        tagged("l:walk", LineString([(0, -3), (300, -3)]), classify_line, highway="footway",
               name="Harbourwalk"),
    ], "aldergreen01")


def test_the_pond_by_the_walk_leads(park: StructuredWorldState) -> None:
    """Before: both ponds inside the park and of the size, tied; the north one (first by id) led
    as often as the one by the walk."""
    interp, parse = interpret(TEXT)
    for seed in range(4):
        g = ground(interp, parse, park, seed=seed, instruction=TEXT)
        assert g.candidates[0].object_id == "p:b_south", g.candidates
