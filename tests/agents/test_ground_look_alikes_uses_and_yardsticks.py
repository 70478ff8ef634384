"""Three classes of issue 11 seen in earlier rounds, each on a small invented map: a look-alike
ruled out by where it lies ("not the one further south"), a building word of a use as an anchor
of no name ("the car park next to a gym near X"), and a size bounded by a named object ("no
larger than X"), which is itself no candidate."""

from __future__ import annotations

import pytest
from shapely.geometry import box

from tests.agents.conftest import FRAME, obj
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.sws.prior import PriorLayer
from worlds_flow.sws.state import StructuredWorldState


def _church(oid: str, geom: box) -> object:
    return obj(oid, "place_of_worship", "christian", geom, also=("building",), building="church",
               amenity="place_of_worship")


def _world() -> StructuredWorldState:
    objs = [
        obj("osm:way/1", "park", "park", box(0, 0, 100, 100), "Elm Park", leisure="park"),
        # two churches beside the park, the southern one a touch closer
        _church("osm:way/2", box(102, 70, 118, 90)),
        _church("osm:way/3", box(100, 5, 125, 35)),
        # buildings by the park, the gym farthest of them
        obj("osm:way/20", "building", "yes", box(-24, 0, -3, 20), building="yes"),
        obj("osm:way/21", "building", "yes", box(-24, 30, -3, 50), building="yes"),
        obj("osm:way/22", "building", "yes", box(-24, 60, -3, 80), building="yes"),
        obj("osm:way/23", "building", "yes", box(30, 110, 50, 130), building="yes",
            leisure="fitness_centre"),
        obj("osm:way/24", "parking", "surface", box(52, 110, 72, 130), amenity="parking"),
        obj("osm:way/25", "parking", "surface", box(-46, 0, -26, 20), amenity="parking"),
        # a cathedral, the square of 1000 m2 north of it, and two more squares there
        _church("osm:way/10", box(300, 0, 340, 40)),
        obj("osm:way/11", "plaza", "square", box(300, 60, 340, 85), "Elm Square",
            place="square"),
        obj("osm:way/12", "plaza", "pedestrian", box(300, 45, 360, 70), highway="pedestrian"),
        obj("osm:way/13", "plaza", "pedestrian", box(360, 50, 392, 75), highway="pedestrian"),
    ]
    return StructuredWorldState(PriorLayer.from_objects(
        objs, FRAME, source="memory:look-alikes", content_hash="lookalikes01"))


def _ranked(text: str) -> list[str]:
    interp, parse = interpret(text)
    cands = ground(interp, parse, _world(), seed=0, instruction=text).candidates
    return [c.object_id for c in sorted(cands, key=lambda c: -c.score)]


@pytest.mark.parametrize(("text", "want"), [
    ("the church next to Elm Park, not the one further north", "osm:way/3"),
    ("the church next to Elm Park - not the northern one", "osm:way/3"),
    ("the church next to Elm Park, not the one in the north", "osm:way/3"),
    ("the church next to Elm Park, the one further south", "osm:way/3"),
    ("the church next to Elm Park, not the one further south", "osm:way/2"),
])
def test_a_look_alike_ruled_out_by_where_it_lies(text: str, want: str) -> None:
    """Before: "not the one further north" was not read (and "not the northern one" picked the
    northern one), so the northern church ranked first; ruling one out picks the one lying
    farthest the other way."""
    assert _ranked(text)[0] == want


@pytest.mark.parametrize("text", ["the car park next to a gym near Elm Park",
                                  "the car park next to a gym"])
def test_a_building_word_of_a_use_is_an_object_the_map_tags_for_it(text: str) -> None:
    """Before: "a gym" was the nearest buildings of any use (the gym, tagged
    leisure=fitness_centre, the farthest of them), so the car park by a plain building won."""
    assert _ranked(text)[0] == "osm:way/24"


def test_a_house_stays_any_building() -> None:
    """Guard: a building's form is no use: "a house" is still the nearest buildings."""
    interp, parse = interpret("the car park next to a house near Elm Park")
    g = ground(interp, parse, _world(), seed=0)
    assert {"osm:way/20", "osm:way/21", "osm:way/22"} & set(g.anchors[0].object_ids), g.anchors


@pytest.mark.parametrize("text", [
    "the square north of the cathedral, no larger than Elm Square",
    "a square north of the cathedral that is not bigger than Elm Square",
])
def test_a_size_no_larger_than_a_named_object(text: str) -> None:
    """Before: "no larger than X" was read as no bound, and the square of 1500 m2 (or the
    yardstick itself) ranked first."""
    interp, _ = interpret(text)
    assert interp.attributes.get("area_against") == "..1 x Elm Square", interp
    ranked = _ranked(text)
    assert ranked[0] == "osm:way/13", ranked


def test_the_yardstick_is_no_candidate() -> None:
    """Before: "smaller than Elm Square" kept Elm Square itself (1000 m2 within "..1000")."""
    assert "osm:way/11" not in _ranked("a square north of the cathedral, smaller than "
                                       "Elm Square")
