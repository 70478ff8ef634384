"""A tree kind followed by what it is doing (issue 11, held-out set 31): "a big old willow
leaning over the water", "a poplar growing by the river" name a tree, as "the old oak standing
..." does; the participle is no word of a street name ("Oak Grove Road"). A tree leaning or
hanging over water grows at its edge: next_to it, not on top. Invented sentences."""

from __future__ import annotations

import pytest

from worlds_flow.agents.heuristic_interpret import interpret


@pytest.mark.parametrize(("text", "sub"), [
    ("a big beech leaning over the wall at the end of Tallow Lane", "beech"),
    ("Walk past the church on Ormsby Lane and there it is, a tall poplar growing by the river",
     "poplar"),
])
def test_a_tree_kind_before_a_participle_is_a_tree(text: str, sub: str) -> None:
    i, _p = interpret(text)
    assert i.target_class == "tree" and i.target_subtype == sub, i


def test_a_tree_word_in_a_street_name_stays_the_name() -> None:
    i, _p = interpret("The red car parked on oak grove road by the bakery")
    assert i.target_class == "vehicle", i
    assert not any(a.cls == "tree" for a in i.anchors), i


@pytest.mark.parametrize("text", [
    "a big beech leaning over the stream at the end of Tallow Lane",
    "the oak overhanging the canal at the end of Tallow Lane",
])
def test_a_tree_leaning_over_water_is_beside_it(text: str) -> None:
    i, _p = interpret(text)
    assert i.target_class == "tree", i
    assert [(a.cls, a.relation) for a in i.anchors][0] in (("waterway", "next_to"),
                                                           ("water", "next_to")), i
