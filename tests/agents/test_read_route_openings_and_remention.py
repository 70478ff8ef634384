"""Reading classes of issue 11 left by the blind vancouver-unseen-v4 set: a demonstrative that
re-mentions the target in a closing request, route-directive openings ("Head to the corner of A
and B. The little park on that corner is X"), a copula that names the target. Invented sentences."""

from __future__ import annotations

import pytest

from worlds_flow.agents.heuristic_interpret import interpret


@pytest.mark.parametrize(("text", "cls", "anchor"), [
    ("Behind Pine Hall there's a baseball field, the diamond by the fence, please find that "
     "field.", "pitch", ("behind", "Pine Hall")),
    ("Next to Cedar Library there is a community garden, it's the plots by the path; locate "
     "this garden.", "landuse", ("next_to", "Cedar Library")),
])
def test_a_demonstrative_repeating_the_targets_noun_is_the_target(
        text: str, cls: str, anchor: tuple[str, str]) -> None:
    """Before: "find that field" was read as a new target (a bare field is grass, another class
    than the baseball field) and the field introduced first became an anchor near it."""
    interp, _ = interpret(text)
    assert interp.target_class == cls, interp
    assert anchor in [(a.relation, a.phrase) for a in interp.anchors], interp


@pytest.mark.parametrize(("text", "cls", "first", "second"), [
    ("Head to the corner of Birch Road and Maple Avenue. The small garden on that corner is "
     "Rowan Square, go there.", "park", "Birch Road", "Maple Avenue"),
    ("Go along Oak Street until you reach Pine Road. At that corner there is a 12-storey block; "
     "that block is the target.", "building", "Oak Street", "Pine Road"),
    ("Walk to the corner of Ash Lane and Hazel Road. There is a small church there.",
     "place_of_worship", "Ash Lane", "Hazel Road"),
])
def test_a_route_directive_locates_the_object_a_later_sentence_introduces(
        text: str, cls: str, first: str, second: str) -> None:
    """Before: the way's first sentence, all names, was read as the target (a street) and the
    later sentence's object never read; or the object was read with no anchor at all, the
    corner the way reaches lost ("Go along A until you reach B": where A meets B)."""
    interp, _ = interpret(text)
    assert interp.target_class == cls, interp
    corner = [(a.phrase, a.second.phrase if a.second else None) for a in interp.anchors
              if a.relation == "at_corner_of"]
    assert corner == [(first, second)], interp


def test_the_first_object_met_going_a_way_from_a_start_is_the_nearest_in_that_direction(
        ) -> None:
    """Before: "Start from X and go east. The first park you come to ..." kept no anchor (the
    start lives in the way's sentence) and no superlative ("first" is no ordinal of a row)."""
    interp, _ = interpret("Start from Alder Marina and go east. The first park you come to, "
                          "about 300 m on, is the one.")
    assert interp.target_class == "park", interp
    assert [(a.relation, a.phrase) for a in interp.anchors] == [("east_of", "Alder Marina")]
    assert interp.superlative is not None and interp.superlative.kind == "closest_to"
    assert interp.superlative.anchor == 0, interp


@pytest.mark.parametrize(("text", "name"), [
    ("The little park behind the library is Rowan Square.", "Rowan Square"),
    ("The small garden on that corner is called Hazel Green, go there.", "Hazel Green"),
])
def test_a_copula_closing_on_a_name_names_the_target(text: str, name: str) -> None:
    """Before: "the little park ... is Rowan Square" left the park unnamed (the name, a Square
    by its head word, became an anchor near it); "... is called X" named nothing, "called" not
    standing right after the target's noun."""
    interp, _ = interpret(text)
    assert interp.target_class == "park", interp
    assert interp.target_name == name, interp


@pytest.mark.parametrize(("text", "anchor"), [
    ("The tree closest to the Capela de Santa Rita, the chapel just north of Praça do Mercado.",
     "Capela de Santa Rita"),
    ("Find the bench nearest to Holm Church, the church just east of Elm Square.",
     "Holm Church"),
])
def test_a_compass_phrase_locating_an_anchor_gives_the_target_nothing(text: str,
                                                                     anchor: str) -> None:
    """Before: the apposition's place ('just north of Y') was read flat as a place the target
    is near, so the tree closest to the church (87 m from Y in porto-unseen-v1 012) failed it
    and a tree nearer Y won. North of Y says no how far; a corner or "on X" does, and stays
    read flat (test_read_anchor_of_anchor)."""
    interp, _ = interpret(text)
    assert [a.phrase for a in interp.anchors] == [anchor], interp
    assert interp.superlative is not None and interp.superlative.kind == "closest_to"
    assert interp.superlative.anchor == 0, interp
