"""Reading leftovers of the vancouver-unseen-v10 round (issue 11): a map's compound place name
written with a spaced hyphen between two place names ("X Park - Y Fields", as OSM maps a
sports ground inside a park) is one name, not a park named X with a second place set off as
the target's name. Invented sentences, one failure class per test."""

from __future__ import annotations

import pytest

from worlds_flow.agents.heuristic_interpret import interpret


@pytest.mark.parametrize("text, name", [
    ("the pitch in Larkmoor Park - Orrin Fields, about a hectare", "Larkmoor Park - Orrin Fields"),
    ("a bench inside Tamar Square - Quillon Park", "Tamar Square - Quillon Park"),
    ("the playground in Harwick Green - Elmfield Park near the school",
     "Harwick Green - Elmfield Park"),
])
def test_two_place_names_joined_by_a_spaced_hyphen_are_one_name(text: str, name: str) -> None:
    interp, parsed = interpret(text)
    assert interp.target_name is None, interp
    assert [a.phrase for a in parsed.anchors if a.named][:1] == [name], parsed.anchors


@pytest.mark.parametrize("text", [
    "the small garden next to the Orrin Library - Orrin Court, some 300 m2",  # a building first
    "the lawn beside Larkmoor Park -- Orrin Green, some 300 m2",  # a double dash sets it off
])
def test_a_dash_after_a_building_or_a_double_dash_still_sets_a_name_off(text: str) -> None:
    interp, _p = interpret(text)
    assert interp.target_name in ("Orrin Court", "Orrin Green"), interp
