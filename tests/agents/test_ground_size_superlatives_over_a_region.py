"""Size superlatives over a region (issue 11, london-unseen-v8 014 / 015 / 018 and
munich-unseen-v3 005), on an invented map: "this part of the City" is the mission's reach, no
anchor; "Of those three, go to the largest" picks from the group said before; "the biggest lawn
north of X" ranges over every lawn on that side, however far; a children's nursery is the map's
kindergarten, and "half a tennis court" only says its size."""

from __future__ import annotations

from types import MappingProxyType

import pytest
from shapely.geometry import box

from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.geo import LocalFrame
from worlds_flow.sws.model import WorldObject
from worlds_flow.sws.prior import PriorLayer
from worlds_flow.sws.state import StructuredWorldState


def _obj(oid: str, cls: str, sub: str | None, geom, tags: dict[str, str],
         name: str | None = None) -> WorldObject:
    return WorldObject(id=oid, cls=cls, subtype=sub, footprint=geom, also=(),
                       names=MappingProxyType({"name": name} if name else {}),
                       tags=MappingProxyType(tags))


def _grass(oid: str, geom) -> WorldObject:
    return _obj(oid, "grass", None, geom, {"landuse": "grass"})


@pytest.fixture(scope="module")
def city() -> StructuredWorldState:
    """A square "Elm Place" with lawns north of it 20 m (small), 60 m (middling) and 250 m
    (largest) away and a large lawn south of it; a building "City Academy"; three pedestrian
    areas beside "Ash Gardens" (the largest one touching it); a kindergarten of 120 m2 and a
    tennis court beside a market hall."""
    objs = [
        _obj("osm:way/1", "plaza", "pedestrian", box(0, 0, 100, 100),
             {"highway": "pedestrian", "area": "yes"}, "Elm Place"),
        _grass("osm:way/2", box(40, 120, 60, 140)),
        _grass("osm:way/3", box(30, 160, 70, 190)),
        _grass("osm:way/4", box(0, 350, 100, 420)),
        _grass("osm:way/5", box(-20, -300, 120, -150)),
        _obj("osm:way/6", "building", "school", box(600, 600, 640, 640),
             {"building": "school"}, "City Academy"),
        _obj("osm:way/10", "park", "garden", box(1000, 0, 1060, 60),
             {"leisure": "garden"}, "Ash Gardens"),
        _obj("osm:way/11", "plaza", "pedestrian", box(1060, 0, 1140, 80),
             {"highway": "pedestrian", "area": "yes"}),
        _obj("osm:way/12", "plaza", "pedestrian", box(1000, 70, 1040, 100),
             {"highway": "pedestrian", "area": "yes"}),
        _obj("osm:way/13", "plaza", "pedestrian", box(960, 0, 990, 30),
             {"highway": "pedestrian", "area": "yes"}),
        _obj("osm:way/20", "amenity", "marketplace", box(2000, 0, 2100, 60),
             {"amenity": "marketplace"}, "Corn Market"),
        _obj("osm:way/21", "school", "kindergarten", box(2000, 80, 2012, 90),
             {"amenity": "kindergarten"}),
        _obj("osm:way/22", "pitch", "tennis", box(2030, 80, 2054, 91),
             {"leisure": "pitch", "sport": "tennis"}),
    ]
    prior = PriorLayer.from_objects(objs, LocalFrame(51.5, -0.1), source="memory:city23",
                                    content_hash="city23a001")
    return StructuredWorldState(prior)


@pytest.mark.parametrize("text", [
    "Of all the patches of grass in this part of the City, take me to the biggest one.",
    "Take me to the largest lawn in this area of town.",
])
def test_this_part_of_a_place_is_the_reach_not_an_anchor(city, text: str) -> None:
    """Before: "City" was read as a place the target is near, resolved to "City Academy", and
    the largest lawn failed that nearness."""
    interp, parse = interpret(text)
    assert not interp.anchors, interp.anchors
    assert interp.superlative is not None and interp.superlative.kind == "largest"
    g = ground(interp, parse, city, seed=0, instruction=text)
    assert g.candidates[0].object_id == "osm:way/5", g.candidates


@pytest.mark.parametrize("text", [
    "Three paved pedestrian areas lie within about 30 m of Ash Gardens. Of those three, go to "
    "the largest.",
    "Three pedestrian areas are next to Ash Gardens. Of these, fly to the biggest one.",
])
def test_a_pick_after_a_group_opener_is_the_targets_superlative(city, text: str) -> None:
    """Before: "Of those three, go to the largest" was read as a sentence about something else,
    so no superlative: the three tied."""
    interp, parse = interpret(text)
    assert interp.superlative is not None and interp.superlative.kind == "largest", interp
    g = ground(interp, parse, city, seed=0, instruction=text)
    assert g.candidates[0].object_id == "osm:way/11", g.candidates


def test_the_biggest_on_a_side_ranges_over_that_whole_side(city) -> None:
    """Before: only the lawns within the near radius joined the pool and the compass relation
    faded with the distance, so the small lawn beside the square was "the biggest"."""
    text = "The biggest patch of lawn north of Elm Place."
    interp, parse = interpret(text)
    g = ground(interp, parse, city, seed=0, instruction=text)
    ids = [c.object_id for c in g.candidates]
    assert ids[0] == "osm:way/4", g.candidates
    assert "osm:way/5" not in ids[:1]  # the larger lawn south of it is on the wrong side


@pytest.mark.parametrize(("text", "cls"), [
    ("A children's nursery near the Corn Market; the mapped plot is small, around 120 m2, "
     "roughly half a tennis court.", ("school", "kindergarten")),
    ("A day nursery next to the church.", ("school", "kindergarten")),
    ("A plant nursery beside the canal.", ("shop", "garden_centre")),
])
def test_a_nursery_is_the_maps_kindergarten(text: str, cls: tuple[str, str]) -> None:
    """Before: "nursery" was no object noun, so the tennis court the size was set against was
    sought."""
    interp, _ = interpret(text)
    assert (interp.target_class, interp.target_subtype) == cls, interp


def test_a_nursery_sized_against_a_court_is_found(city) -> None:
    text = ("A children's nursery near the Corn Market; the mapped plot is small, around "
            "120 m2, roughly half a tennis court.")
    interp, parse = interpret(text)
    g = ground(interp, parse, city, seed=0, instruction=text)
    assert g.candidates[0].object_id == "osm:way/21", g.candidates
