"""A name in another language names the place as its main name does: a bilingual city maps each
street as pieces that all carry both names (Helsinki's Eteläranta is also name:sv Södra Kajen).
Blind helsinki-unseen-v7 001 (issue 11): the loader kept no name:sv, so "at Södra Kajen" fell
to a fuzzy match on a bandstand's Swedish address 160 m away, and the named basin 30 m from the
quay failed 'near'. Invented map, names kept by the loader's own rule (`names_of`)."""

from __future__ import annotations

from shapely.geometry import LineString, Point, box

from tests.agents.invented_maps import tagged, world
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.sws.classify import classify_area, classify_line, classify_point, names_of
from worlds_flow.sws.model import WorldObject


def _quay(oid: str, line: LineString) -> WorldObject:
    return tagged(oid, line, classify_line, highway="secondary", name="Rantakatu",
                **{"name:fi": "Rantakatu", "name:sv": "Strandgatan"})


def test_a_street_named_in_its_other_language_is_every_piece_of_it() -> None:
    objs = [
        _quay("osm:way/1", LineString([(0, 0), (150, 0)])),
        _quay("osm:way/2", LineString([(150, 0), (300, 0)])),
        _quay("osm:way/3", LineString([(300, 0), (450, 0)])),
        # the named pond 25 m off the far piece; a bandstand whose Swedish address is alike
        tagged("osm:node/10", Point(420, -25), classify_point, natural="water",
             name="Sorsalampi", **{"name:sv": "Ankdammen"}),
        tagged("osm:way/11", box(0, 150, 10, 160), classify_area, building="yes",
             name="Soittolava", **{"addr:street:sv": "Strandvägen", "addr:street": "Puistotie"}),
        tagged("osm:way/12", box(100, -60, 110, -50), classify_area, natural="water",
             water="basin"),
    ]
    sws = world(objs, "strandgatan01", origin=(60.17, 24.95))
    text = "Sorsalampi - is that the small pond at Strandgatan? That's where the drone should go."
    interp, parse = interpret(text)
    g = ground(interp, parse, sws, seed=0, instruction=text)
    quay = next(a for a in g.anchors if "Strandgatan" in a.phrase)
    assert {"osm:way/1", "osm:way/2", "osm:way/3"} <= set(quay.object_ids), quay
    top = g.candidates[0]
    assert top.object_id == "osm:node/10", g.candidates


def test_language_names_are_name_fields_and_other_name_keys_are_not() -> None:
    tags = {"name": "Rantakatu", "name:sv": "Strandgatan", "alt_name:sv": "Strandvägen",
            "name:zh-Hant": "X", "name:etymology": "a shore", "name:etymology:wikidata": "Q1"}
    assert names_of(tags) == {"name": "Rantakatu", "name:sv": "Strandgatan",
                              "alt_name:sv": "Strandvägen", "name:zh-Hant": "X"}
