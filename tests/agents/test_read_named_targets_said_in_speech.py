"""Targets named the way people speak (issue 11, monaco-unseen-v5): a question that names the
sought object ("Where's the X?"), a name the speaker gives it ("I think it's called X: a small
church ..."), a name taken back ("X - no, sorry, I mean Y"), and a clause that names a noun
("the small park ... is X"). Invented sentences and names, one failure class per test."""

from __future__ import annotations

from worlds_flow.agents.heuristic_interpret import parse_instruction


def _name(text: str) -> str | None:
    p = parse_instruction(text)
    return None if p.target_name is None else p.target_name


def test_a_question_names_the_sought_object() -> None:
    for text in ("Where's the Chapelle des Moulins? It's on Rue Verte, I think.",
                 "Where is the Chapelle des Moulins? It's on Rue Verte.",
                 "Can you find the Chapelle des Moulins? It's on Rue Verte."):
        p = parse_instruction(text)
        assert (p.target_class, p.target_name) == ("place_of_worship", "Chapelle des Moulins"), \
            (text, p.target, p.target_name)
        assert [a.phrase for a in p.anchors if a.relation != "near"] == ["Rue Verte"], p.anchors
    # a question with a generic noun keeps it, and no question word becomes a name
    p = parse_instruction("Where's the small pond? It's beside Rue Verte.")
    assert (p.target_class, p.target_name) == ("water", None), (p.target, p.target_name)
    assert [a.phrase for a in p.anchors] == ["Rue Verte"], p.anchors


def test_a_name_the_speaker_gives_it_is_the_targets_own() -> None:
    for text in ("I think it's called the Maison Verte: a small chapel on Rue Haute, right up "
                 "against the bakery.",
                 "There's a small chapel on Rue Haute. I think it's called Maison Verte.",
                 "The small chapel on Rue Haute; it is called the Maison Verte."):
        p = parse_instruction(text)
        assert (p.target_class, p.target_name) == ("place_of_worship", "Maison Verte"), \
            (text, p.target, p.target_name)
    # Guard: a name of a place beside it is still only a place ("near the Maison Verte")
    p = parse_instruction("The small chapel on Rue Haute near the Maison Verte.")
    assert (p.target_class, p.target_name) == ("place_of_worship", None), p.target_name


def test_a_name_taken_back_is_neither_target_nor_anchor() -> None:
    for text in ("Chapelle Rose - no, sorry, I mean the Chapelle Bleue, on Rue Haute beside the "
                 "bakery.",
                 "Go to the Chapelle Rose, no wait, the Chapelle Bleue on Rue Haute."):
        p = parse_instruction(text)
        assert p.target_name == "Chapelle Bleue", (text, p.target_name)
        assert all("Rose" not in a.phrase for a in p.anchors), p.anchors
    # Guard: a value taken back still swaps the value, and a place that is not taken back stays
    p = parse_instruction("The white car by the Chapelle Rose, no wait, the grey one.")
    assert p.attributes.get("colour") == "gray", p.attributes
    assert [a.phrase for a in p.anchors] == ["Chapelle Rose"], p.anchors
    # Guard: "no wait I mean the front garden" after a name takes back no name ("I" is none)
    p = parse_instruction("The back garden of the house on Rue Verte, no wait I mean the front "
                          "garden.")
    assert "Rue Verte" in [a.phrase for a in p.anchors], p.anchors


def test_a_way_of_street_names_ends_at_its_semicolon() -> None:
    p = parse_instruction("Take Elm Road and turn off into Oak Lane; the small park on it is "
                          "Rose Garden.")
    assert (p.target_class, p.target_name) == ("park", "Rose Garden"), (p.target, p.target_name)
    assert {a.phrase for a in p.anchors} >= {"Elm Road", "Oak Lane"}, p.anchors
    # Guard: a route verb with an object of its own is no way of names
    p = parse_instruction("Take the small park; the one on Elm Road.")
    assert p.target_class == "park", p.target


def test_a_names_words_are_no_attribute_of_the_target() -> None:
    p = parse_instruction("The small park on it is Square Rose.")
    assert p.target_name == "Square Rose" and "shape" not in p.attributes, p.attributes
    # Guard: the same word said of it, not in a name, is its shape
    assert parse_instruction("The park on it is square.").attributes.get("shape") == "square"


def test_a_way_opened_with_no_verb_ends_at_its_semicolon() -> None:
    for text in ("Up Elm Road, then turn into Oak Lane; the small park right there, by the "
                 "Old Mill, is Rose Garden.",
                 "Down Elm Road and left into Oak Lane; the small park on it is Rose Garden.",
                 "Along Elm Road, then right into Oak Lane; the small park there is Rose Garden."):
        p = parse_instruction(text)
        assert (p.target_class, p.target_name) == ("park", "Rose Garden"), \
            (text, p.target, p.target_name)
        # the way passes Elm Road up to its turn into Oak Lane (`way.passed_before_a_turn`)
        phrases = {a.phrase for a in p.anchors}
        assert "Oak Lane" in phrases and "Elm Road" not in phrases, p.anchors
    # Guard: a way with no semicolon runs on into what is sought
    p = parse_instruction("Up Elm Road, then turn into Oak Lane and find the red van by the gate.")
    assert p.target_class == "vehicle", p.target
