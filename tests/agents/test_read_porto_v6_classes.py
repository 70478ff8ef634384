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


@pytest.mark.parametrize(("text", "kind"), [
    ("Elm Court has four car parks. Biggest one, about 500 m2.", "largest"),
    ("Rowan Park has three ponds in it. Smallest of them.", "smallest"),
    ("Elm Court has two lawns. The bigger one, maybe 300 m2.", "largest"),
])
def test_a_verbless_fragment_picks_from_the_held_set(text: str, kind: str) -> None:
    """Before: a pick said as a verbless fragment ('Biggest one, ...', 'Smallest of them.')
    with no 'the' before its pick word was no pick, so the named place was the target."""
    interp, _ = interpret(text)
    assert interp.target_class in ("parking", "water", "grass"), interp
    assert interp.target_name is None, interp
    assert interp.superlative is not None and interp.superlative.kind == kind, interp


def test_a_fragment_picks_by_side_too() -> None:
    """'The north one.' as a sentence of its own picks one of the held set by its side."""
    interp, _ = interpret("Rowan Park has three ponds. The north one.")
    assert interp.target_class == "water" and interp.target_name is None, interp


def test_held_objects_placed_against_it_take_that_relation() -> None:
    """Before: 'X has four private car parks backing onto it' left the named building as the
    target; the car parks are sought, next to it (not inside a building), and private."""
    interp, _ = interpret("The Ashby Court House has four private car parks backing onto it. "
                          "Biggest one, maybe 600 m2.")
    assert interp.target_class == "parking", interp
    assert interp.attributes.get("access") == "private", interp
    assert [(a.phrase, a.relation) for a in interp.anchors] == [
        ("Ashby Court House", "next_to")], interp
    assert interp.superlative is not None and interp.superlative.kind == "largest", interp
