"""A building anchor known by its storey count ("Next to the eighteen-storey block on X") is the
building around X mapped with that many storeys: before, the count was dropped and the anchor
stood for the three buildings nearest X, so the patch next to a low block by X passed "next to"
and the one next to the tower failed. Issue 11 (london-unseen-v15 008). Invented sentences on an
invented map."""

from __future__ import annotations

from shapely.geometry import box

from tests.agents.invented_maps import building, mapped, world
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.agents.reading.attributes import levels_in
from worlds_flow.sws.state import StructuredWorldState

_TEXT = ("Next to the eighteen-storey block on Lindenplatz there's a small paved patch, about "
         "90 m2. Go there.")


def _town() -> StructuredWorldState:
    """The square 'Lindenplatz' (40 x 40 m) with three four-storey blocks against it and an
    eighteen-storey one 30 m off; a 90 m² paved patch against one low block (22 m from the
    square) and another against the tower (52 m from it)."""
    paved = {"highway": "pedestrian", "area": "yes"}
    objs = [mapped("w:linden", box(0, 0, 40, 40), {**paved, "name": "Lindenplatz"}),
            building("w:b1", box(42, 0, 60, 18), levels=4),
            building("w:b2", box(42, 22, 60, 40), levels=4),
            building("w:b3", box(0, 42, 18, 60), levels=4),
            building("w:tower", box(70, 0, 90, 30), levels=18),
            mapped("w:by_low", box(0, 62, 9, 72), paved),
            mapped("w:by_tower", box(92, 0, 101, 10), paved)]
    return world(objs, "storeyed01", origin=(51.5, -0.1))


def test_the_count_is_read_from_the_anchors_words() -> None:
    assert levels_in(["eighteen-storey", "block"]) == 18
    assert levels_in(["block"]) is None


def test_the_anchor_is_the_tower() -> None:
    interp, parse = interpret(_TEXT)
    g = ground(interp, parse, _town(), seed=0, instruction=_TEXT)
    assert [o.id for o in g.anchor_objects["eighteen-storey block"]] == ["w:tower"]


def test_the_patch_next_to_the_tower_leads() -> None:
    interp, parse = interpret(_TEXT)
    town = _town()
    leads = {ground(interp, parse, town, seed=s, instruction=_TEXT).candidates[0].object_id
             for s in range(3)}
    assert leads == {"w:by_tower"}, leads
