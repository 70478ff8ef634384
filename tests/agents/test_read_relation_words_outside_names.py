"""A relation phrase's later words are never the start of a name (issue 11, read31:
london-unseen-v14 008 "right up against X" read the anchor 'against X' and grounded nothing).
Invented sentences and names."""

from __future__ import annotations

import pytest

from worlds_flow.agents.heuristic_interpret import parse_instruction


@pytest.mark.parametrize("text", [
    "The small yard right up against Quillby Court East.",
    "A shed up against Quillby Court East.",
    "The lawn backing onto Quillby Court East.",
    "The lawn against Quillby Court East.",
])
def test_the_relation_stays_out_of_the_name(text: str) -> None:
    p = parse_instruction(text)
    named = [(a.phrase, a.relation) for a in p.anchors if a.named]
    assert ("Quillby Court East", "next_to") in named, named
