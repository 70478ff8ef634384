"""A name written in English word order is the map's name in its own language: "the St Anselm
church" is the church the map names "Eglise Saint-Anselm" (the class word first, the saint
hyphenated), "the Cafe des Arts gardens" the park "Jardins du Cafe des Arts". Blind
monaco-unseen-v6 011 and 002 (issue 11): the named church and garden were no candidates (the
bus stop "Saint-Joseph" took the church's name; "gardens" read as a street).
Invented map, names kept by the loader's own rule (`names_of`)."""

from __future__ import annotations

from shapely.geometry import LineString, Point, box

from tests.agents.invented_maps import tagged, world
from worlds_flow.agents.grounding.names import class_word_swapped, name_match
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.sws.classify import classify_area, classify_line, classify_point
from worlds_flow.sws.state import StructuredWorldState

CHURCH = "osm:way/10"
GARDEN = "osm:way/20"


def _map() -> StructuredWorldState:
    objs = [
        tagged("osm:way/1", LineString([(0, 0), (400, 0)]), classify_line,
               highway="residential", name="Rue Vantelle"),
        tagged(CHURCH, box(250, 5, 270, 35), classify_area, building="church",
               amenity="place_of_worship", religion="christian", name="Eglise Saint-Anselm"),
        tagged("osm:way/11", box(272, 5, 300, 35), classify_area, landuse="cemetery",
               name="Cimetière"),
        tagged("osm:way/12", box(60, 5, 80, 35), classify_area, building="church",
               amenity="place_of_worship", religion="christian", name="Chapelle Sainte-Rosine"),
        tagged("osm:node/13", Point(120, -4), classify_point, highway="bus_stop",
               name="Saint-Anselm"),
        tagged(GARDEN, box(100, -120, 190, -40), classify_area, leisure="park",
               name="Jardins du Cafe des Arts"),
        tagged("osm:way/21", box(300, -120, 390, -40), classify_area, leisure="park",
               name="Jardins de la Fontaine Grise"),
        tagged("osm:way/22", LineString([(100, -130), (200, -130)]), classify_line,
               highway="footway"),
    ]
    return world(objs, "vantelle01", origin=(43.74, 7.42))


def _top(text: str) -> str:
    interp, parse = interpret(text)
    g = ground(interp, parse, _map(), seed=0, instruction=text)
    return g.candidates[0].object_id


def test_a_church_named_in_english_word_order() -> None:
    assert _top("The St Anselm church, next door to the small cemetery.") == CHURCH


def test_gardens_named_in_english_word_order() -> None:
    assert _top("The Cafe des Arts gardens beside the footpath.") == GARDEN


def test_the_class_word_must_agree() -> None:
    hits = name_match(_map(), "St Anselm church", [0])
    assert [o.id for o, _s in hits] == [CHURCH]
    assert class_word_swapped({"cafe des arts gardens"}, "jardins du cafe des arts")
    assert not class_word_swapped({"st anselm school"}, "eglise saint anselm")
    assert not class_word_swapped({"st anselm church"}, "eglise saint anselm nord")
