"""A lookout is a viewpoint (issue 11, vancouver-unseen-v9 015): "the lookout over X" seeks the
map's tourism=viewpoint, as "the viewpoint over X" does; unread, the description had no class
and the viewpoint was no candidate. Invented sentences."""

from __future__ import annotations

import pytest

from worlds_flow.agents.heuristic_interpret import interpret


@pytest.mark.parametrize("text", [
    "The lookout overlooking Gannet Stack, just off the Harbour Walk.",
    "Find the small lookout at the end of Corrie Lane, above the quarry.",
])
def test_a_lookout_is_a_viewpoint(text: str) -> None:
    i, _p = interpret(text)
    assert (i.target_class, i.target_subtype) == ("poi", "viewpoint"), i


def test_a_lookout_named_is_an_anchor_of_that_kind() -> None:
    i, _p = interpret("The bench beside Hollin Lookout, on the cliff path")
    assert i.target_class != "poi", i
    assert ("Hollin Lookout", "poi") in [(a.phrase, a.cls) for a in i.anchors if a.named], i
