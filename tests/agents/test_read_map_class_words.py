"""Reading and grounding classes of issue 11 (munich unseen set): class words the map tags
otherwise than the plain noun says (a fountain and its basin are water, a wooded area is a wood,
the school grounds are the school's area), a dedication after the target's own noun names the
target ("the church of Saint X"), an object in a hole of an area lies inside that area, and
natural=water with no water=* leaves the kind of water open. Invented sentences and shapes."""

from __future__ import annotations

from types import MappingProxyType

import pytest
from shapely.geometry import Point, Polygon, box

from worlds_flow.agents.geometry import check_relation, fraction_inside
from worlds_flow.agents.grounding.kinds import SUBTYPE_OPEN, subtype_fact
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.records import Outcome
from worlds_flow.sws.model import WorldObject


@pytest.mark.parametrize(("text", "cls"), [
    ("The big fountain basin on Wren Square.", "water"),
    ("The fountain pool at the north end of Elm Park.", "water"),
    ("The fountain near the town hall.", "water"),
    ("The larger of the two wooded areas near Ashby Park.", "forest"),
    ("The small woodland beside the railway.", "forest"),
    ("The school grounds on Mill Lane, about 2000 m².", "school"),
    ("The church grounds next to the river.", "place_of_worship"),
])
def test_the_class_word_reads_as_the_map_classes_it(text: str, cls: str) -> None:
    """Before: a fountain read as amenity (the map classes amenity=fountain as water), "fountain
    pool" as a swimming pool, "wooded areas" as no class at all, "school grounds" as grass."""
    interp, _ = interpret(text)
    assert interp.target_class == cls, interp


def test_the_grounds_are_one_object() -> None:
    _, p = interpret("The school grounds on Mill Lane.")
    assert p.count == 1, p


@pytest.mark.parametrize(("text", "name"), [
    ("The church of Saint Anne on Mill Lane, a big church on the square.", "Saint Anne"),
    ("The chapel of St Bride beside the river.", "St Bride"),
])
def test_a_dedication_after_the_targets_noun_names_the_target(text: str, name: str) -> None:
    """Before: the dedication was only an anchor the target stood near, so the church carrying
    that name was ruled out as the anchor itself."""
    interp, _ = interpret(text)
    assert interp.target_class == "place_of_worship"
    assert interp.target_name == name, interp


def _obj(oid: str, cls: str, subtype: str | None, geom, tags: dict[str, str]) -> WorldObject:
    return WorldObject(id=oid, cls=cls, subtype=subtype, footprint=geom,
                       tags=MappingProxyType(tags))


def test_an_object_in_a_hole_of_an_area_lies_inside_it() -> None:
    """A square mapped as a multipolygon with the fountain's basin cut out: the basin is on the
    square (before: 0 % of it inside the anchor, a FAIL)."""
    hole = [(40, 40), (60, 40), (60, 60), (40, 60)]
    square = Polygon([(0, 0), (100, 0), (100, 100), (0, 100)], [hole])
    basin = Polygon(hole)
    assert fraction_inside(basin, square) == pytest.approx(1.0)
    sq = _obj("r:square", "plaza", "pedestrian", square, {"highway": "pedestrian"})
    fb = _obj("w:basin", "water", "basin", basin, {"amenity": "fountain", "water": "basin"})
    assert check_relation(fb, [sq], "inside", None, None)[0] is Outcome.PASS
    # what lies beside the square stays outside it
    out = _obj("w:out", "water", "basin", box(120, 0, 130, 10), {"natural": "water"})
    assert check_relation(out, [sq], "inside", None, None)[0] is Outcome.FAIL


def test_natural_water_alone_leaves_the_kind_open() -> None:
    """natural=water with no water=* (subtype "water") says no kind: "the fountain" does not rule
    it out; a tag that says another kind still does."""
    plain = _obj("w:plain", "water", "water", box(0, 0, 10, 10), {"natural": "water"})
    pond = _obj("w:pond", "water", "pond", box(0, 0, 10, 10), {"natural": "water",
                                                               "water": "pond"})
    fountain = _obj("n:f", "water", "fountain", Point(0, 0), {"amenity": "fountain"})
    assert subtype_fact(plain, "fountain") == SUBTYPE_OPEN
    assert subtype_fact(pond, "fountain") < SUBTYPE_OPEN
    assert subtype_fact(fountain, "fountain") == 1.0
