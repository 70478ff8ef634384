"""American words for places (issue 11, held-out set 31): a strip mall is a shop place (also as
the target), a laundromat, drugstore or diner the trade the British word names, and a
crosswalk a place on a road that no named road said before stands for. Invented sentences, one
failure class per test."""

from __future__ import annotations

import pytest

from worlds_flow.agents.heuristic_interpret import interpret


@pytest.mark.parametrize(("text", "phrase", "cls", "rel"), [
    ("Silver pickup in the parking lot of the strip mall on Tallow Ave", "strip mall", "shop",
     "in_parking_of"),
    ("Blue hatchback parked right in front of the laundromat on Tallow Ave", "laundromat",
     "shop", "in_front_of"),
    ("Blue hatchback parked right in front of the drugstore on Tallow Ave", "drugstore", "shop",
     "in_front_of"),
    ("Blue hatchback parked behind the diner on Tallow Ave", "diner", "amenity", "behind"),
])
def test_an_american_place_word_is_an_anchor(text: str, phrase: str, cls: str, rel: str) -> None:
    i, _p = interpret(text)
    assert i.target_class == "vehicle", i
    got = [(a.phrase, a.cls, a.relation) for a in i.anchors]
    assert (phrase, cls, rel) in got and ("Tallow Ave", "road", "along") in got, i


def test_a_strip_mall_as_the_target() -> None:
    i, _p = interpret("Strip mall across from the fire station on Tallow Ave, flat grey roof")
    assert i.target_class == "shop", i
    assert not any("mall" in a.phrase.lower() for a in i.anchors), i


@pytest.mark.parametrize("text", [
    "Red van on Tallow Ave by the crosswalk",
    "Red van stopped on Tallow Ave right by the crosswalk outside Ormsby Timber Yard",
])
def test_a_crosswalk_on_a_named_road_is_its_own_anchor(text: str) -> None:
    i, _p = interpret(text)
    assert any(a.phrase.endswith("crosswalk") and a.cls == "road" for a in i.anchors), i
    assert any(a.phrase == "Tallow Ave" for a in i.anchors), i
