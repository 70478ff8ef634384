"""A name and a street number heading the description before a colon are the target's own
address (issue 11): "Alphamarkt 3: four storeys of offices, across from St. Gerold." is the
four-storey office building at number 3 whose addr:street is Alphamarkt, not the one nearer
the church at another number. Before: the heading was taken for a form field's label and
dropped, and the office block nearest the church came first. The street may be a square or a
market on the map (a named plaza), so its name is matched to addr:street as said. Blind
munich-unseen-v10 008 ("Rindermarkt 1: ..."). Invented map and sentences."""

from __future__ import annotations

from shapely.geometry import box

from tests.agents.invented_maps import building, tagged, world
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.sws.state import StructuredWorldState

TEXT = "Alphamarkt 3: four storeys of offices, across from St. Gerold."
ADDRESSED = "osm:way/10"


def _map() -> StructuredWorldState:
    return world([
        tagged("osm:way/1", box(0, 0, 60, 40), area="yes", highway="pedestrian",
               name="Alphamarkt"),
        tagged("osm:way/2", box(70, 50, 100, 80), amenity="place_of_worship",
               building="church", name="St. Gerold"),
        # the addressed one, 14 m from the church
        building(ADDRESSED, box(70, 10, 90, 36), "office", 4,
                 **{"addr:street": "Alphamarkt", "addr:housenumber": "3"}),
        # a four-storey office block right by the church at another number
        building("osm:way/11", box(104, 52, 124, 78), "office", 4,
                 **{"addr:street": "Alphamarkt", "addr:housenumber": "5"}),
    ], "headaddr01")


def test_the_heading_is_the_targets_address() -> None:
    interp, _parse = interpret(TEXT)
    assert interp.target_class == "building", interp
    assert interp.attributes.get("address") == "3", interp.attributes
    assert interp.attributes.get("address_street") == "Alphamarkt", interp.attributes
    assert all("Alphamarkt" not in a.phrase for a in interp.anchors), interp.anchors


def test_a_label_before_a_colon_stays_a_label() -> None:
    interp, _parse = interpret("Platform 9: the small shelter by Elm Road.")
    assert "address" not in interp.attributes, interp.attributes


def test_the_addressed_building_leads() -> None:
    interp, parse = interpret(TEXT)
    for seed in range(3):
        g = ground(interp, parse, _map(), seed=seed, instruction=TEXT)
        assert g.candidates[0].object_id == ADDRESSED, g.candidates[:3]
