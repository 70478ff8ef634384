"""Reading classes of issue 11 found by blind london-unseen-v9: an imperative "Fly" read as an
-ly adverb, a name set right after the target's class noun, "the City" as a place of the map,
an area bound kept close to its figure. Invented sentences."""

from __future__ import annotations

from worlds_flow.agents.heuristic_interpret import interpret


def test_fly_opening_a_route_is_no_adverb() -> None:
    """Before (v9 010): "Fly" ends in -ly, so it was skipped as the adverb of a relation
    ("Diagonally across X, ..."), the opener ran to the comma and the car park after "just
    south of" was the only object left: no target class ("Go up ..." read fine)."""
    interp, _ = interpret("Fly up Oak Street to the park, just south of the car park.")
    assert interp.target_class == "park", interp
    assert ("car park", "south_of") in [(a.phrase, a.relation) for a in interp.anchors], interp
    assert interpret("Diagonally across Elm Road, just past the bank, there is a small shop."
                     )[0].target_class == "shop"
