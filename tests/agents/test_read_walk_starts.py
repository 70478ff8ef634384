"""The start of a walk along a named street (issue 11, helsinki-unseen-v2 002): it tells which end
the walk sets out from, not a place the target is near. Invented sentences."""

from __future__ import annotations

import pytest

from worlds_flow.agents.heuristic_interpret import interpret


@pytest.mark.parametrize(("text", "street"), [
    ("Walking north up Mill Street from the Corn Exchange, the seven-storey Iron House is the "
     "building on your right-hand side.", "Mill Street"),
    ("Heading east along Elm Road from Oak Square, the old Birch Hall is on your left.",
     "Elm Road"),
])
def test_a_named_start_of_a_walk_along_a_street_is_no_anchor(text: str, street: str) -> None:
    """Before: the named start was read "near" (a generic one, "from the bridge", already was no
    anchor), and the named target 280 m up the street from it failed that check and lost to a
    look-alike by the start."""
    interp, _ = interpret(text)
    phrases = [a.phrase for a in interp.anchors]
    assert street in phrases and not any(p in ("Corn Exchange", "Oak Square") for p in phrases), \
        interp


def test_a_part_of_a_place_the_walk_starts_at_stays() -> None:
    """"from the south-west corner of X ... right away on your right": a spot, kept."""
    interp, _ = interpret("Walking south down Mill Street from the south-west corner of Oak "
                          "Square, the two-storey house right away on your right.")
    assert "Oak Square" in [a.phrase for a in interp.anchors], interp


@pytest.mark.parametrize("text", [
    "Count from Elm Hall on Oak Square: 1 street north of it, across Mill Road, stands the "
    "library building.",
    "Count from Elm Hall: two streets north of it, across Mill Road, stands the library building.",
])
def test_streets_counted_from_a_start_place_the_target_that_way_of_it(text: str) -> None:
    """Before: "Count" was read as a name and the whole text as the target, with no class (and
    once the directive was read, "1 street north of it" put the target south of the street
    counted): the streets are counted from the start, so the target is north of it
    (helsinki-unseen-v2 009)."""
    interp, _ = interpret(text)
    assert interp.target_class == "building", interp
    rel = {a.phrase: a.relation for a in interp.anchors}
    assert rel.get("Elm Hall") == "north_of" and "Count" not in rel, interp
    assert not any("street" in p for p in rel), interp
