"""A street number with its street is a map fact (addr:housenumber + addr:street) of the object
at that address, whatever its class. Blind munich-unseen-v7 001 (issue 11): "Number 9 on X.
It's the multi-storey car park there" read "Number 9" as a generic building, so the car park
(a point tagged addr:housenumber=9 on X) was no candidate and a building 40 m off was
committed. Invented map, names and addresses kept by the loader's own rule (`names_of`)."""

from __future__ import annotations

from shapely.geometry import LineString, Point, box

from tests.agents.invented_maps import tagged, world
from worlds_flow.agents.grounding.addresses import mapped_numbers
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.sws.classify import classify_area, classify_line, classify_point
from worlds_flow.sws.state import StructuredWorldState

CAR_PARK = "osm:node/20"


def _map() -> StructuredWorldState:
    addr = "addr:housenumber"
    objs = [
        tagged("osm:way/1", LineString([(0, 0), (300, 0)]), classify_line,
               highway="residential", name="Quillgate Road"),
        tagged("osm:way/2", LineString([(150, -200), (150, 0)]), classify_line,
               highway="residential", name="Tansy Lane"),
        # buildings right on the road, numbered otherwise or not at all
        tagged("osm:way/10", box(20, 2, 40, 14), classify_area, building="yes"),
        tagged("osm:way/11", box(45, 2, 65, 14), classify_area, building="yes",
               **{addr: "5", "addr:street": "Quillgate Road"}),
        tagged("osm:way/12", box(70, 2, 90, 14), classify_area, building="yes"),
        # the same number on the crossing street, just round the corner
        tagged("osm:way/13", box(153, -30, 170, -10), classify_area, building="yes",
               **{addr: "7", "addr:street": "Tansy Lane"}),
        # the car park at number 7, a point set back from the road
        tagged(CAR_PARK, Point(110, 12), classify_point, amenity="parking",
               parking="multi-storey", name="Parkdeck Nord",
               **{addr: "7", "addr:street": "Quillgate Road"}),
        tagged("osm:way/21", box(200, 20, 240, 50), classify_area, amenity="parking"),
    ]
    return world(objs, "quillgate01", origin=(48.14, 11.58))


def _top(text: str) -> tuple[str, dict[str, str]]:
    interp, parse = interpret(text)
    g = ground(interp, parse, _map(), seed=0, instruction=text)
    return g.candidates[0].object_id, interp.attributes


def test_a_street_number_then_its_class_in_a_second_sentence() -> None:
    text = "Number 7 on Quillgate Road. It's the multi-storey car park there."
    interp, _parse = interpret(text)
    assert interp.target_class == "parking"
    assert interp.attributes.get("address") == "7"
    top, _attrs = _top(text)
    assert top == CAR_PARK


def test_the_number_finds_the_object_whatever_its_class() -> None:
    top, attrs = _top("Number 7 on Quillgate Road, please.")
    assert attrs.get("address") == "7"
    assert top == CAR_PARK


def test_the_number_written_before_the_street_and_after_the_target() -> None:
    interp, _p = interpret("No. 7 Quillgate Road. It's a car park.")
    assert interp.attributes.get("address") == "7"
    assert [(a.phrase, a.relation) for a in interp.anchors] == [("Quillgate Road", "along")]
    interp, _p = interpret("The car park at number 7 on Quillgate Road.")
    assert interp.attributes.get("address") == "7"
    assert [a.phrase for a in interp.anchors] == ["Quillgate Road"]
    assert _top("The car park at number 7 on Quillgate Road.")[0] == CAR_PARK


def test_mapped_numbers_read_lists_and_ranges() -> None:
    assert mapped_numbers("9") == {"9"}
    assert mapped_numbers("9;11") == {"9", "11"}
    assert mapped_numbers("7-11") == {"7", "8", "9", "10", "11"}
    assert mapped_numbers("12A") == {"12a"}


def test_the_number_written_after_the_street() -> None:
    interp, _p = interpret("The car park at Quillgate Road 7.")
    assert interp.attributes.get("address") == "7"
    assert [(a.phrase, a.relation) for a in interp.anchors] == [("Quillgate Road", "along")]
    assert _top("Quillgate Road 7, the multi-storey car park.")[0] == CAR_PARK
    # a name with a number that is no street is no address
    interp, _p = interpret("The car park next to Platform 9.")
    assert "address" not in interp.attributes


def test_an_anchor_that_is_a_street_number_is_the_object_numbered_so() -> None:
    sws = _map()
    garages = [tagged("osm:way/30", box(20, 16, 30, 24), classify_area, building="garage"),
               tagged("osm:way/31", box(66, 16, 76, 24), classify_area, building="garage")]
    sws = world([*sws.objects(), *garages], "quillgate02", origin=(48.14, 11.58))
    text = "The garage beside number 5 on Quillgate Road."
    interp, parse = interpret(text)
    g = ground(interp, parse, sws, seed=0, instruction=text)
    number = next(a for a in g.anchors if a.phrase == "number 5")
    assert number.object_ids[0] == "osm:way/11", number
    assert g.candidates[0].object_id == "osm:way/31", g.candidates


def test_a_street_number_set_off_after_the_target_is_its_own() -> None:
    interp, _p = interpret("Quillgate Road has two car parks. The one by the tall building, "
                           "number 7.")
    assert interp.attributes.get("address") == "7"
    interp, _p = interpret("The car park by number 7, with a red roof.")
    assert "address" not in interp.attributes
