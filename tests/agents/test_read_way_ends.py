"""Where a way leads (issue 11, blind munich-unseen-v2 012: "Walk down Prälat-Miller-Weg to the
Heilig Geist church. The tree I mean is the one closest to the church."): the place a way along a
street goes to locates what the next sentence introduces, and "the church" said again there is
that named church, not any church. Invented sentences."""

from __future__ import annotations

import pytest

from worlds_flow.agents.heuristic_interpret import interpret


@pytest.mark.parametrize(("text", "cls", "name"), [
    ("Walk down Birch Lane to the St Aldric church. The tree I mean is the one closest to the "
     "church.", "tree", "St Aldric church"),
    ("Go along Oak Street to Rowan Park. The bench nearest the park is the one.",
     "amenity", "Rowan Park"),
])
def test_the_place_a_way_leads_to_said_again_is_that_named_place(
        text: str, cls: str, name: str) -> None:
    """Before: the way's named end was held with the way (no anchor), so "the church" of the
    next sentence was a bare church the map cannot resolve, and the trees were ranked by none."""
    interp, _ = interpret(text)
    assert interp.target_class == cls, interp
    assert [a.phrase for a in interp.anchors] == [name], interp
    sup = interp.superlative
    assert sup is not None and sup.kind == "closest_to" and sup.anchor == 0, interp


def test_the_place_a_way_leads_to_locates_the_next_sentences_object() -> None:
    """Before: "Walk down A to B. There is a small fountain there." kept no anchor at all."""
    interp, _ = interpret("Walk down Birch Lane to Rowan Library. There is a small fountain "
                          "there.")
    assert interp.target_class == "water", interp
    assert ("near", "Rowan Library") in [(a.relation, a.phrase) for a in interp.anchors], interp


def test_a_way_along_a_road_to_a_road_ends_at_their_corner() -> None:
    """"Go along A to B", both roads: where A meets B, as "until you reach B" reads it."""
    interp, _ = interpret("Go along Oak Street to Pine Road. At that corner there is a small "
                          "church.")
    corner = [(a.phrase, a.second.phrase if a.second else None) for a in interp.anchors
              if a.relation == "at_corner_of"]
    assert corner == [("Oak Street", "Pine Road")], interp


@pytest.mark.parametrize("text", [
    "Can you find Place du Moulin? It's where the Tramway du Parc comes out, on Rue Haute.",
    "The small square is where the Elm Tramway starts.",
    "Look for the little plaza where the Funiculaire Bleu ends, on Rue Haute.",
])
def test_where_a_named_way_comes_out_or_ends_is_at_its_end(text: str) -> None:
    """Before: the verb joined the way's name ("Tramway du Parc comes"), and the place was only
    near it, though it lies where the way comes out (at its end)."""
    interp, _ = interpret(text)
    ends = [a.phrase for a in interp.anchors if a.relation == "at_end_of"]
    assert len(ends) == 1 and ends[0] in ("Tramway du Parc", "Elm Tramway", "Funiculaire Bleu"), \
        interp.anchors
    assert not any(a.phrase.endswith(("comes", "starts", "ends")) for a in interp.anchors)


@pytest.mark.parametrize("text", ["The small square where the Elm Fountain runs over the steps.",
                                  "The bench by the Elm Fountain goes unnoticed."])
def test_a_verb_after_a_name_is_no_name_word(text: str) -> None:
    """Before: an unknown lower-case word continued the name ("Elm Fountain runs"), though a
    verb's -s form follows a name, never ends one."""
    interp, _ = interpret(text)
    assert "Elm Fountain" in [a.phrase for a in interp.anchors], interp.anchors
