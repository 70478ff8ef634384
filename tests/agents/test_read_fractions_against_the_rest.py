"""A fraction against the rest of the group ("not even a third the size of the other") picks
the group's other extreme, as "half the size of the others" does (issue 11, monaco-unseen-v6
012 "The smaller of the two, not even a third the size of the other.": the ratio and the
comparative agree). Before, "a third" was no ratio and said no superlative. Invented sentences."""

from __future__ import annotations

import pytest

from worlds_flow.agents.heuristic_interpret import parse_instruction


@pytest.mark.parametrize(("text", "kind"), [
    ("Three ponds lie in Elm Park. Go to the one about a third the size of the others.",
     "smallest"),
    ("Two lawns lie in Elm Park; fly to the one not even a quarter the size of the other.",
     "smallest"),
    ("Of the four sheds by the lake, the one a fifth as tall as the rest", "lowest"),
])
def test_a_fraction_against_the_rest_is_the_other_extreme(text: str, kind: str) -> None:
    p = parse_instruction(text)
    assert p.superlative is not None and p.superlative[0] == kind, p.superlative


def test_a_fraction_against_a_named_object_is_no_extreme_of_the_group() -> None:
    assert parse_instruction("The lawn a third the size of Birch Square").superlative is None
