"""A place said first holds what a later sentence seeks, its holding verb after its own placing
phrase: "Only one of the two lawns beside the railway station has a tree on it. Go to that
tree." Blind helsinki-unseen-v7 010 (issue 11): the lawns were only near the tree, and "beside
the railway station" was read as placing the tree within 3 m of the station, so the tree on the
lawn 12 m off was no candidate. The lawns hold the tree; what placed them places it near.
Invented sentences and map."""

from __future__ import annotations

import pytest
from shapely.geometry import Point, box

from tests.agents.invented_maps import building, tagged, world
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.sws.classify import classify_area, classify_point

TEXT = "Just one of the two lawns next to the train station has a tree on it. Find that tree."


@pytest.mark.parametrize("text", [
    TEXT,
    "One of the three lawns behind the old museum has a tree on it. Go to that tree please.",
])
def test_the_place_said_first_holds_the_target_and_its_phrase_places_it_near(text: str) -> None:
    interp, parse = interpret(text)
    assert interp.target_class == "tree"
    rel = {a.head_class == "grass": a.relation for a in parse.anchors}
    assert rel == {True: "inside", False: "near"}, parse.anchors


def test_a_holding_verb_right_after_the_place_still_holds() -> None:
    interp, parse = interpret("The lawn has a tree on it. Find that tree.")
    assert interp.target_class == "tree"
    assert [(a.head_class, a.relation) for a in parse.anchors] == [("grass", "inside")]


def test_the_tree_on_the_lawn_by_the_place_is_the_candidate() -> None:
    objs = [
        building("osm:way/1", box(0, 0, 60, 40), use="train_station"),
        tagged("osm:way/2", box(70, 0, 110, 30), classify_area, landuse="grass"),  # 10 m off
        tagged("osm:way/3", box(0, 50, 40, 80), classify_area, landuse="grass"),  # 10 m off
        tagged("osm:way/4", box(200, 0, 240, 30), classify_area, landuse="grass"),  # far
        tagged("osm:node/10", Point(95, 15), classify_point, natural="tree"),  # on lawn 2
        tagged("osm:node/11", Point(220, 15), classify_point, natural="tree"),  # on the far lawn
        tagged("osm:node/12", Point(63, 20), classify_point, natural="tree"),  # by the station
    ]
    sws = world(objs, "lawns0001")
    interp, parse = interpret(TEXT)
    g = ground(interp, parse, sws, seed=0, instruction=TEXT)
    assert g.candidates[0].object_id == "osm:node/10", g.candidates
