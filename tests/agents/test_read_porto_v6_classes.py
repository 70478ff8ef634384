"""Reading classes of issue 11 (blind porto-unseen-v6): a held set said by locative inversion
("Inside X are three Ys") then a pick of one of them, also by a word that with the held noun
names the member's kind ("the football one" of three pitches). Invented sentences and names."""

from __future__ import annotations

import pytest

from worlds_flow.agents.heuristic_interpret import interpret


@pytest.mark.parametrize("text", [
    "Inside the Elm Academy grounds are three pitches - go to the north one, about 900 m2.",
    "In Rowan School are two pitches, go to the smaller one.",
    "On Ash Green are three ponds. Take me to the biggest one.",
])
def test_a_held_set_said_by_locative_inversion_then_picked(text: str) -> None:
    """Before: 'In X are N Ys, go to the ... one' (the pick in the same sentence) left no
    target at all (the whole text was the target phrase, no class)."""
    interp, _ = interpret(text)
    assert interp.target_class in ("pitch", "water"), interp
    assert interp.count == 1, interp
    assert [a.relation for a in interp.anchors] == ["inside"], interp


@pytest.mark.parametrize(("text", "cls", "subtype"), [
    ("Inside the Elm Academy grounds are three pitches - go to the football one.", "pitch",
     "soccer"),
    ("Rowan School has three courts. Take me to the tennis one.", "pitch", "tennis"),
])
def test_a_pick_by_a_kind_word_names_the_member_kind(text: str, cls: str, subtype: str) -> None:
    """Before: 'the football one' was no pick (no side, size or superlative word), so 'X has
    three courts' left the school as the target, and the inversion no class at all."""
    interp, _ = interpret(text)
    assert (interp.target_class, interp.target_subtype) == (cls, subtype), interp
    assert [a.relation for a in interp.anchors] == ["inside"], interp


def test_an_inversion_with_no_pick_still_counts_the_group() -> None:
    """Guard: 'Inside X are three pitches.' with no pick seeks the three."""
    interp, _ = interpret("Inside Elm Academy are three pitches.")
    assert interp.target_class == "pitch" and interp.count == 3, interp
