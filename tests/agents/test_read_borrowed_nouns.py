"""Class words of another language kept untranslated as common nouns (issue 11,
porto-unseen-v9): "the jardim by X", "the chafariz", "the praca behind the market" are a
garden, a fountain and a square, as the English words are."""

from __future__ import annotations

from worlds_flow.agents.heuristic_interpret import interpret


def test_a_borrowed_class_noun_is_the_target_class() -> None:
    """Before: "The jardim by Rua Nova, with the swings in it" had no target class, so the named
    places around it were taken for the target."""
    interp, _ = interpret("The jardim by Largo do Moinho, about 500 m2.")
    assert (interp.target_class, interp.target_subtype) == ("park", "garden")
    interp, _ = interpret("the fontana in front of the Museo Civico")
    assert (interp.target_class, interp.target_subtype) == ("water", "fountain")


def test_a_borrowed_class_noun_gives_an_anchor_its_class() -> None:
    interp, _ = interpret("the bench in the praca behind the market")
    assert ("praca", "inside", "plaza") in [(a.phrase, a.relation, a.cls) for a in interp.anchors]


def test_a_name_the_borrowed_word_leads_is_still_a_name() -> None:
    interp, _ = interpret("jardim do lameiro")
    assert (interp.target_class, interp.target_name) == ("park", "jardim do lameiro")


def test_a_borrowed_word_inside_a_name_gives_it_no_class() -> None:
    """"Creche e Jardim Infantil do X" is a kindergarten: "jardim" says a garden only as the
    name's first word ("Jardim do Lameiro") or as a common noun."""
    interp, _ = interpret("The lawn between the Instituto Nova and the ABC - Creche e Jardim "
                          "Infantil Sol Nascente.")
    second = interp.anchors[0].second
    assert second is not None and second.cls is None
