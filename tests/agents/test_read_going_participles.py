"""A verb of going whose base form is also a noun ("a cycle", "a ride", "a jog") opening a
description in its -ing / -ed form (read30b's leftover: "Cycling down X, ..." read "Cycling" as
a name, and as the target's own name): a going along the street, as "Walking down X" already
is. Invented sentences."""

from __future__ import annotations

import pytest

from tests.agents.reading_views import flat_anchors
from worlds_flow.agents.heuristic_interpret import parse_instruction


@pytest.mark.parametrize("text", ["Cycling down Marlow Road, the shop on the left",
                                  "Jogging along Marlow Road, the bench by the pond",
                                  "Riding up Marlow Road, the shop on the corner",
                                  "Strolling down Marlow Road, the shop on the left"])
def test_a_going_participle_opening_a_sentence_is_no_name(text: str) -> None:
    """Before: the participle read as a name (an anchor near it, and the target's name)."""
    first = text.split()[0]
    phrases = [ph for ph, _r in flat_anchors(text)]
    assert first not in phrases and "Marlow Road" in phrases, phrases
    assert parse_instruction(text).target_name is None


def test_the_noun_stays_a_noun() -> None:
    """"the cycle lane": the base form is no verb of going (a road word, as before)."""
    p = parse_instruction("the bench next to the cycle lane by Marlow Road")
    assert p.target_class == "amenity", p
    assert "Marlow Road" in [ph for ph, _r in flat_anchors(
        "the bench next to the cycle lane by Marlow Road")]
