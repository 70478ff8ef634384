"""Failure classes of an unseen city's map-only missions (issue 11, blind helsinki-unseen-v1), one
rule per test, on invented sentences and an invented map:

- a name set right after a relation object's class noun ("south of the church St Olaf", "north of
  the square Torget") names that object: it is an anchor, never the target's own name, and the
  bare noun is no reference back to a target of the same class;
- "courtyard" names an open paved yard (the map's pedestrian area or square);
- a map object whose subtype only restates its class (natural=water with no water=*: just
  "water") leaves a stated kind ("pond") open, so a superlative ranks it with the others.
"""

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


def _o(oid: str, cls: str, geom, subtype: str | None, tags: dict[str, str],
       name: str | None = None) -> WorldObject:
    return WorldObject(id=oid, cls=cls, subtype=subtype, footprint=geom,
                       names=MappingProxyType({"name": name} if name else {}),
                       tags=MappingProxyType(tags))


@pytest.fixture(scope="module")
def world() -> StructuredWorldState:
    """The square 'Torget' (a 1600 m² pedestrian square) with a 400 m² yard just north of it and
    another just south; the garden 'Rosenhaven' holding a 30 m² basin and three untyped waters
    (natural=water, no water=*) of 50, 90 and 140 m²; the church 'St Olaf' beside it."""
    ped = {"highway": "pedestrian", "area": "yes"}
    objs = [
        _o("osm:way/1", "plaza", box(0, 0, 40, 40), "pedestrian", {**ped, "place": "square"},
           "Torget"),
        _o("osm:way/2", "plaza", box(5, 43, 25, 63), "pedestrian", ped),
        _o("osm:way/3", "plaza", box(5, -23, 25, -3), "pedestrian", ped),
        _o("osm:way/10", "park", box(300, 0, 500, 200), "garden", {"leisure": "garden"},
           "Rosenhaven"),
        _o("osm:way/11", "water", box(310, 10, 316, 15), "basin", {"landuse": "basin"}),
        _o("osm:way/12", "water", box(330, 10, 340, 15), "water", {"natural": "water"}),
        _o("osm:way/13", "water", box(350, 10, 365, 16), "water", {"natural": "water"}),
        _o("osm:way/14", "water", box(380, 10, 394, 20), "water", {"natural": "water"}),
        _o("osm:way/20", "place_of_worship", box(520, 0, 540, 30), "christian",
           {"amenity": "place_of_worship", "building": "church"}, "St Olaf"),
    ]
    prior = PriorLayer.from_objects(objs, LocalFrame(59.9, 10.7), source="memory:apposition",
                                    content_hash="apposition0001")
    return StructuredWorldState(prior)


def _lead(text: str, sws: StructuredWorldState) -> str:
    it, parse = interpret(text)
    g = ground(it, parse, sws, seed=0)
    return g.candidates[0].object_id


# --- a name after a relation object's class noun is that object's -----------------------------
@pytest.mark.parametrize(("text", "name", "rel"), [
    ("The little gazebo just south of the church St Olaf.", "St Olaf", "south_of"),
    ("A wooden pergola directly east of the square Torget.", "Torget", "east_of"),
])
def test_an_appositive_name_of_a_relation_object_is_no_target_name(text: str, name: str,
                                                                   rel: str) -> None:
    it, _ = interpret(text)
    assert it.target_name is None
    assert {a.phrase: a.relation for a in it.anchors} == {name: rel}


def test_the_class_noun_before_a_name_is_no_reference_back_to_the_target() -> None:
    """"the small plaza north of the square Torget": the square is another plaza, named."""
    it, _ = interpret("The small plaza north of the square Torget.")
    assert it.target_class == "plaza" and it.target_name is None
    assert [(a.phrase, a.relation) for a in it.anchors] == [("Torget", "north_of")]


@pytest.mark.parametrize(("text", "sub"), [
    ("The courtyard next to the Grand Hotel.", None),
    ("A small pedestrian courtyard behind the town hall.", "pedestrian"),
])
def test_a_courtyard_is_an_open_paved_yard(text: str, sub: str | None) -> None:
    it, _ = interpret(text)
    assert (it.target_class, it.target_subtype) == ("plaza", sub)


def test_the_yard_north_of_a_named_square_is_sought_not_the_square(world) -> None:
    text = "The small pedestrian courtyard directly north of the square Torget, under 500 m2."
    assert _lead(text, world) == "osm:way/2"
    assert _lead(text.replace("north", "south"), world) == "osm:way/3"


# --- a subtype that only restates the class leaves the stated kind open -------------------------
def test_untyped_water_is_open_to_the_word_pond_and_the_superlative_ranks_it(world) -> None:
    assert _lead("The largest of the ponds inside the garden Rosenhaven.", world) == "osm:way/14"
    assert _lead("The smallest pond in Rosenhaven.", world) == "osm:way/11"
