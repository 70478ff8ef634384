"""Heldout35 class (issue 11): a side pick said after a copula, from where the viewer stands
("seen from the lane it is the left one", "it is the right-hand one", "the left-hand one of the
two"). Read as before, "it is the left / right one" was taken for "the one meant" and
"left-hand" was no side word, so no count from that side was read. "It is the right one" alone
still says the one meant (the guard in `test_read_munich_v6_classes`). Invented sentences."""

from __future__ import annotations

import pytest

from worlds_flow.agents.heuristic_interpret import interpret

SIDE_PICKS = (
    ("Of the two bungalows facing Ashby Chapel, seen from the lane it is the left one.", "left"),
    ("Two vans wait in the lay-by on Moss Road; seen from the bridge it is the right one.",
     "right"),
    ("Two vans wait in the lay-by on Moss Road; it is the right-hand one.", "right"),
    ("The shed behind Tolley Barn; from the yard it is the left-hand one of the two.", "left"),
)


@pytest.mark.parametrize(("text", "side"), SIDE_PICKS)
def test_a_side_said_after_a_copula_is_a_count_from_that_side(text: str, side: str) -> None:
    interp, _ = interpret(text)
    assert [(o.n, o.side) for o in interp.ordinals] == [(1, side)], interp.ordinals


def test_the_right_one_with_no_viewer_is_still_the_one_meant() -> None:
    interp, _ = interpret("The blue van by Ashby Chapel. I hope it is the right one.")
    assert not interp.ordinals, interp.ordinals
