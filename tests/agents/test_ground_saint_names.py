"""A name written in English or abbreviated is the map's name in its own language: "St John
Nepomuk church" is the church the map names "Sankt Johann Nepomuk" (the saint written one way,
the first name two edits off within the typo budget), "Strasse" is "Straße". Blind
munich-unseen-v7 002 (issue 11): the named church grounded to nothing and a church 433 m off was
committed. Invented map, names kept by the loader's own rule (`names_of`)."""

from __future__ import annotations

from shapely.geometry import LineString, box

from tests.agents.invented_maps import tagged, world
from worlds_flow.agents.grounding.names import name_match, saint_folded
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.sws.classify import classify_area, classify_line
from worlds_flow.sws.state import StructuredWorldState

CHURCH = "osm:way/10"


def _map() -> StructuredWorldState:
    objs = [
        tagged("osm:way/1", LineString([(0, 0), (200, 0)]), classify_line,
               highway="pedestrian", name="Kornblumer Straße"),
        tagged("osm:way/2", LineString([(200, 0), (400, 0)]), classify_line,
               highway="pedestrian", name="Kornblumer Straße"),
        tagged(CHURCH, box(250, 5, 270, 35), classify_area, building="church",
               amenity="place_of_worship", religion="christian",
               name="Sankt Johann Brennwalder"),
        tagged("osm:way/11", box(60, 5, 80, 35), classify_area, building="church",
               amenity="place_of_worship", religion="christian", name="Heilig Kreuz"),
        tagged("osm:way/12", box(120, 40, 140, 60), classify_area, building="church",
               amenity="place_of_worship", religion="christian", name="St. Petrus"),
    ]
    return world(objs, "kornblumer01", origin=(48.14, 11.57))


def test_a_saint_and_a_first_name_written_in_english() -> None:
    text = "St John Brennwalder church on Kornblumer Strasse, please - can you find it?"
    interp, parse = interpret(text)
    g = ground(interp, parse, _map(), seed=0, instruction=text)
    assert g.candidates[0].object_id == CHURCH, g.candidates


def test_saint_written_out_names_the_abbreviated_one_exactly() -> None:
    hits = name_match(_map(), "Saint Petrus", [0])
    assert [o.id for o, _s in hits] == ["osm:way/12"]
    assert hits[0][1] == 1.0


def test_a_street_abbreviation_at_the_end_is_no_saint() -> None:
    assert saint_folded("sankt johann nepomuk") == "st johann nepomuk"
    assert saint_folded("saint peter") == saint_folded("skt peter") == "st peter"
    assert saint_folded("elm saint") == "elm saint"


def test_a_class_noun_dropped_leaves_no_other_word_within_the_typo_budget() -> None:
    objs = [
        tagged("osm:way/1", box(0, 0, 60, 60), classify_area, building="hotel",
               name="Corvala Bay"),
        tagged("osm:way/2", box(200, 0, 210, 10), classify_area, building="hotel",
               name="Corvala Beach Hotel"),
    ]
    sws = world(objs, "corvala01", origin=(43.74, 7.43))
    # "corvala bay hotel" is 3 edits off "corvala beach hotel" (budget 3), but "bay" is no
    # variant of "beach": no typo match, so the name's shorter forms decide (`anchors`)
    assert name_match(sws, "Corvala Bay hotel building", [0]) == []


def test_an_abbreviated_saint_a_possessive_and_a_hyphen_name_the_church() -> None:
    """"St. Marrow's-Kellby" is the church the map names "Saint Marrows Kellby Church": the
    saint written one way, the possessive and the hyphen only punctuation, the class noun the
    phrase leaves out one more word of the name (vancouver-unseen-v9 016's class)."""
    objs = [
        tagged("osm:way/1", box(0, 0, 30, 40), classify_area, building="church",
               amenity="place_of_worship", religion="christian",
               name="Saint Marrows Kellby Church"),
        tagged("osm:way/2", box(100, 0, 130, 40), classify_area, building="church",
               amenity="place_of_worship", religion="christian", name="Kellby Chapel"),
        tagged("osm:way/3", LineString([(0, 60), (300, 60)]), classify_line,
               highway="footway", name="St. Marrow's Walk"),
    ]
    sws = world(objs, "marrows01", origin=(49.28, -123.12))
    hits = name_match(sws, "St. Marrow's-Kellby", [0])
    assert [o.id for o, _s in hits][:1] == ["osm:way/1"], hits
