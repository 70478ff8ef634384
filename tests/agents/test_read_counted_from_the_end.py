"""A place counted back from the end of a row without "from the end" (issue 11, held-out set
33): "the second-to-last cottage", "the penultimate van", "the one before last", "last but one of
the five sheds", "third from last" are ordinals counted from the end (as "the 2nd from the end"
is), and the count's capitalised first word ("Penultimate van ...") is no anchor. Invented
sentences, one failure class per test."""

from __future__ import annotations

import pytest

from tests.agents.reading_views import flat_anchors
from worlds_flow.agents.heuristic_interpret import parse_instruction


def _ordinals(text: str) -> list[tuple[int, str | None]]:
    return [(o.n, o.side) for o in parse_instruction(text).ordinals]


@pytest.mark.parametrize(("text", "n", "cls"), [
    ("Second-to-last cottage on Brimble Close, the one with the green roof", 2, "building"),
    ("the penultimate van in the row outside the Dunmore bakery", 2, "vehicle"),
    ("Penultimate white van, parked along the kerb on Tessel Road", 2, "vehicle"),
    ("The shed with the red door behind Orbury Hall, the one before last in the row", 2,
     "building"),
    ("Last but one of the five sheds behind the allotments on Crabley Lane", 2, "building"),
    ("the third from last house on Pell Street", 3, "building"),
    ("last but two of the cars outside the chemist", 3, "vehicle"),
    ("the next-to-last bus in the queue at the depot", 2, "vehicle"),
])
def test_a_count_back_from_the_end_is_an_ordinal_from_the_end(text: str, n: int, cls: str) -> None:
    """Before: no ordinal ("Penultimate", "Second-to-last" read as a named anchor instead)."""
    p = parse_instruction(text)
    assert p.target_class == cls, p.target
    assert _ordinals(text) == [(n, "end")], _ordinals(text)
    said = {w.lower() for a in flat_anchors(text) for w in a[0].replace("-", " ").split()}
    assert not said & {"penultimate", "last", "second", "before"}, flat_anchors(text)


def test_last_week_is_no_count() -> None:
    """"the one I saw last week": a time, not a place in a row."""
    assert _ordinals("the blue car outside the bank, the one before last week's market") == []


def test_next_to_the_last_one_is_a_place_beside_it() -> None:
    """"next to the last house on X": beside that house, no count back from the end."""
    assert _ordinals("the red car parked next to the last house on Dunlin Street") == []
