"""Reading classes the vancouver missions v2 exposed (issue 11), on invented sentences: a named
place that has objects a later sentence picks from is where they are; a storey count said of a
group is not the target's, and "the one with only two" then gives the target's own; a pick's
words ("the nine-storey office one") are the picked member's; a sentence-initial -ly adverb is
no name; "the A and B junction" is the corner of A and B; "joined onto" attaches; the word
"parkade"."""

from __future__ import annotations

import pytest

from worlds_flow.agents.heuristic_interpret import interpret


def _anchors(text: str) -> dict[str, str]:
    _it, parse = interpret(text)
    return {a.phrase: a.relation for a in parse.anchors}


@pytest.mark.parametrize(("text", "cls", "sub", "sup"), [
    ("Elm Park has several baseball diamonds. Find the biggest of them.", "pitch", "baseball",
     "largest"),
    ("Rose Green has three tennis courts. Find the smallest of them.", "pitch", "tennis",
     "smallest"),
])
def test_a_named_place_that_has_the_objects_is_where_they_are(text: str, cls: str, sub: str,
                                                              sup: str) -> None:
    it, parse = interpret(text)
    assert (it.target_class, it.target_subtype, it.count) == (cls, sub, 1)
    assert it.superlative is not None and it.superlative.kind == sup
    assert [(a.phrase, a.relation) for a in parse.anchors] == [(text.split(" has")[0], "inside")]


def test_a_place_that_has_one_thing_and_no_pick_is_still_the_target() -> None:
    it, _ = interpret("Elm Park has a big pond. Fly to it.")
    assert it.target_class == "park" and it.target_name == "Elm Park"


@pytest.mark.parametrize(("text", "levels"), [
    ("On Ash Road there is a row of houses; most have two storeys. The target is the one with "
     "only three.", "3"),
    ("Along Ash Road stands a group of apartment buildings; all of them have four storeys. "
     "We want the one with just five, next to the Mill.", "5"),
])
def test_a_storey_count_of_the_group_is_not_the_targets(text: str, levels: str) -> None:
    it, _ = interpret(text)
    assert it.attributes.get("levels") == levels
    assert it.count == 1


def test_a_storey_count_of_the_target_itself_stays() -> None:
    it, _ = interpret("The house on Ash Road has three storeys.")
    assert it.attributes.get("levels") == "3"


def test_the_words_of_a_pick_are_the_picked_members() -> None:
    it, _ = interpret("Of the buildings along Ash Road, we want the seven-storey office one "
                      "close to Mill Lane.")
    assert (it.target_class, it.target_subtype, it.count) == ("building", "office", 1)
    assert it.attributes.get("levels") == "7"


@pytest.mark.parametrize("text", [
    "Diagonally across Mill Lane from the Rose Inn is a small shop.",
    "Directly opposite the Rose Inn, on Mill Lane, is a small shop.",
])
def test_an_adverb_opening_the_sentence_is_no_name(text: str) -> None:
    it, parse = interpret(text)
    assert it.target_class == "shop" and it.target_name is None
    assert all(not a.phrase.lower().endswith("ly") for a in parse.anchors)


def test_the_a_and_b_junction_is_their_corner() -> None:
    _it, parse = interpret("The cafe at the Ash Road and Mill Lane junction.")
    a = parse.anchors[0]
    assert (a.phrase, a.relation) == ("Ash Road", "at_corner_of")
    assert a.second is not None and a.second.phrase == "Mill Lane"


def test_joined_onto_attaches() -> None:
    assert _anchors("The two-storey building joined onto the Rose Inn.")["Rose Inn"] == \
        "attached_to"


@pytest.mark.parametrize(("text", "cls", "sub"), [
    ("The parkade on Ash Road.", "parking", "multi-storey"),
    ("The multi-storey parkade beside the Rose Inn.", "parking", "multi-storey"),
])
def test_north_american_object_words(text: str, cls: str, sub: str) -> None:
    it, _ = interpret(text)
    assert (it.target_class, it.target_subtype) == (cls, sub)


def test_both_the_a_and_b_are_two_places() -> None:
    """"the A and B" may be one pub's name, but "both the A and B" names two places."""
    it, parse = interpret("Adjoining both the Grapes and Kemble's there is a shed.")
    assert [a.phrase for a in parse.anchors] == ["Grapes", "Kemble's"]
    assert it.target_class == "building"
