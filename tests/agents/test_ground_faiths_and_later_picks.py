"""Whose place of worship it is, and a pick said as an order (issue 11, munich-unseen-v3): "the
greek orthodox church north of X" and "the synagogue - the jewish place of worship on X" state
the map's denomination / religion tags, which single the target out among the churches around;
"There are four ponds in X. Go to the one closest to Y." picks one of them by Y. Invented
sentences and an invented map."""

from __future__ import annotations

from types import MappingProxyType

import pytest
from shapely.geometry import box

from worlds_flow.agents.grounding.kinds import SUBTYPE_OPEN, subtype_fact
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.geo import LocalFrame
from worlds_flow.sws.model import WorldObject
from worlds_flow.sws.prior import PriorLayer
from worlds_flow.sws.state import StructuredWorldState


def _church(oid: str, geom, religion: str, denomination: str | None = None,
            name: str | None = None) -> WorldObject:
    tags = {"amenity": "place_of_worship", "building": "yes", "religion": religion}
    if denomination is not None:
        tags["denomination"] = denomination
    names = {"name": name} if name else {}
    return WorldObject(id=oid, cls="place_of_worship", subtype=religion, footprint=geom,
                       also=("building",), names=MappingProxyType(names),
                       tags=MappingProxyType(tags))


@pytest.fixture(scope="module")
def parish() -> StructuredWorldState:
    """Five places of worship within 200 m: a roman catholic church, an untagged one, a greek
    orthodox one, a synagogue and a lutheran church; none is named in the sentences."""
    objs = [
        _church("w:rc", box(0, 0, 30, 20), "christian", "roman_catholic", "St Anna"),
        _church("w:open", box(60, 0, 80, 20), "christian", None, "St Paul"),
        _church("w:greek", box(120, 0, 140, 20), "christian", "greek_orthodox", "St Salvator"),
        _church("w:syn", box(0, 80, 30, 110), "jewish", "jewish", "Ohel Beth"),
        _church("w:luth", box(120, 80, 140, 110), "christian", "lutheran", "St Mark"),
    ]
    prior = PriorLayer.from_objects(objs, LocalFrame(48.1, 11.6), source="memory:parish",
                                    content_hash="parish000001")
    return StructuredWorldState(prior)


@pytest.mark.parametrize("text, faith", [
    ("the greek orthodox church", "greek_orthodox"),
    ("Fly to the catholic church and stop.", "catholic"),
    ("the synagogue", "jewish"),
    ("the mosque near the park", "muslim"),
    ("the jewish place of worship on the square", "jewish"),
    ("ok so the target is the synagogue - the jewish place of worship right on Mill Square, "
     "not any of the churches around there", "jewish"),
])
def test_the_faith_said_is_the_targets_subtype(text: str, faith: str) -> None:
    interp, _parse = interpret(text)
    assert (interp.target_class, interp.target_subtype) == ("place_of_worship", faith), interp


def test_a_church_of_no_stated_faith_has_none() -> None:
    interp, _parse = interpret("the church on Mill Lane")
    assert (interp.target_class, interp.target_subtype) == ("place_of_worship", None), interp


def test_a_denomination_inside_the_targets_name_is_the_names() -> None:
    """"Saint Paul's Anglican Church": the name singles it out; its word is no map tag to meet
    (an Old Catholic church the map tags catholic would fail "old_catholic")."""
    interp, _parse = interpret("Saint Paul's Anglican Church, the church on Mill Lane")
    assert interp.target_subtype is None, interp


def test_the_denomination_is_the_maps_tag_or_a_branch_of_it(parish) -> None:
    assert subtype_fact(parish.get("w:greek"), "greek_orthodox") == 1.0
    assert subtype_fact(parish.get("w:greek"), "orthodox") == 1.0
    assert subtype_fact(parish.get("w:rc"), "catholic") == 1.0
    assert subtype_fact(parish.get("w:open"), "greek_orthodox") == SUBTYPE_OPEN
    assert subtype_fact(parish.get("w:rc"), "greek_orthodox") < 0.5
    assert subtype_fact(parish.get("w:syn"), "jewish") == 1.0
    assert subtype_fact(parish.get("w:rc"), "jewish") < 0.5


@pytest.mark.parametrize("text, want", [
    ("the greek orthodox church", "w:greek"),
    ("the lutheran church, please", "w:luth"),
    ("we want the synagogue - the jewish place of worship, not the churches", "w:syn"),
])
def test_the_stated_faith_singles_the_target_out(parish, text: str, want: str) -> None:
    interp, parse = interpret(text)
    for seed in range(3):
        g = ground(interp, parse, parish, seed=seed, instruction=text)
        assert g.candidates[0].object_id == want, g.candidates
        rest = g.candidates[1:]  # (the synagogue's faith is the map's subtype: it stands alone)
        assert not rest or g.candidates[0].score - rest[0].score > 0.1, g.candidates  # no tie


@pytest.mark.parametrize("order", ["Go to", "Fly to", "Find", "Head for"])
def test_an_order_to_go_to_the_one_closest_picks_it(order: str) -> None:
    interp, _parse = interpret(f"There are four little ponds in the Rose Garden, each about "
                               f"50 m2. {order} the one closest to the Tambosi cafe.")
    assert interp.target_class == "water", interp
    assert interp.superlative is not None and interp.superlative.kind == "closest_to", interp
    anchor = interp.anchors[interp.superlative.anchor]
    assert anchor.phrase.startswith("Tambosi"), interp.anchors
