"""Reading classes of issue 11 (blind porto-unseen-v2). Invented sentences."""

from __future__ import annotations

import pytest

from worlds_flow.agents.heuristic_interpret import interpret


@pytest.mark.parametrize(("text", "want"), [
    ("There's this little garden called Elm Gardens, I'd say around 900 square metres, and "
     "I'd like you to find it.", {"Elm Gardens"}),
    ("You'll see a small park, I'd guess 900 m2, next to the Birch Library.", {"Birch Library"}),
    ("We've been told it's the fountain in Oak Square; you'd spot it from above.", {"Oak Square"}),
])
def test_a_speakers_contraction_is_no_place(text: str, want: set[str]) -> None:
    """Before: a capitalised "I'd" / "You'll" / "We've" opened a name, so "I'd say" and "I'd"
    were named anchors near which the target was checked (and failed, a kilometre off)."""
    interp, _ = interpret(text)
    assert {a.phrase for a in interp.anchors if a.named} == want, interp.anchors


@pytest.mark.parametrize("text", [
    "Starting from the Elm Chapel, head for the car park called Birch Yard (there are 3 of them "
    "in the area).",
    "Head for the car park next to Oak Hall; there are three of them.",
    "Go to the end of Ash Street, there you will see a van.",
])
def test_there_are_n_of_them_introduces_no_object(text: str) -> None:
    """Before: after a route verb, a "there are" clause was taken to introduce the sought object,
    so "(there are 3 of them)" left nothing sought (no class). A "there" clause that introduces
    an object still opens the target ("there you will see a van")."""
    interp, _ = interpret(text)
    assert interp.target_class in ("parking", "vehicle"), interp


@pytest.mark.parametrize(("text", "kind"), [
    ("Starting from the Elm Chapel, head for the nearest of the car parks called Birch Yard.",
     "closest_to"),
    ("From Oak Hall, take the farthest of the three cafes.", "farthest_from"),
])
def test_the_nearest_of_the_group_is_a_superlative(text: str, kind: str) -> None:
    """Before: "nearest"/"farthest" followed by "of the ..." was no superlative (only "the
    larger of the two" was), so the group's members were not ranked from the place said."""
    interp, _ = interpret(text)
    assert interp.superlative is not None and interp.superlative.kind == kind, interp


@pytest.mark.parametrize(("text", "want"), [
    ("Tree on the Bastião Alto nearest the Santa Halde.", "inside"),
    ("The statue on the Belvedere Alto.", "inside"),
    ("The car park of about 5000 m2 right on the Cais Halde.", "near"),
    ("The building on the Belvedere Alto.", "near"),
])
def test_on_a_name_of_no_class(text: str, want: str) -> None:
    """Before: "on" a name the words give no class was near for any target, so a tree "on the
    X" was ranked among trees off the terrace too; a car park or a building "on" such a place
    lies beside it and stays near."""
    interp, _ = interpret(text)
    assert interp.anchors[0].relation == want, interp.anchors


@pytest.mark.parametrize(("text", "cls", "want"), [
    ("Walking along Elm Street you come to the Oak Church; the church built against its west "
     "side, also on Elm Street, is the one to go to.", "place_of_worship",
     {("Elm Street", "along"), ("Oak Church", "west_of")}),
    ("Walking along Elm Street you come to Oak Hall; the chapel west of it is the one.",
     "place_of_worship", {("Elm Street", "along"), ("Oak Hall", "west_of")}),
])
def test_a_walk_ends_at_its_semicolon(text: str, cls: str, want: set[tuple[str, str]]) -> None:
    """Before: a walk opener ("Walking along X you come to Y") ended only at a comma, so the
    sought church after the semicolon was skipped with it and nothing was sought."""
    interp, _ = interpret(text)
    assert interp.target_class == cls, interp
    assert {(a.phrase, a.relation) for a in interp.anchors} == want, interp.anchors


@pytest.mark.parametrize(("text", "kind"), [
    ("The car park of about 5000 m2 right on the Elm Quay, a bit smaller than the ferry car park "
     "that it touches.", "smallest"),
    ("A garden of about 2000 m2 by Oak Hall, much bigger than the little rose garden beside it.",
     "largest"),
    ("The car park next to Oak Hall, a bit smaller than the church beside it.", None),
])
def test_compared_with_a_look_alike_of_its_class(text: str, kind: str | None) -> None:
    """Before: "smaller than the X car park" said nothing of the target, so the two car parks
    that both meet every stated fact tied. Set against a thing of another class (a church), the
    comparison picks nothing out of the target's look-alikes."""
    interp, _ = interpret(text)
    got = interp.superlative.kind if interp.superlative is not None else None
    assert got == kind, interp


def test_there_is_an_object_the_vocabulary_lacks_still_opens_the_target() -> None:
    """Guard for the count rule: "there is an unnamed paved open area there" after a route verb
    introduces the sought object, whatever its noun; only a count ("there are 3 of them") does
    not. (ebdba51 took any "there is" with no known noun after it as a count: the street the way
    reached became the target.)"""
    interp, _ = interpret("Go along Elm Lane to where Oak Close joins it; there is an unnamed "
                          "paved open area there of about 900 m2, right against Ash Hall.")
    assert interp.target_class != "road" and interp.target_name is None, interp
