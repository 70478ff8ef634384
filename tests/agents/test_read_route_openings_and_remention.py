"""Reading classes of issue 11 left by the blind vancouver-unseen-v4 set: a demonstrative that
re-mentions the target in a closing request, route-directive openings ("Head to the corner of A
and B. The little park on that corner is X"), a copula that names the target. Invented sentences."""

from __future__ import annotations

import pytest

from worlds_flow.agents.heuristic_interpret import interpret


@pytest.mark.parametrize(("text", "cls", "anchor"), [
    ("Behind Pine Hall there's a baseball field, the diamond by the fence, please find that "
     "field.", "pitch", ("behind", "Pine Hall")),
    ("Next to Cedar Library there is a community garden, it's the plots by the path; locate "
     "this garden.", "landuse", ("next_to", "Cedar Library")),
])
def test_a_demonstrative_repeating_the_targets_noun_is_the_target(
        text: str, cls: str, anchor: tuple[str, str]) -> None:
    """Before: "find that field" was read as a new target (a bare field is grass, another class
    than the baseball field) and the field introduced first became an anchor near it."""
    interp, _ = interpret(text)
    assert interp.target_class == cls, interp
    assert anchor in [(a.relation, a.phrase) for a in interp.anchors], interp
