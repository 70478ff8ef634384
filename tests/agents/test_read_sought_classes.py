"""Which object is sought and how it is picked (issue 11, held-out set 4): superlatives without
"to" or without a map object, openers ended by "there's", form-style labels ("Target:",
"Location:"), the head noun of a fragment against later context nouns. Invented sentences, one
failure class per test."""

from __future__ import annotations

import pytest

from worlds_flow.agents.heuristic_interpret import parse_instruction


@pytest.mark.parametrize(("text", "kind", "anchor_cls"), [
    ("Of the three sheds, I want the one nearest the pond.", "closest_to", "water"),
    ("A row of garages; we need the garage closest the school gate.", "closest_to", "school"),
    ("Pick the bench farthest the fountain.", "farthest_from", "water"),
])
def test_a_superlative_without_to_takes_its_object(text: str, kind: str, anchor_cls: str) -> None:
    p = parse_instruction(text)
    assert p.superlative is not None and p.superlative[0] == kind, p.superlative
    i = p.superlative[1]
    assert i is not None and p.anchors[i].head_class == anchor_cls, p.anchors


def test_nearest_before_a_noun_is_no_relation() -> None:
    p = parse_instruction("The nearest building to the river, a white shed.")
    assert p.target_class == "building"


@pytest.mark.parametrize("text", [
    "The blue van at the back of the yard, closest to the skips.",
    "A small car in the lot, the one furthest from the recycling bins.",
])
def test_a_superlative_against_context_still_picks(text: str) -> None:
    p = parse_instruction(text)
    assert p.superlative is not None and p.superlative[0] in ("closest_to", "farthest_from")
    assert p.superlative[1] is None


@pytest.mark.parametrize(("text", "cls"), [
    ("Beside the old mill there's a small grey cottage with a red door.", "building"),
    ("Across the road from the pub there's a narrow footpath, by the hedge.", "road"),
])
def test_an_opener_ends_at_theres(text: str, cls: str) -> None:
    p = parse_instruction(text)
    assert p.target_class == cls, (p.target, p.target_class)


@pytest.mark.parametrize("text", [
    "Target: white pickup. Location: second spot from the left, Walmart lot by Route 4.",
    "Object: blue hatchback. Position: back row of the Aldi lot, near the trolley bay.",
])
def test_form_labels_are_no_names_and_locate_the_target(text: str) -> None:
    p = parse_instruction(text)
    assert p.target_class == "vehicle", (p.target, p.target_class)
    phrases = {a.phrase: a.relation for a in p.anchors}
    assert not {"Target", "Object", "Location", "Position"} & set(phrases), phrases
    store = next(ph for ph in phrases if ph in ("Walmart", "Aldi"))
    assert phrases[store] == "in_parking_of", phrases


def test_target_is_without_article_states_the_sought_object() -> None:
    p = parse_instruction("Look at the old stone chapel by the river. Target is the little "
                          "garden on the chapel's east side.")
    assert p.target_class == "park", (p.target, p.target_class)
    assert ("place_of_worship", "east_of") in [(a.head_class, a.relation) for a in p.anchors]
    assert not any(a.phrase == "Target" for a in p.anchors)


@pytest.mark.parametrize(("text", "rel"), [
    ("The bench on the library's south side.", "south_of"),
    ("A van parked at the school's far end.", "at_end_of"),
])
def test_a_possessed_part_is_read_as_part_of(text: str, rel: str) -> None:
    rels = [a.relation for a in parse_instruction(text).anchors]
    assert rel in rels, rels


@pytest.mark.parametrize("text", [
    "At the end of Mill Road there's a big red warehouse. Find the small shed right behind it.",
    "There's a big white house by the river. Look for the little house next to it.",
])
def test_a_later_request_against_it_seeks_the_new_object(text: str) -> None:
    p = parse_instruction(text)
    assert p.target.split()[-1] in ("shed", "house"), p.target
    assert "size" in p.attributes and p.attributes["size"] == "small", p.attributes
    assert p.anchors and p.anchors[0].head_class in ("building", "place_of_worship"), p.anchors


def test_a_later_request_without_it_keeps_the_first_target() -> None:
    p = parse_instruction("The tall brick warehouse by the canal. Find the warehouse with the "
                          "blue door.")
    assert "tall" in p.target, p.target
