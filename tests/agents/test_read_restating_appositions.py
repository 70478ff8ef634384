"""Reading leftovers of the munich-unseen-v9 round (issue 11): a target named first and then
restated in apposition by another of its names and its kind ('Harlow Square, the old Bexley
square -- ...'): the apposition is the same place, no anchor the target is near. Invented
sentences."""

from __future__ import annotations

import pytest

from worlds_flow.agents.heuristic_interpret import interpret


@pytest.mark.parametrize("text, other", [
    ("Harlow Square, the old Bexley square -- about half a hectare.", "Bexley"),
    ("Tamar Park, the former Quillon park, next to the library", "Quillon"),
    ("Orrin Plaza, the Elmfield square, some 3000 m2", "Elmfield"),
])
def test_a_name_restated_in_apposition_is_no_anchor(text: str, other: str) -> None:
    interp, _p = interpret(text)
    assert interp.target_name is not None and other not in interp.target_name, interp
    assert all(other not in a.phrase for a in interp.anchors), interp.anchors


@pytest.mark.parametrize("text, other", [
    ("Harlow Square, the Bexley church is on its north side", "Bexley church"),  # a clause
    ("Tamar Green, by the Quillon Library", "Quillon Library"),  # a relation: an anchor
])
def test_an_apposition_of_another_kind_or_a_relation_stays_an_anchor(text: str,
                                                                     other: str) -> None:
    interp, _p = interpret(text)
    assert any(other in a.phrase for a in interp.anchors), interp.anchors
