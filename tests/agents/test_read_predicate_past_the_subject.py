"""Heldout35 classes (issue 11): what the main copula says of a target that opens its sentence.

- Past the subject's own post-modifier, a relative clause, an aside set off by commas or a
  place phrase ("A trailer, which was left beside the barn, is red", "The van that is parked
  outside X is small and white", "A pram beside the shed is blue"): the adjectives are the
  target's. Read before, only a copula right after "it" / "which" / its noun counted, so they
  were lost.
- A colour compound after a copula ("it is blue-grey", "silver-grey") is one shade, the first
  word's, as it is before the noun ("a blue-grey car"). Read before, it was two colours.
Invented sentences."""

from __future__ import annotations

import pytest

from worlds_flow.agents.heuristic_interpret import interpret

PAST_THE_SUBJECT = (
    ("A trailer, which was left by the gate beside the barn at Coldby Farm, is red with a "
     "white roof", "colour", "red"),
    ("The van that is parked outside Elm Lodge is small and white", "colour", "white"),
    ("The van that is parked outside Elm Lodge is small and white", "size", "small"),
    ("A caravan beside the shed on Lark Lane is yellow", "colour", "yellow"),
    ("The pond, just inside the gate of Ashby Park, is small", "size", "small"),
)


@pytest.mark.parametrize(("text", "key", "value"), PAST_THE_SUBJECT)
def test_the_main_copula_past_a_post_modifier_is_the_targets(text: str, key: str,
                                                             value: str) -> None:
    interp, _ = interpret(text)
    assert interp.attributes.get(key) == value, interp.attributes


@pytest.mark.parametrize("text", (
    "The car behind the house on Lark Lane is parked on the kerb",
    "The shed which has one window and the door is green, beside Ashby Hall"))
def test_a_copula_that_says_no_adjective_of_it_gives_none(text: str) -> None:
    interp, _ = interpret(text)
    assert "colour" not in interp.attributes and "size" not in interp.attributes, interp


@pytest.mark.parametrize("text", ("A car behind the shop on Lark Lane. It is blue-grey.",
                                  "A van, parked behind Ashby Hall, is blue-grey"))
def test_a_colour_compound_after_a_copula_is_one_shade(text: str) -> None:
    interp, _ = interpret(text)
    assert interp.attributes.get("colour") == "blue", interp.attributes
