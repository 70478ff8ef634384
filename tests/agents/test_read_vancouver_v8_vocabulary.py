"""Vocabulary of the end-of-round blind set's misses (issue 11, vancouver-unseen-v8): the words
people say for a place the map tags by another name. Invented sentences, one class per test."""

from __future__ import annotations

import pytest

from worlds_flow.agents.heuristic_interpret import parse_instruction


@pytest.mark.parametrize("text", [
    "The off-leash area behind the community centre, about 600 m2.",
    "A fenced dog run at the north end of the green.",
    "The dog park next to the tennis courts.",
    "The small off-leash dog area inside Alder Park.",
])
def test_a_place_where_dogs_run_free_is_a_dog_park(text: str) -> None:
    p = parse_instruction(text)
    assert (p.target_class, p.target_subtype) == ("park", "dog_park"), (p.target, p)


@pytest.mark.parametrize(("text", "name"), [
    ("Chapel Square, the small park across Elm Street from the post office.", "Chapel Square"),
    ("Fly to Market Plaza, a little park beside the school.", "Market Plaza"),
])
def test_a_name_of_object_words_described_by_an_apposition_is_a_name(text: str,
                                                                      name: str) -> None:
    p = parse_instruction(text)
    assert (p.target_class, p.target_name) == ("park", name), (p.target, p)


def test_the_one_name_a_group_is_all_called_is_the_targets() -> None:
    p = parse_instruction("Two ponds in the garden are both called Mirror Pond. The smaller one.")
    assert (p.target_class, p.target_name) == ("water", "Mirror Pond"), (p.target, p)


def test_an_aquarium_is_a_place_to_locate_by() -> None:
    p = parse_instruction("The largest tank at the aquarium, near the seawall.")
    assert ("aquarium", "poi") in [(a.phrase, a.head_class) for a in p.anchors], p.anchors
