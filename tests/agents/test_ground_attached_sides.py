"""Failure classes of grounding on the monaco missions v2 (issue 11), one rule per test, on
invented sentences and an invented map: a name with an elided article ("Rue de l'Abbaye") is
read whole, not cut at the apostrophe; a bare street word ("Rue") names no street; "joined onto
the north side of X" is attached to X and on X's north side; an object stands on the north side
of a large area when the area lies straight south of it, whatever its bearing from the area's
middle."""

from __future__ import annotations

from types import MappingProxyType

import pytest
from shapely.geometry import LineString, box
from shapely.ops import unary_union

from tests.agents.invented_maps import building
from worlds_flow.agents.geometry import check_relation
from worlds_flow.agents.grounding.facts import FULL_MATCH_NOTE
from worlds_flow.agents.grounding.names import name_match
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.geo import LocalFrame
from worlds_flow.records import Outcome
from worlds_flow.sws.model import WorldObject
from worlds_flow.sws.prior import PriorLayer
from worlds_flow.sws.state import StructuredWorldState


def _road(oid: str, line: LineString, name: str) -> WorldObject:
    return WorldObject(id=oid, cls="road", subtype="residential", footprint=line,
                       names=MappingProxyType({"name": name}),
                       tags=MappingProxyType({"highway": "residential", "name": name}))


@pytest.fixture(scope="module")
def parish() -> StructuredWorldState:
    """St Ann's Church, 40 x 76 m, long north-south with a narrow apse at its north end; a small
    building joined onto its north side at the north-east end (24° off north from the church's
    middle), a larger one joined at the north-west end, a building due north across Elm Street
    (not joined), one east of the church, a big one far off; and Rue du Moulin."""
    church = unary_union([box(0, 0, 40, 70), box(12, 70, 28, 76)])
    objs = [
        building("osm:relation/1", church, "church", tags={"amenity": "place_of_worship"},
                 name="St Ann's Church"),
        building("osm:way/2", box(30, 70, 44, 78)),
        building("osm:way/3", box(-2, 70, 12, 88)),
        building("osm:way/4", box(8, 96, 32, 112)),
        building("osm:way/5", box(46, 30, 60, 44)),
        building("osm:way/6", box(-80, -80, -20, -20)),
        _road("osm:way/9", LineString([(-60, 92), (120, 92)]), "Elm Street"),
        _road("osm:way/10", LineString([(-60, -30), (120, -30)]), "Rue du Moulin"),
    ]
    prior = PriorLayer.from_objects(objs, LocalFrame(43.73, 7.42), source="memory:parish",
                                    content_hash="parish000001")
    return StructuredWorldState(prior)


@pytest.mark.parametrize(("text", "street"), [
    ("Cathédrale Saint-Jean, the church on Rue de l'Abbaye.", "Rue de l'Abbaye"),
    ("The shed on Via dell'Orto, near the school.", "Via dell'Orto"),
])
def test_a_name_with_an_elided_article_is_read_whole(text: str, street: str) -> None:
    _interp, parse = interpret(text)
    streets = [a for a in parse.anchors if a.head_class == "road"]
    assert [(a.phrase, a.relation) for a in streets] == [(street, "along")]


def test_a_bare_street_word_names_no_street(parish) -> None:
    assert name_match(parish, "Rue", [0]) == []
    assert [o.id for o, _s in name_match(parish, "Rue du Moulin", [0])] == ["osm:way/10"]


def test_joined_onto_a_side_is_attached_and_on_that_side() -> None:
    _interp, parse = interpret("The small building joined onto the north side of St Ann's "
                               "Church.")
    assert [(a.phrase, a.relation) for a in parse.anchors] == [
        ("St Ann's Church", "attached_to"), ("St Ann's Church", "north_of")]
    _interp, parse = interpret("The garage built onto the west side of the house.")
    assert [(a.phrase, a.relation) for a in parse.anchors] == [
        ("house", "attached_to"), ("house", "west_of")]
    _interp, parse = interpret("The shed on the east side of the barn.")
    assert [(a.phrase, a.relation) for a in parse.anchors] == [("barn", "east_of")]


def test_a_large_area_straight_behind_puts_an_object_on_that_side(parish) -> None:
    church = parish.get("osm:relation/1")
    out, conf, _why = check_relation(parish.get("osm:way/2"), [church], "north_of", sws=parish)
    assert out is Outcome.PASS and conf >= 0.9  # 24° off north from the middle
    out, _conf, _why = check_relation(parish.get("osm:way/5"), [church], "north_of", sws=parish)
    assert out is Outcome.FAIL  # east of it: the church is not behind it looking south


@pytest.mark.parametrize("seed", range(3))
def test_the_buildings_joined_onto_the_north_side_lead(parish, seed: int) -> None:
    """Both joined buildings satisfy every stated fact (the Examiner and "small" separate
    them); the building due north across the street is not joined onto the church."""
    text = "The small building joined onto the north side of St Ann's Church."
    interp, parse = interpret(text)
    g = ground(interp, parse, parish, seed=seed, instruction=text)
    top = {c.object_id: c for c in g.candidates[:2]}
    assert set(top) == {"osm:way/2", "osm:way/3"}
    assert FULL_MATCH_NOTE in top["osm:way/2"].justification
