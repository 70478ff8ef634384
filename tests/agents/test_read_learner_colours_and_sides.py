"""English as a second language (issue 11, held-out set 33): a colour said with the noun
"colour" ("Van with colour dark blue", "the colour is red and white") is the colour of the thing
described, two colours of one body kept as a pair. Invented sentences, one failure class per
test."""

from __future__ import annotations

import pytest

from worlds_flow.agents.heuristic_interpret import parse_instruction


@pytest.mark.parametrize(("text", "colour"), [
    ("Van with colour dark blue is standing next to the bakery Orlandi", "dark blue"),
    ("Car with the colour light grey is parked behind from the library", "light gray"),
    ("Lorry with colour red and white is standing near of the depot", "red and white"),
    ("There is a small van which is parked behind of the chapel, the colour is red and white",
     "red and white"),
    ("A car parked in the front of the pharmacy, colour is silver", "silver"),
])
def test_a_colour_said_with_the_noun_colour_is_the_targets(text: str, colour: str) -> None:
    """Before: "with colour X" gave no colour; "the colour is A and B" gave A only."""
    p = parse_instruction(text)
    assert p.target_class == "vehicle", p.target
    assert p.attributes.get("colour") == colour, p.attributes


def test_a_colour_of_a_part_stays_the_parts() -> None:
    """"with colour of the walls": no colour word follows, nothing is read."""
    p = parse_instruction("The house with colour of the walls like the church, near the school")
    assert "colour" not in p.attributes, p.attributes
