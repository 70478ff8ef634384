"""A pick among the target's group restated by a copula ("there are trees along the lane, the
3rd one on the right is the tall beech", "..., the second one is the small white van"): the
thing after "is" is the target itself, said again with its kind and look, not a place beside
it (issue 11). Before, "on the right is the tall beech" read the beech as a left_of anchor and
the target kept the group's bare noun. Invented sentences."""

from __future__ import annotations

import pytest

from worlds_flow.agents.heuristic_interpret import interpret


@pytest.mark.parametrize(("text", "cls", "sub", "attrs", "anchor"), [
    ("Walk down Tolvan Lane, there are trees along it, the 3rd one on the right is the tall "
     "beech", "tree", "beech", {"size": "tall"}, "Tolvan Lane"),
    ("Cars are parked outside Pellow Bakery, the second one from the left is the small white "
     "van", "vehicle", "van", {"colour": "white"}, "Pellow Bakery"),
])
def test_the_thing_the_pick_is_is_the_target(text: str, cls: str, sub: str,
                                             attrs: dict[str, str], anchor: str) -> None:
    r, _p = interpret(text)
    assert (r.target_class, r.target_subtype) == (cls, sub), r.target
    for k, v in attrs.items():
        assert r.attributes.get(k) == v, r.attributes
    assert [a.phrase for a in r.anchors] == [anchor], [(a.phrase, a.relation) for a in r.anchors]
    assert r.ordinals, r


def test_a_pick_that_is_another_kind_stays_a_place() -> None:
    """"the third house on the left is the bakery": a house is no bakery's look-alike group;
    nothing is restated (the reading keeps the house)."""
    r, _p = interpret("The red car outside the houses on Mill Row, the third house on the left "
                      "is the bakery")
    assert r.target_class == "vehicle", r.target


@pytest.mark.parametrize("text", [
    "There are trees either side of the footpath, the 2nd one on the left. It is the big oak",
    "There are benches both sides of the footpath, the 3rd one on the right. It is the green one",
])
def test_a_group_either_side_of_a_way_lines_it(text: str) -> None:
    """"trees either side of the path": the group (and so the target) is along the way.
    Before: no anchor (only "on each side of" was read)."""
    r, _p = interpret(text)
    assert [(a.phrase, a.relation) for a in r.anchors] == [("footpath", "along")], r.anchors
