"""One place named twice: "On X, the Y walking street, five trees stand in a row. The one
closest to A": the apposition restates the place (X and Y are its two languages' names) and says
its kind (a walking street is a pedestrian street). Blind helsinki-unseen-v7 011 (issue 11): the
apposition became a name of its own ('walking street') and the target's name, and the kind was
sought away from the street both names hold, so the superlative ranked every tree along the
street, not the five on its pedestrian piece. Invented sentences and map."""

from __future__ import annotations

from shapely.geometry import LineString, Point, box

from tests.agents.invented_maps import tagged, world
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.agents.reading.restated import restated_places
from worlds_flow.sws.classify import classify_area, classify_line, classify_point
from worlds_flow.sws.model import WorldObject

TEXT = ("On Strandgatan, the Rantakatu walking street, four trees stand in a row. The one "
        "closest to Kauppahalli, please.")


def test_the_apposition_restates_the_place_and_says_its_kind() -> None:
    interp, parse = interpret(TEXT)
    assert interp.target_class == "tree" and interp.target_name is None
    kinds = {(a.phrase, a.named, a.head_class, a.head_subtype) for a in parse.anchors}
    assert ("walking street", False, "plaza", "pedestrian") in kinds, parse.anchors
    assert {"Strandgatan", "Rantakatu"} <= {a.phrase for a in parse.anchors if a.named}


def test_only_an_apposition_of_a_name_and_a_kind_is_a_restatement() -> None:
    for text in ("On Elm Street, the Green Cafe sits next to a red car.",
                 "The car on Main Street, the Bond Street end, is red.",
                 "Near the hotel, the Ritz bar, a tree."):
        assert restated_places(text) == text


def _tree(oid: str, x: float, y: float) -> WorldObject:
    return tagged(oid, Point(x, y), classify_point, natural="tree")


def test_the_superlative_ranks_the_group_on_the_kind_of_piece_said() -> None:
    names = {"name": "Rantakatu", "name:sv": "Strandgatan"}
    objs = [
        tagged("osm:way/1", LineString([(0, 0), (100, 0)]), classify_line, highway="residential",
             **names),
        tagged("osm:way/2", box(100, -10, 250, 10), classify_area, highway="pedestrian",
             area="yes", **names),
        tagged("osm:way/3", LineString([(250, 0), (350, 0)]), classify_line,
             highway="residential", **names),
        tagged("osm:way/4", box(100, 60, 200, 80), classify_area, highway="pedestrian", area="yes"),
        tagged("osm:way/5", box(30, -40, 60, -15), classify_area, building="retail",
             name="Kauppahalli"),
        *(_tree(f"osm:node/{10 + i}", x, 0) for i, x in enumerate((120, 150, 180, 210))),
        _tree("osm:node/20", 60, 6), _tree("osm:node/21", 80, 6),  # along the road piece
        _tree("osm:node/22", 150, 70),  # on the other pedestrian area
    ]
    sws = world(objs, "strandgatan02", origin=(60.17, 24.95))
    interp, parse = interpret(TEXT)
    g = ground(interp, parse, sws, seed=0, instruction=TEXT)
    kind = next(a for a in g.anchors if a.phrase == "walking street")
    assert kind.object_ids == ("osm:way/2",), kind
    assert g.candidates[0].object_id == "osm:node/10", g.candidates
