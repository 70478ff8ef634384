"""A target called by the English name the map gives it beside its own (name:en): "Puppet
Theatre Museum (the Puppenmuseum), just off X" names a museum mapped as a point (tourism=museum)
whose main name is German and whose name:en is the words said. The class a name's head word
reads ("Museum": a building) is only the name's (`_class_from_name`), so the named object's
class is sought, as when the words are its main name. Blind munich-unseen-v9 004 (issue 11): the
head word's class held because only the main name was compared, so the buildings round the
square were the candidates and the museum was none. Invented map."""

from __future__ import annotations

from shapely.geometry import Point, box

from tests.agents.invented_maps import tagged, world
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.sws.classify import classify_area, classify_point


def test_a_point_named_in_english_is_the_target_not_the_buildings_by_it() -> None:
    objs = [
        tagged("osm:way/1", box(0, 0, 80, 80), classify_area, highway="pedestrian",
               area="yes", name="Kornplatz"),
        tagged("osm:node/2", Point(95, 40), classify_point, tourism="museum",
               name="Puppenmuseum", **{"name:en": "Puppet Museum", "name:de": "Puppenmuseum"}),
        *[tagged(f"osm:way/{10 + k}", box(85 + 30 * k, 30, 105 + 30 * k, 50), classify_area,
                 building="yes") for k in range(4)],
        tagged("osm:way/20", box(85, -40, 105, -20), classify_area, building="yes"),
    ]
    sws = world(objs, "puppets01", origin=(48.137, 11.575))
    text = "Puppet Museum (the Puppenmuseum), just off Kornplatz"
    interp, parse = interpret(text)
    g = ground(interp, parse, sws, seed=0, instruction=text)
    assert g.candidates and g.candidates[0].object_id == "osm:node/2", g.candidates
