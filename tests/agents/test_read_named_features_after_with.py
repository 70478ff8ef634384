"""Issue 11 (helsinki-unseen-v8 007's class, once "sculpture" became an object noun): a name
and at once the lower-case noun of a small thing after "with" ("the basin with the Hei vaan
statue in it") is one anchor, the thing of that class the name is of, as it already was after a
relation word ("beside the Havis Amanda statue"). Before, the name and the noun were two
anchors: a nameless statue held, and a name merely near. Invented sentences."""

from __future__ import annotations

import pytest

from worlds_flow.agents.heuristic_interpret import interpret


@pytest.mark.parametrize(("text", "name", "subtype"), [
    ("One of the two little pools in Quimby Gardens -- the one with the Sol ok sculpture in it.",
     "Sol ok", "sculpture"),
    ("the pond with the Merrow Maid statue in it", "Merrow Maid", "statue"),
    ("The little lawn with the Ada Voss memorial on it, by Lark Lane.", "Ada Voss", "memorial"),
])
def test_a_name_and_its_noun_after_with_is_one_anchor(text: str, name: str, subtype: str) -> None:
    interp, _p = interpret(text)
    held = [a for a in interp.anchors if a.phrase == name]
    assert len(held) == 1 and held[0].subtype == subtype, interp.anchors
    assert not any(a.phrase == subtype for a in interp.anchors), interp.anchors
