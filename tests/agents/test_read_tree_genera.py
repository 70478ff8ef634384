"""A tree's botanical genus written with its capital ("nine Platanus trees") is the trees' kind,
no proper name: the counted trees stay the group the pick is made from. Blind munich-unseen-v9
010 (issue 11): "X has twelve Robinia trees round it; I want the one closest to Y" read X, the
square, as the target and "Robinia" as a named anchor. Invented sentences."""

from __future__ import annotations

from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.agents.reading.tree_genera import genera_lowered


def test_a_capitalised_genus_before_trees_keeps_the_trees_the_target() -> None:
    text = ("Lindenplatz has nine Platanus trees round it; I want the one closest to the "
            "Volksschule am Lindenplatz.")
    interp, _ = interpret(text)
    assert interp.target_class == "tree", interp
    phrases = [a.phrase for a in interp.anchors]
    assert "Platanus" not in phrases, phrases
    assert any(a.phrase == "Lindenplatz" and a.relation == "inside" for a in interp.anchors), \
        interp.anchors
    assert interp.superlative is not None and interp.superlative.kind == "closest_to"
    assert interp.anchors[interp.superlative.anchor].phrase == "Volksschule am Lindenplatz"


def test_only_a_genus_before_a_tree_noun_is_lowered() -> None:
    assert genera_lowered("the Tilia cordata tree by Acer Road") == \
        "the tilia cordata tree by Acer Road"
    assert genera_lowered("the Weber trees on Elm Street") == "the Weber trees on Elm Street"


def test_a_tree_kind_opening_a_sentence_is_no_name() -> None:
    """"Oak tree, one of the two called Carvalho ...": the sentence's capital on the kind word
    made "Oak" the tree's name and a named anchor, so the name given after "called" was lost
    (blind porto-unseen-v9 009). Invented sentences."""
    interp, _ = interpret("Oak tree, one of the two called Carvalho in the Escola Verde garden: "
                          "the one nearest the Casa Azul.")
    assert interp.target_class == "tree", interp
    assert interp.target_name == "Carvalho", interp
    assert "Oak" not in [a.phrase for a in interp.anchors], interp.anchors
    interp, _ = interpret("Maple tree near the school.")
    assert interp.target_class == "tree" and interp.target_name is None, interp


def test_a_tree_kind_is_lowered_only_where_a_sentence_starts() -> None:
    assert genera_lowered("Yew tree by the gate. Pine trees line it.") == \
        "yew tree by the gate. pine trees line it."
    assert genera_lowered("the Royal Oak tree on Elm Street") == \
        "the Royal Oak tree on Elm Street"
