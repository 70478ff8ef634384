"""Class words of another language written without their accents (issue 11, porto-unseen-v9):
annotators type "praca", "calcada", "basilica" for "praça", "calçada", "basílica"; the plain
spelling leads a name as the accented one does."""

from __future__ import annotations

from worlds_flow.agents.heuristic_interpret import interpret


def test_an_unaccented_square_word_leads_a_lower_case_name() -> None:
    """Before: "praca do lameiro" was no name (no class, no target name): only "praça" led one."""
    interp, _ = interpret("fly to praca do lameiro")
    assert (interp.target_class, interp.target_name) == ("plaza", "praca do lameiro")


def test_an_unaccented_street_word_leads_an_anchor_name() -> None:
    anchors = [(a.phrase, a.cls) for a in interpret("the cafe on calcada da ribeirinha")[0].anchors]
    assert ("calcada da ribeirinha", "road") in anchors


def test_an_unaccented_leading_class_word_gives_a_name_its_class() -> None:
    interp, _ = interpret("Basilica de Santo Amaro")
    assert interp.target_class == "place_of_worship"
