"""Failure classes of grounding on an unseen city (issue 11, vancouver set), one rule per test, on
invented sentences and an invented map: a number in a name tells numbered siblings apart (never a
fuzzy match); the words before a name that leads the target's noun phrase, and a description
after a colon, are the target's; every object that carries the target's own name is a candidate
and the stated facts rank them (the storeys tell two same-named buildings apart); "the X part of
NAME" seeks a piece of the named object, and a set predicate ranks the pieces named so."""

from __future__ import annotations

from types import MappingProxyType

import pytest
from shapely.geometry import LineString, box

from tests.agents.invented_maps import building
from worlds_flow.agents.grounding.names import name_match
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.geo import LocalFrame
from worlds_flow.sws.model import WorldObject
from worlds_flow.sws.prior import PriorLayer
from worlds_flow.sws.state import StructuredWorldState


def _road(oid: str, geom, name: str) -> WorldObject:
    return WorldObject(id=oid, cls="road", subtype="tertiary", footprint=geom,
                       names=MappingProxyType({"name": name}), tags=MappingProxyType({}))


@pytest.fixture(scope="module")
def city() -> StructuredWorldState:
    """"Kelso 3 - Arden House" and "Kelso 4 - Bryce House" side by side (only 4 has 12 storeys
    mapped) and a "Kelso 3" annex; two buildings named "Lloyds" 900 m apart (5 and 12 storeys);
    "Kelso Tower" mapped in two pieces along Bell Street (20 and 6 storeys) beside a small
    unnamed shed, the smallest building along the street."""
    objs = [
        building("osm:way/1", box(0, 0, 40, 40), "commercial", None, name="Kelso 3 - Arden House"),
        building("osm:way/2", box(60, 0, 100, 40), "commercial", 12, name="Kelso 4 - Bryce House"),
        building("osm:way/3", box(0, 60, 20, 80), "yes", None, name="Kelso 3"),
        building("osm:way/10", box(1000, 0, 1040, 40), "yes", 5, name="Lloyds"),
        building("osm:way/11", box(1900, 0, 1930, 30), "yes", 12, name="Lloyds"),
        building("osm:way/12", box(1950, 0, 1980, 30), "yes", None),
        _road("osm:way/20", LineString([(3000, 0), (3300, 0)]), "Bell Street"),
        building("osm:way/21", box(3050, 5, 3110, 45), "yes", 20, name="Kelso Tower"),
        building("osm:way/22", box(3110, 5, 3140, 35), "yes", 6, name="Kelso Tower"),
        building("osm:way/23", box(3200, 5, 3210, 13), "yes", None),
    ]
    prior = PriorLayer.from_objects(objs, LocalFrame(49.28, -123.12), source="memory:siblings",
                                    content_hash="siblings01")
    return StructuredWorldState(prior)


# --- a number in a name tells numbered siblings apart -------------------------------------------
def test_a_number_after_a_name_stays_in_it_and_a_colon_sets_off_its_description() -> None:
    it, _ = interpret("Kelso 4, the Bryce House: a 12-storey commercial tower.")
    assert it.target_name == "Kelso 4"
    assert it.target_class == "building" and it.target_subtype == "commercial"
    assert it.attributes.get("levels") == "12"


def test_a_count_after_a_name_is_no_part_of_it() -> None:
    it, _ = interpret("The house on Elm Road 3 doors down from the pub.")
    assert "Elm Road" in {a.phrase for a in it.anchors}


def test_a_differing_number_is_no_fuzzy_match(city) -> None:
    assert [o.id for o, _s in name_match(city, "Kelso 4", [0])] == ["osm:way/2"]
    # one letter apart, yet a numbered sibling: not within the typo budget
    assert "osm:way/3" not in {o.id for o, _s in name_match(city, "Kelso 5", [0])}


# --- every object of the target's own name is a candidate; the facts rank them ------------------
def test_the_words_before_a_leading_name_are_the_targets() -> None:
    it, _ = interpret("The 12-storey Lloyds bank building.")
    assert it.target_name == "Lloyds" and it.attributes.get("levels") == "12"


@pytest.mark.parametrize("seed", range(4))
def test_the_stated_storeys_tell_two_same_named_buildings_apart(city, seed: int) -> None:
    text = "The 12-storey Lloyds bank building."
    interp, parse = interpret(text)
    g = ground(interp, parse, city, seed=seed, instruction=text)
    by_id = {c.object_id: c.score for c in g.candidates}
    assert g.candidates[0].object_id == "osm:way/11", g.candidates
    # the other Lloyds stays a candidate, clearly below (its storeys rule it out)
    assert by_id["osm:way/10"] <= by_id["osm:way/11"] - 0.3


@pytest.mark.parametrize("seed", range(4))
def test_a_numbered_name_grounds_on_its_own_number(city, seed: int) -> None:
    text = "Kelso 4, the Bryce House: a 12-storey commercial tower."
    interp, parse = interpret(text)
    g = ground(interp, parse, city, seed=seed, instruction=text)
    assert g.candidates[0].object_id == "osm:way/2", g.candidates


# --- "the X part of NAME": a piece of the named object is sought ---------------------------------
def test_a_part_of_a_named_object_is_sought_with_its_own_words() -> None:
    it, _ = interpret("The lower, 6-storey part of Kelso Tower on Bell Street, the smaller of "
                      "its two parts.")
    assert it.target_name == "Kelso Tower"
    assert it.attributes.get("levels") == "6"
    assert it.superlative is not None and it.superlative.kind == "smallest"
    assert {a.phrase: a.relation for a in it.anchors}["Bell Street"] == "along"


@pytest.mark.parametrize("text", [
    "The lower, 6-storey part of Kelso Tower on Bell Street, the smaller of its two parts.",
    "The smaller part of Kelso Tower on Bell Street.",
])
@pytest.mark.parametrize("seed", range(3))
def test_the_smaller_part_ranks_the_pieces_named_so(city, text: str, seed: int) -> None:
    """The shed along Bell Street is smaller than either piece, yet it carries no name: "the
    smaller of its two parts" ranks the pieces of Kelso Tower."""
    interp, parse = interpret(text)
    g = ground(interp, parse, city, seed=seed, instruction=text)
    assert g.candidates[0].object_id == "osm:way/22", g.candidates


def _bank(oid: str, x: float, y: float) -> WorldObject:
    return WorldObject(id=oid, cls="amenity", subtype="bank", footprint=box(x, y, x + 1, y + 1),
                       names=MappingProxyType({"name": "Ardent Bank"}),
                       tags=MappingProxyType({"amenity": "bank"}))


@pytest.fixture(scope="module")
def branches() -> StructuredWorldState:
    """Twelve branches of "Ardent Bank" far apart; only the last (by id) stands on Quay Street."""
    objs = [_bank(f"osm:node/{100 + k}", 500.0 * k, 2000.0) for k in range(11)]
    objs.append(_bank("osm:node/199", 8010.0, 5008.0))
    objs.append(_road("osm:way/90", LineString([(8000, 5000), (8200, 5000)]), "Quay Street"))
    prior = PriorLayer.from_objects(objs, LocalFrame(49.28, -123.12), source="memory:branches",
                                    content_hash="branches01")
    return StructuredWorldState(prior)


@pytest.mark.parametrize("seed", range(3))
def test_the_stated_relation_picks_the_branch_among_many_of_one_name(branches, seed: int) -> None:
    text = "Ardent Bank, the bank on Quay Street."
    interp, parse = interpret(text)
    g = ground(interp, parse, branches, seed=seed, instruction=text)
    assert g.candidates[0].object_id == "osm:node/199", g.candidates
