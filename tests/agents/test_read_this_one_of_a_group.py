"""Heldout35 class (issue 11): a plural group said first, then a clause opened by "This one" /
"That one" ("there are two sheds. This one has the flat gray roof; the other one's roof is
green"): one of them is sought, and what the clause says is its own. Read before, only "the
... one" picked, so both were sought. Invented sentences."""

from __future__ import annotations

import pytest

from worlds_flow.agents.heuristic_interpret import interpret


@pytest.mark.parametrize("text", (
    "Behind Ashby Hut on Mill Lane there are two sheds. This one has the flat gray roof; the "
    "other one's roof is green.",
    "Two garages stand behind Tarn Cottage. That one has a red door and a flat roof.",
))
def test_this_one_after_a_group_picks_one_member(text: str) -> None:
    interp, _ = interpret(text)
    assert interp.count == 1, interp


def test_a_group_said_again_as_they_stays_a_group() -> None:
    interp, _ = interpret("Behind Ashby Hut on Mill Lane there are two sheds. They have flat "
                          "roofs.")
    assert interp.count == 2, interp
