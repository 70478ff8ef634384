"""The street of an address is a map fact of the target (issue 11): "the seven-storey building
with a Hollin Street address" is the one whose addr:street is Hollin Street, not the bigger
seven-storey block beside the street with no address on it (nor one addressed on another
street). Before: the street was read as a place the target is near, and the block nearest it
came first. Blind munich-unseen-v8 012 ("with a Max-Joseph-Str. address"). Invented map."""

from __future__ import annotations

from shapely.geometry import LineString, box

from tests.agents.invented_maps import building, tagged, world
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.sws.classify import classify_line
from worlds_flow.sws.state import StructuredWorldState

ADDRESSED = "osm:way/10"


def _map() -> StructuredWorldState:
    objs = [
        tagged("osm:way/1", LineString([(0, 0), (300, 0)]), classify_line,
               highway="residential", name="Hollin Street"),
        tagged("osm:way/2", LineString([(0, 120), (300, 120)]), classify_line,
               highway="residential", name="Garrow Road"),
        # the addressed one, 12 m off the street
        building(ADDRESSED, box(40, 12, 70, 40), "yes", 7,
                 **{"addr:street": "Hollin Street", "addr:housenumber": "4"}),
        # a bigger seven-storey block right by the street, no address mapped
        building("osm:way/11", box(120, 4, 170, 40), "yes", 7),
        # a seven-storey block addressed on the other street
        building("osm:way/12", box(200, 6, 240, 40), "yes", 7,
                 **{"addr:street": "Garrow Road", "addr:housenumber": "9"}),
    ]
    return world(objs, "hollin01")


def _top(text: str) -> str:
    interp, parse = interpret(text)
    g = ground(interp, parse, _map(), seed=0, instruction=text)
    return g.candidates[0].object_id


def test_the_reading_says_the_street_is_the_address() -> None:
    interp, _parse = interpret("The seven-storey building with a Hollin Street address.")
    assert interp.attributes.get("address_street") == "Hollin Street"
    interp, _parse = interpret("The seven-storey building on Hollin Street.")
    assert "address_street" not in interp.attributes


def test_a_street_address() -> None:
    assert _top("The seven-storey building with a Hollin Street address.") == ADDRESSED


def test_an_address_on_a_street() -> None:
    assert _top("A seven-storey building with an address on Hollin Street.") == ADDRESSED
