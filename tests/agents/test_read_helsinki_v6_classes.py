"""Reading classes of issue 11 (blind helsinki-unseen-v6): a named place that holds objects
one of which a later request picks ("X has lots of Ys. Take me to the one closest to Z"), a
request for an object said before "itself, not the Y", and a terse label "PLACE - the THING on
it". Invented sentences and names."""

from __future__ import annotations

import pytest

from worlds_flow.agents.heuristic_interpret import interpret


@pytest.mark.parametrize("text", [
    "Elm Park has three ponds in it. Take me to the one closest to Ash Hall.",
    "Elm Park has three ponds in it. Bring me to the one nearest to Ash Hall.",
])
def test_a_pick_by_take_me_to_the_one_reads_its_relation(text: str) -> None:
    """Before: "Take me to the one closest to Ash Hall" in a sentence of its own was no clause
    about the target (only "go to" / "take the one" were), so its superlative and Ash Hall were
    dropped."""
    interp, _ = interpret(text)
    assert (interp.target_class, interp.target_subtype) == ("water", "pond"), interp
    assert interp.superlative is not None and interp.superlative.kind == "closest_to", interp
    anchors = [(a.phrase, a.relation) for a in interp.anchors]
    assert ("Elm Park", "inside") in anchors, anchors
    assert interp.superlative.anchor is not None
    assert interp.anchors[interp.superlative.anchor].phrase == "Ash Hall", interp


@pytest.mark.parametrize(("text", "kind"), [
    ("Elm Park has three ponds. Take me to the biggest one.", "largest"),
    ("Elm Park has two ponds. Bring me to the smaller one.", "smallest"),
])
def test_a_pick_by_take_me_to_the_extreme_is_a_superlative(text: str, kind: str) -> None:
    """Before: "Take me to the biggest one" picked nothing (no superlative read)."""
    interp, _ = interpret(text)
    assert interp.target_class == "water", interp
    assert interp.superlative is not None and interp.superlative.kind == kind, interp


@pytest.mark.parametrize("text", [
    "Elm Park has lots of ponds. Go to the biggest one.",
    "Elm Park has a lot of ponds. Go to the biggest one.",
    "Elm Park has plenty of ponds. Find the biggest of them.",
    "Elm Park has a couple of ponds. Go to the smaller one.",
])
def test_a_quantity_before_the_objects_a_place_holds(text: str) -> None:
    """Before: "X has lots of Ys" (a quantity of more than two words before the noun) left the
    park X as the target; the Ys it holds are sought, inside it."""
    interp, _ = interpret(text)
    assert (interp.target_class, interp.target_subtype) == ("water", "pond"), interp
    assert [(a.phrase, a.relation) for a in interp.anchors] == [("Elm Park", "inside")], interp
    assert interp.superlative is not None and interp.count == 1, interp


def test_a_named_place_set_off_by_an_apposition_still_holds_its_objects() -> None:
    """Before: "Rowan Green, the old market park, has three benches in it. ..." read the
    apposition (the park) as the target; the benches it has are sought, inside Rowan Green,
    and the pick's relation (closest to the chapel, Ash Chapel) is read."""
    interp, _ = interpret("Rowan Green, the old market park, has three statues in it. Take me "
                          "to the one closest to the chapel, Ash Chapel.")
    assert (interp.target_class, interp.target_subtype) == ("poi", "statue"), interp
    anchors = [(a.phrase, a.relation) for a in interp.anchors]
    assert ("Rowan Green", "inside") in anchors, anchors
    assert interp.anchors[[a for a, _ in anchors].index("Rowan Green")].cls == "park", interp
    assert interp.superlative is not None and interp.superlative.kind == "closest_to", interp
    assert interp.superlative.anchor is not None
    assert interp.anchors[interp.superlative.anchor].phrase == "Ash Chapel", interp


def test_a_place_named_with_an_apposition_of_its_own_class_is_still_the_target() -> None:
    """Guard: "Rowan Green, the old market park, has a fountain" says what the park has; with
    no pick of the objects it holds, the park stays the target."""
    interp, _ = interpret("Rowan Green, the old market park, has a fountain in the middle.")
    assert interp.target_class == "park", interp


@pytest.mark.parametrize("text", [
    "Lady Rowan stands in a small round pond at the end of Elm Walk. Go to the pond itself, "
    "not the statue.",
    "The bronze statue stands in a small round pond at the end of Elm Walk. Fly to the pond "
    "itself, not the statue.",
    "A bronze statue stands in a small round pond at the end of Elm Walk. Take me to the pond, "
    "not the statue.",
])
def test_the_thing_itself_not_the_other_is_sought(text: str) -> None:
    """Before: "Go to the pond itself, not the statue" after a sentence that placed the statue
    in the pond left the statue (or its name) the target; the pond said before is sought, with
    its words, and the ruled-out statue is no target; the statue that stands in it is its
    anchor (the pond contains it)."""
    interp, _ = interpret(text)
    assert (interp.target_class, interp.target_subtype) == ("water", "pond"), interp
    assert "round" in interp.target or interp.attributes.get("shape") == "round", interp
    anchors = [(a.phrase, a.relation) for a in interp.anchors]
    assert ("Elm Walk", "at_end_of") in anchors, anchors
    assert [a for a in anchors if a[1] == "contains"] in ([("Lady Rowan", "contains")], [
        ("bronze statue", "contains")], [("A bronze statue", "contains")]), anchors


def test_a_request_for_the_thing_itself_guard() -> None:
    """Guard: with no earlier mention to point back to, "the pond itself" is the pond sought."""
    interp, _ = interpret("Go to the pond itself, not the statue beside it.")
    assert interp.target_class == "water", interp


@pytest.mark.parametrize(("text", "cls", "place"), [
    ("Rowan Square - the Ash monument on it.", ("poi", "monument"), "Rowan Square"),
    ("Elm Gardens: the old oak tree in the middle of it.", ("tree", None), "Elm Gardens"),
    ("Birch Park, the pond in it.", ("water", "pond"), "Birch Park"),
])
def test_a_terse_label_place_then_the_thing_on_it(text: str, cls: tuple[str, str | None],
                                                  place: str) -> None:
    """Before: "Rowan Square - the Ash monument on it." read the square as the target and the
    monument as a place near it (a dash is no token, so no apposition was seen); the thing
    "on it" is sought, inside the place it stands on, and a name leading its noun is its own
    (not what "it" names)."""
    interp, _ = interpret(text)
    assert (interp.target_class, interp.target_subtype) == cls, interp
    assert (place, "inside") in [(a.phrase, a.relation) for a in interp.anchors], interp
    assert interp.target_name in (None, "Ash"), interp


def test_a_place_described_with_a_thing_on_it_stays_the_target() -> None:
    """Guard: "Rowan Square - a paved square with a fountain in the middle of it" describes
    the square (the fountain is what it has)."""
    interp, _ = interpret("Rowan Square - a paved square with a fountain in the middle of it.")
    assert interp.target_class == "plaza", interp
