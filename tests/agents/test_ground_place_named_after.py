"""Blind porto-unseen-v7 005 (issue 11): "the little playground inside the garden on Largo de
Soares dos Reis": of the gardens around the named place, the one the map names after it
("Jardim do Largo de Soares dos Reis") is the garden said, not the nearer nameless ones, so the
playground inside it is the target. Invented sentence and map."""

from __future__ import annotations

from shapely.geometry import LineString, box

from tests.agents.invented_maps import tagged, world
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.sws.classify import classify_area, classify_line

TEXT = "The little playground inside the garden on Tanners Row."


def test_the_garden_named_after_the_place_is_the_one_said() -> None:
    """Three nameless gardens stand nearer the street than Tanners Row Gardens (8 m off).
    Before: they were the garden said (the named one came fourth, left out), so the playground
    in it was inside no garden said."""
    objs = [
        tagged("osm:way/1", LineString([(0, 0), (200, 0)]), classify_line, name="Tanners Row",
               highway="residential"),
        tagged("osm:way/2", box(10, 1, 30, 20), classify_area, leisure="garden"),
        tagged("osm:way/3", box(40, 2, 60, 20), classify_area, leisure="garden"),
        tagged("osm:way/5", box(70, 3, 90, 20), classify_area, leisure="garden"),
        tagged("osm:way/4", box(100, 8, 160, 50), classify_area, leisure="garden",
               name="Tanners Row Gardens"),
        tagged("osm:way/10", box(180, 2, 190, 10), classify_area, leisure="playground"),
        tagged("osm:way/11", box(120, 10, 130, 16), classify_area, leisure="playground"),
    ]
    sws = world(objs, "namedafter1")
    interp, parse = interpret(TEXT)
    g = ground(interp, parse, sws, seed=0, instruction=TEXT)
    assert g.anchor_objects["garden"][0].id == "osm:way/4", g.anchor_objects
    assert g.candidates[0].object_id == "osm:way/11", g.candidates
