"""A name apposed to a definite target noun names it, with the whole it is part of between
("the clock tower of the central station, NAME"), and what "you reach" after a way is sought;
grounding takes that name's object as the target when the map draws it under another class (a
swimming hall as a sports centre for swimming, a tower as a building part). Issue 11, helsinki
v4 003 and 006. Invented sentences and maps."""

from __future__ import annotations

from shapely.geometry import LineString, Point, box

from tests.agents.conftest import FRAME, obj
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.sws.prior import PriorLayer
from worlds_flow.sws.state import StructuredWorldState

_HALL = ("Coming along Tammikatu you reach the old indoor swimming hall, Tammikadun uimahalli. "
         "I'd like to see that one.")
_TOWER = "take me to the clock tower of the central railway station, Aseman kellotorni"


def test_words_of_age_and_setting_make_no_lower_case_name() -> None:
    """Before: "the old indoor swimming hall" read as a lower-case name (two words outside the
    vocabulary before the name head "hall"), an anchor matched to the map's Old Market Hall."""
    interp, _ = interpret("the old indoor swimming hall")
    assert interp.target_name is None and not interp.anchors, interp
    assert interp.target_class == "swimming_pool", interp


def test_what_you_reach_along_a_street_is_sought_and_named_by_its_apposition() -> None:
    """Before: "Coming along X you reach the hall, NAME" ended its opener at the comma, so the
    sought object was the whole sentence (no class) and the hall an anchor."""
    interp, _ = interpret(_HALL)
    assert interp.target_class == "swimming_pool", interp
    assert interp.target_name == "Tammikadun uimahalli", interp
    interp, _ = interpret("Along Elm Road you reach the church, St Mary's.")
    assert interp.target_class == "place_of_worship", interp


def test_a_name_after_the_whole_the_target_is_part_of_names_the_target() -> None:
    """Before: the name after "the clock tower of the central railway station," was only a
    place near a building sought."""
    interp, _ = interpret(_TOWER)
    assert (interp.target, interp.target_name) == ("clock tower", "Aseman kellotorni"), interp


def test_a_name_of_no_class_after_an_undetermined_target_still_says_where() -> None:
    """Guard: "Tallest building, Canary Wharf." names no building."""
    assert interpret("Tallest building, Canary Wharf.")[0].target_name is None


def _world() -> StructuredWorldState:
    objs = [
        obj("osm:way/1", "road", "residential", LineString([(-200, 0), (200, 0)]), "Tammikatu",
            highway="residential"),
        obj("osm:node/2", "pitch", "swimming", Point(10, 30), "Tammikadun uimahalli",
            leisure="sports_centre", sport="swimming"),
        obj("osm:way/3", "building", "yes", box(0, 5, 30, 25), building="yes"),
        obj("osm:way/4", "building", "yes", box(35, 5, 60, 25), building="yes"),
        obj("osm:way/5", "building", "public", box(-60, 5, -30, 25), "Vanha Kauppahalli",
            building="public"),
        obj("osm:way/10", "building", "train_station", box(300, 300, 400, 360), "Keskusasema",
            building="train_station"),
        obj("osm:way/11", "landuse", "tower", box(300, 340, 310, 350), "Aseman kellotorni",
            man_made="tower", **{"building:part": "yes"}),
        obj("osm:way/12", "building", "yes", box(410, 300, 430, 320), building="yes"),
        obj("osm:way/20", "park", "park", box(-300, 300, -200, 400), "Kaivo", leisure="park"),
        obj("osm:node/21", "amenity", "cafe", Point(-190, 350), amenity="cafe"),
    ]
    return StructuredWorldState(PriorLayer.from_objects(
        objs, FRAME, source="memory:halls-and-towers", content_hash="hallstowers01"))


def _lead(text: str) -> str:
    interp, parse = interpret(text)
    cands = ground(interp, parse, _world(), seed=0, instruction=text).candidates
    assert cands, interp
    return max(cands, key=lambda c: c.score).object_id


def test_a_swimming_hall_mapped_as_a_sports_centre_is_the_named_target() -> None:
    """Before: the named sports centre for swimming (a pitch) was no swimming pool, so it stayed
    a place near buildings sought (helsinki v4 003: never a candidate)."""
    assert _lead(_HALL) == "osm:node/2"


def test_a_tower_drawn_as_a_building_part_is_the_named_target() -> None:
    """Before: the named tower (man_made=tower, building:part) was no building, so the buildings
    near it were sought (helsinki v4 006: a station building committed)."""
    assert _lead(_TOWER) == "osm:way/11"


def test_a_named_object_of_another_class_stays_a_place() -> None:
    """Guard: "the cafe, Kaivo" names a park: the cafe by it is sought, not the park."""
    assert _lead("Go to the cafe, Kaivo.") == "osm:node/21"
