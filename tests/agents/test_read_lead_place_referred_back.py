"""A description that opens with a place's name and, after a colon, picks the sought object
by that place ("quarry walk, eastfield: the smallest of the little ponds beside it", "Quarry
Walk: the pond next to it"): the pronoun refers back to the opening name, so that name is where
to look, not the target; the target is the noun phrase after the colon. Read as the target named
first, the place itself was committed. london-unseen-v17 013's class (issue 11). Invented
sentences."""

from __future__ import annotations

import pytest

from worlds_flow.agents.heuristic_interpret import interpret


@pytest.mark.parametrize("text, noun", [
    ("quarry walk, eastfield: the smallest of the little ponds beside it (each about 30 m2)",
     "ponds"),
    ("Quarry Walk, Eastfield: the pond next to it", "pond"),
    ("Quarry Walk - the largest of the trees beside it", "trees"),
])
def test_an_opening_place_the_pick_refers_back_to_is_an_anchor(text: str, noun: str) -> None:
    interp, _parse = interpret(text)
    assert interp.target.endswith(noun), interp
    assert (interp.target_name or "").lower() != "quarry walk", interp
    assert any(a.phrase.lower() == "quarry walk" for a in interp.anchors), interp.anchors


def test_an_opening_name_described_after_the_colon_stays_the_target() -> None:
    """"Quarry House: a six-storey building by the pond": the apposition describes the name."""
    interp, _parse = interpret("Quarry House: a six-storey building by the pond")
    assert interp.target_name == "Quarry House", interp


def test_it_of_a_later_phrase_is_the_named_target() -> None:
    """"X in Y: a park ..., much bigger than the rose garden inside it": "it" is the park
    named first, the rose garden's relation a later phrase's."""
    interp, _parse = interpret("Parc des Saules in Eastfield: a park of about two hectares, "
                               "much bigger than the rose garden inside it.")
    assert interp.target_name == "Parc des Saules", interp
