"""Reading classes of issue 11 left on the older held-out reading sets (4, 10). Invented
sentences."""

from __future__ import annotations

import pytest

from worlds_flow.agents.heuristic_interpret import interpret


@pytest.mark.parametrize("text", [
    "this is a church with a steep slate roof on Elm Road.",
    "A small chapel, slate roof, next to the school.",
])
def test_slate_before_a_roof_is_its_material(text: str) -> None:
    """Before: "slate" is a colour of the lexicon (dark gray), so a slate roof was read as a dark
    grey one; before a roof noun it is the roof's material."""
    interp, _ = interpret(text)
    assert "roof_colour" not in interp.attributes, interp.attributes


def test_a_colour_before_slate_is_still_the_roofs() -> None:
    interp, _ = interpret("a house with a black slate roof on Elm Road")
    assert interp.attributes.get("roof_colour") == "black", interp.attributes


@pytest.mark.parametrize("text", [
    "this is a cricket pitch on Midsummer Common, next to the pavilion.",
    "The tennis court on Jesus Green.",
])
def test_a_pitch_on_a_name_of_no_class_lies_inside_it(text: str) -> None:
    """Before: a pitch "on" a name the words give no class was only near it, as an area beside
    a street; pitches are marked out on the ground of a common or a park."""
    interp, _ = interpret(text)
    assert interp.anchors[0].relation == "inside", interp.anchors


@pytest.mark.parametrize(("text", "relation"), [
    ("there are allotments next to the railway, the target is the shed at the far end of them.",
     "at_end_of"),
    ("There are some garages off Elm Road. The target is the tree behind them.", "behind"),
])
def test_them_after_the_target_is_the_group_introduced(text: str, relation: str) -> None:
    """Before: only "it" was read as the object introduced before the target ("there is a
    fountain; the lawn north of it"), so "them" of a plural one left it only near."""
    interp, _ = interpret(text)
    rels = [a.relation for a in interp.anchors if a.phrase in ("allotments", "garages")]
    assert rels == [relation], interp.anchors


@pytest.mark.parametrize(("text", "colour"), [
    ("TARGET: white Transit van, parked in the Asda car park.", "white"),
    ("The silver Sprinter van next to the church on Elm Road.", "silver"),
])
def test_a_capitalised_word_between_a_colour_and_a_vehicle_is_its_make(
        text: str, colour: str) -> None:
    """Before: "Transit" was read as a place near the van, and the colour before it lost."""
    interp, _ = interpret(text)
    assert (interp.attributes.get("colour"), interp.target_class) == (colour, "vehicle")
    assert not [a for a in interp.anchors if a.phrase in ("Transit", "Sprinter")], interp.anchors


@pytest.mark.parametrize("text", [
    "On the corner of Elm Street and Oak Street there's a tall office tower. Find the smaller "
    "building right behind it.",
    "the smaller house next to the big white house on Elm Road",
])
def test_a_comparative_beside_one_of_its_kind_compares_the_two(text: str) -> None:
    """Before: "the smaller building behind it (the tower)" was read as the smallest of the
    candidates; with one other building placed and no group of them, it is smaller than that."""
    interp, _ = interpret(text)
    assert interp.superlative is None, interp.superlative


@pytest.mark.parametrize(("text", "kind"), [
    ("There are two ponds in the park. Go to the bigger one.", "largest"),
    ("The larger park next to the school.", "largest"),
    ("There are two houses on Elm Road; the smaller house is next to the church.", "smallest"),
])
def test_a_comparative_among_candidates_still_picks(text: str, kind: str) -> None:
    interp, _ = interpret(text)
    assert interp.superlative is not None and interp.superlative.kind == kind, interp
