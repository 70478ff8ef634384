"""A name people use that the map keeps as reg_name (a square known locally by another name,
mapped name=Lindenplatz, reg_name=Lindel) names the place as its main name does. Before, the
loader kept no reg_name, so "the fountain on the Lindel" found no square and the fountain of
another square won. Invented map, names kept by the loader's own rule (`names_of`)."""

from __future__ import annotations

from shapely.geometry import Point, box

from tests.agents.invented_maps import tagged, world
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.sws.classify import classify_area, classify_point, names_of


def test_a_regional_name_is_a_name_field() -> None:
    tags = {"name": "Lindenplatz", "reg_name": "Lindel", "reg_name:de": "Lindel",
            "name:etymology": "lime trees"}
    assert names_of(tags) == {"name": "Lindenplatz", "reg_name": "Lindel",
                              "reg_name:de": "Lindel"}


def test_a_place_found_by_its_regional_name() -> None:
    objs = [
        tagged("osm:way/1", box(0, 0, 120, 80), classify_area, place="square",
               highway="pedestrian", area="yes", name="Lindenplatz", reg_name="Lindel"),
        tagged("osm:node/2", Point(60, 40), classify_point, amenity="fountain",
               name="Rosenbrunnen"),
        tagged("osm:way/3", box(600, 0, 700, 80), classify_area, place="square",
               highway="pedestrian", area="yes", name="Lindauer Markt"),
        tagged("osm:node/4", Point(650, 40), classify_point, amenity="fountain",
               name="Marktbrunnen"),
    ]
    sws = world(objs, "regional-name01", origin=(48.14, 11.56))
    text = "The fountain in the middle of the Lindel."
    interp, parse = interpret(text)
    g = ground(interp, parse, sws, seed=0, instruction=text)
    square = next(a for a in g.anchors if "Lindel" in a.phrase)
    assert square.object_ids[:1] == ("osm:way/1",), square
    assert g.candidates[0].object_id == "osm:node/2", g.candidates
