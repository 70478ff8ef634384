"""A stated count of targets in a generic place (issue 11, monaco-unseen-v5/011: "Four ponds sit
in the small park off X; go to the biggest of the four"): of the parks the phrase finds, the one
that holds that many ponds is the park meant, so the biggest pond of another park is no
candidate of the pick. Invented sentence and map."""

from __future__ import annotations

from shapely.geometry import LineString, box

from tests.agents.invented_maps import mapped, world
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret


def test_the_place_holding_the_stated_count_is_the_one_meant() -> None:
    """Before: all three parks stood for "the small park", and the big pond of the east park
    led as the largest of the four matching."""
    sws = world([
        mapped("osm:way/1", LineString([(-100, -10), (400, -10)]),
               {"highway": "residential", "name": "Rue Verte"}),
        mapped("osm:way/2", box(0, 0, 60, 60), {"leisure": "park"}),
        mapped("osm:way/3", box(100, 0, 180, 60), {"leisure": "park"}),
        mapped("osm:way/4", box(220, 0, 280, 60), {"leisure": "park"}),
        mapped("osm:way/10", box(5, 5, 15, 15), {"natural": "water", "water": "pond"}),
        mapped("osm:way/11", box(25, 5, 37, 17), {"natural": "water", "water": "pond"}),
        mapped("osm:way/12", box(40, 30, 50, 40), {"natural": "water", "water": "pond"}),
        mapped("osm:way/13", box(110, 5, 150, 45), {"natural": "water", "water": "pond"}),
    ], "ponds0000001")
    text = "Three ponds sit in the small park off Rue Verte; go to the biggest of the three."
    interp, parse = interpret(text)
    g = ground(interp, parse, sws, seed=0, instruction=text)
    park = next(p for p in g.anchor_objects if "park" in p)
    assert [o.id for o in g.anchor_objects[park]] == ["osm:way/2"], g.anchor_objects
    assert g.candidates[0].object_id == "osm:way/11", g.candidates
    # Guard: with no group stated, every park found still stands for the phrase
    text = "The biggest pond in the small park off Rue Verte."
    interp, parse = interpret(text)
    g = ground(interp, parse, sws, seed=0, instruction=text)
    park = next(p for p in g.anchor_objects if "park" in p)
    assert len(g.anchor_objects[park]) > 1, g.anchor_objects
