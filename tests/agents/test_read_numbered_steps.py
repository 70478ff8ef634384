"""A description written as numbered steps (issue 11, porto-unseen-v8 017 "1) cross ... 2) find
X. 3) the square in front of it, roughly N m2, is the target."): the step marks are list marks;
the place a step finds is the anchor the next step's "it" names."""

from __future__ import annotations

from tests.agents.reading_views import flat_anchors
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.agents.reading.numbered_steps import unnumbered

_STEPS = ("1) cross the bridge to Vila Nova. 2) find the Mosteiro de Santa Eulália. 3) the square "
          "in front of it, roughly 1,200 m2, is the target.")


def test_the_step_a_place_is_found_in_places_the_target() -> None:
    interp, _ = interpret(_STEPS)
    assert interp.target_class == "plaza" and interp.target_name is None, interp
    assert ("Mosteiro de Santa Eulália", "in_front_of") in flat_anchors(_STEPS), interp
    assert interp.attributes.get("area") is not None, interp


def test_marks_go_only_from_a_numbered_list() -> None:
    assert unnumbered("(1) go north.\n(2) find the church.") == "go north. find the church."
    assert unnumbered("Step 1: go east. Step 2: the kiosk.") == "go east. the kiosk."
    # guards: one number, or numbers out of order, are words of the text
    for text in ("There are 2. 3 houses stand by it.", "the 3rd house on the left",
                 "2) the shop by the bridge", "1) go. 3) the shop."):
        assert unnumbered(text) == text, text
