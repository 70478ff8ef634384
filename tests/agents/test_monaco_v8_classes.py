"""Reading and grounding classes of issue 11 (blind monaco-unseen-v8): a look-alike said after a
relation word, with a degree word before its comparative ("a pitch next to a much bigger one"),
so the target is the smaller of the pair, not the largest. Invented sentences."""

from __future__ import annotations

import pytest

from worlds_flow.agents.heuristic_interpret import interpret


@pytest.mark.parametrize(("text", "kind"), [
    ("a tennis court of about 600 m2 beside a much larger one, off Elm Road", "smallest"),
    ("a pond next to a far bigger one", "smallest"),
    ("the playground by a slightly smaller one near Oak Street", "largest"),
    ("a pond by Elm Courts; there's a much larger one next to it", "smallest"),
])
def test_a_lookalike_after_a_relation_word_makes_the_target_the_other(text: str,
                                                                      kind: str) -> None:
    """Before: "next to a much bigger one" was read as the target's own comparative, the
    largest of the matching pitches (the degree word hid the article, and only "there is" /
    "with" said a look-alike)."""
    interp, _ = interpret(text)
    assert interp.superlative is not None and interp.superlative.kind == kind


def test_the_target_said_bigger_stays_the_larger() -> None:
    """A comparative the target is said to be ("the pond is the bigger one") stays its own."""
    interp, _ = interpret("the pond by Elm Courts is the bigger one")
    assert interp.superlative is not None and interp.superlative.kind == "largest"
