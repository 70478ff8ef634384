"""A bracket after a name saying what kind of place it is ("by St Anselm (a Norman church)") is
an aside on that name: its noun is neither the sought object nor an anchor of its own, and the
target named after a colon stays the target. london-unseen-v16 007's class (issue 11).
Invented sentences."""

from __future__ import annotations

from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.agents.reading.name_asides import name_asides_dropped


def test_a_kind_aside_after_an_anchor_name_is_no_target() -> None:
    interp, _ = interpret("In Quillby Churchyard, the small yard by St Anselm (a Norman church): "
                          "the Harrow Memorial.")
    assert interp.target_class == "poi" and interp.target_subtype == "memorial"
    assert interp.target_name == "Harrow Memorial"
    phrases = [a.phrase for a in interp.anchors]
    assert "St Anselm" in phrases and not any("Norman" in p for p in phrases), phrases


def test_an_aside_on_an_anchor_adds_no_anchor() -> None:
    interp, _ = interpret("The bench beside St Anselm (a Norman church) on Fallow Street.")
    assert interp.target_subtype == "bench"
    assert [(a.phrase, a.relation) for a in interp.anchors] == [
        ("St Anselm", "next_to"), ("Fallow Street", "along")], interp.anchors


def test_brackets_that_are_no_kind_aside_stay() -> None:
    for text in ("the shed (a small one) behind Pell House",  # after a common noun
                 "the lawn by Ostley Hall (a pond lies 60 m off)",  # a clause, no kind noun last
                 "the kiosk by Marrow Park (the one with a bandstand)"):  # no indefinite article
        assert name_asides_dropped(text) == text
    assert name_asides_dropped("by St Anselm (a Norman church): the X") == "by St Anselm: the X"
