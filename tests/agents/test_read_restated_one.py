"""A target restated by "one" in its own sentence (issue 11): "the shed, the small one, ...",
"the hall, it's a tall one", "the courts, the red ones": what describes "one" describes the
target; a ruled-out look-alike ("not the square one") does not. Invented sentences."""

from __future__ import annotations

import pytest

from worlds_flow.agents.heuristic_interpret import parse_instruction


@pytest.mark.parametrize(("text", "key", "value"), [
    ("the shed, the small one, near the old barn", "size", "small"),
    ("the office block, it's a tall one, next to the canal", "size", "tall"),
    ("the fountain, it's the round one, not the square one, near the church", "shape", "round"),
    ("the courts, the two of them, the red ones, next to the school", "colour", "red"),
])
def test_what_describes_the_restating_one_is_the_targets(text: str, key: str, value: str) -> None:
    p = parse_instruction(text)
    assert p.attributes.get(key) == value, p.attributes


def test_a_ruled_out_one_describes_nothing() -> None:
    p = parse_instruction("the fountain, not the square one, near the church")
    assert "shape" not in p.attributes, p.attributes


def test_a_restating_one_without_its_article_describes_the_target() -> None:
    p = parse_instruction("The pond of Elm Park, long green one with reeds, near the cafe")
    assert (p.attributes.get("colour"), p.attributes.get("size")) == ("green", "long"), \
        p.attributes


def test_it_is_the_same_noun_again_restates_the_target() -> None:
    p = parse_instruction("The bowling green next to the school, it's the big green lawn with a "
                          "fence")
    assert p.attributes.get("colour") == "green", p.attributes


def test_a_thing_placed_next_to_it_is_no_restatement() -> None:
    p = parse_instruction("the pond in the park, next to it is a smaller pond")
    assert p.superlative is None and "size" not in p.attributes, p


@pytest.mark.parametrize("text", ["the pool, the oval one, near the house",
                                  "the pool, it's the oval one, near the house"])
def test_a_shape_that_is_also_a_noun_describes_the_restating_one(text: str) -> None:
    """"oval" names a sports ground too; before "one" it is the shape."""
    assert parse_instruction(text).attributes.get("shape") == "round"
