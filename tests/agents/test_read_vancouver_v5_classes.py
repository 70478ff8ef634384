"""Reading classes of issue 11 (blind vancouver-unseen-v5): a size stated against another named
place, a pick by comparison or by compass side out of a group stated before, a request for the
other kind of a listed pair, and a name inside a clause of the way. Invented sentences."""

from __future__ import annotations

import pytest

from worlds_flow.agents.heuristic_interpret import interpret


@pytest.mark.parametrize("text", [
    "Birch Park, a small park of about 4,000 m², so half the size of Alder Park.",
    "Find Birch Park, roughly the same size as Alder Park.",
    "Birch Park is a park about twice the size of Alder Park.",
])
def test_a_place_a_size_is_stated_against_is_no_anchor(text: str) -> None:
    """Before: "half the size of Alder Park" read Alder Park as a place the target is near, and
    a target far from it failed that fact."""
    interp, _ = interpret(text)
    assert interp.target_name == "Birch Park", interp
    assert "Alder Park" not in [a.phrase for a in interp.anchors], interp


def test_an_area_of_a_ground_is_still_the_target() -> None:
    """"This grassed area of ground" is the target's own phrase, no size set against another."""
    interp, _ = interpret("This grassed area of ground is attached to Elm House on Oak Lane.")
    assert interp.target_class == "grass", interp


@pytest.mark.parametrize(("text", "kind"), [
    ("There are two lawns beside Elm Library. The bigger of the two is the one I mean.",
     "largest"),
    ("Two car parks stand by Oak School; the smaller of them is the target.", "smallest"),
])
def test_the_comparative_of_the_group_opens_a_pick(text: str, kind: str) -> None:
    """Before: a sentence opening "The bigger of the two" was not read as about the target, so
    its comparative was no superlative over the group."""
    interp, _ = interpret(text)
    assert interp.superlative is not None and interp.superlative.kind == kind, interp


@pytest.mark.parametrize(("text", "side"), [
    ("Alder Park has two soccer pitches of the same size, side by side. Take the western one.",
     "west"),
    ("Alder Park has two ponds, about 300 m² each. Pick the northern one.", "north"),
    ("There are three lawns by Elm Library; the easternmost is the one.", "east"),
])
def test_a_compass_pick_out_of_a_group_counts_from_that_side(text: str, side: str) -> None:
    """Before: "X has two pitches of the same size ... Take the western one" read the park X as
    the target (only "the one" / "of them" picked from its objects), and "the western one" was
    no pick at all."""
    interp, _ = interpret(text)
    assert interp.target_class in ("pitch", "water", "grass"), interp
    assert [(o.n, o.side) for o in interp.ordinals] == [(1, side)], interp


def test_a_request_for_the_other_listed_kind_seeks_it() -> None:
    """Before: "There are a soccer pitch and tennis courts ...; I want the tennis courts, ..."
    sought the soccer pitch (said first), and the tennis courts' places were read of it."""
    interp, _ = interpret("There are a soccer pitch and tennis courts side by side here; I want "
                          "the tennis courts, the ones just south of the soccer pitch.")
    assert (interp.target_class, interp.target_subtype) == ("pitch", "tennis"), interp
    assert ("soccer pitch", "south_of") in [(a.phrase, a.relation) for a in interp.anchors], interp


@pytest.mark.parametrize("text", [
    "Coming down Elm Street, stop where Oak Avenue comes in: the small church near both streets.",
    "Walk along Elm Street until Oak Avenue crosses: the small church on the corner.",
])
def test_a_name_in_a_clause_of_the_way_is_not_the_targets(text: str) -> None:
    """Before: "stop where Oak Avenue comes in: the small church" read the avenue's name as the
    church's own (a name, then a colon and its description)."""
    interp, _ = interpret(text)
    assert interp.target_class == "place_of_worship", interp
    assert interp.target_name is None, interp
    assert "Oak Avenue" in [a.phrase for a in interp.anchors], interp


@pytest.mark.parametrize("text", [
    "From Elm Street, go past the school toward the multi-storey car park; it is the parking "
    "structure just north of Alder Garden.",
    "Walk toward the parking garage. It is the parking structure north of Alder Garden.",
])
def test_what_it_names_before_the_stated_target_is_the_target_itself(text: str) -> None:
    """Before: "... toward the multi-storey car park; it is the parking structure ..." kept the
    car park "it" names as an anchor near the target (the target itself, restated), so a
    Reasoner checked the target against the nearest other multi-storey car park."""
    interp, _ = interpret(text)
    assert interp.target_class == "parking", interp
    assert [a.phrase for a in interp.anchors if a.cls == "parking"] == [], interp
    assert "Alder Garden" in [a.phrase for a in interp.anchors], interp


def test_both_streets_are_the_two_named_streets() -> None:
    """Before: "near both streets" was a third, generic road anchor (grounded to the segments of
    one street nearest the first named one, kilometres off), and the street one came down stayed
    'along' (15 m), so the church 25 m from it failed two facts."""
    interp, _ = interpret("Coming down Elm Street, stop where Oak Avenue comes in: the small "
                          "church near both streets, about 250 m².")
    assert [(a.phrase, a.relation) for a in interp.anchors] == [
        ("Elm Street", "near"), ("Oak Avenue", "near")], interp
