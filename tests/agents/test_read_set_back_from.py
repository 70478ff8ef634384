"""Reading class of issue 11 (blind london-unseen-v15 007): "set back from X" places the target a
little way off X, near it (a yard behind the street's frontage), so X is an anchor; before, the
phrase was no relation and the sentence it opened lost its places. Invented sentences."""

from __future__ import annotations

import pytest

from worlds_flow.agents.heuristic_interpret import interpret


@pytest.mark.parametrize("text", [
    "Set back from Quillon Street there's a small car park, right by Marrowby Square.",
    "The little garden set back from Quillon Street, by Marrowby Square.",
])
def test_set_back_from_a_street_is_near_it(text: str) -> None:
    interp, _ = interpret(text)
    relations = {a.phrase: a.relation for a in interp.anchors}
    assert relations.get("Quillon Street") == "near", interp
    assert "Marrowby Square" in relations, interp
    assert "Set" not in relations, interp
