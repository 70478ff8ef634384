"""Reading classes of issue 11 (blind porto-unseen-v2). Invented sentences."""

from __future__ import annotations

import pytest

from worlds_flow.agents.heuristic_interpret import interpret


@pytest.mark.parametrize(("text", "want"), [
    ("There's this little garden called Elm Gardens, I'd say around 900 square metres, and "
     "I'd like you to find it.", {"Elm Gardens"}),
    ("You'll see a small park, I'd guess 900 m2, next to the Birch Library.", {"Birch Library"}),
    ("We've been told it's the fountain in Oak Square; you'd spot it from above.", {"Oak Square"}),
])
def test_a_speakers_contraction_is_no_place(text: str, want: set[str]) -> None:
    """Before: a capitalised "I'd" / "You'll" / "We've" opened a name, so "I'd say" and "I'd"
    were named anchors near which the target was checked (and failed, a kilometre off)."""
    interp, _ = interpret(text)
    assert {a.phrase for a in interp.anchors if a.named} == want, interp.anchors
