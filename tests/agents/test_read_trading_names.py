"""A trader's name with "and" inside it (issue 11, held-out set 31): "behind Ormsby Fish and
Chips next to the river" is one place, as "the Fox and Hounds" is; two roads or an open
"between" still name two. Invented sentences, one failure class per test."""

from __future__ import annotations

import pytest

from worlds_flow.agents.heuristic_interpret import interpret


@pytest.mark.parametrize(("text", "name"), [
    ("the van behind Ormsby Fish and Chips next to the river", "Ormsby Fish and Chips"),
    ("the grey shed behind Tallowmere Tyre and Exhaust by the river",
     "Tallowmere Tyre and Exhaust"),
])
def test_a_trading_name_with_and_is_one_place(text: str, name: str) -> None:
    i, _p = interpret(text)
    assert [a.phrase for a in i.anchors][0] == name and len(i.anchors) == 2, i


@pytest.mark.parametrize("text", [
    "the van between Ormsby Timber and Tallow by the river",
    "the van at the corner of Ormsby Road and Tallow Road",
])
def test_two_places_joined_by_and_stay_two(text: str) -> None:
    i, _p = interpret(text)
    assert len([a for a in i.anchors if a.phrase.startswith("Ormsby")]) == 1, i
    assert not any(" and " in a.phrase for a in i.anchors), i
