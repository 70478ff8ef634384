"""Reading and grounding classes of issue 11 (blind helsinki-unseen-v9): a likeness said by its
kind and whom it shows ("Bust of X", the map naming it "X"), kinds of public art outside the
vocabulary (bust, artwork); a distance said as a walking time ("a minute's walk from
X"); a bracket describing an anchor ("X (the one with nine storeys)"), not the target; a
look-alike said to be bigger ("there is a bigger one beside it"), so the target is the smaller.
Invented sentences on an invented map."""

from __future__ import annotations

import pytest
from shapely.geometry import Point, box

from tests.agents.grounding_views import leads_of
from tests.agents.invented_maps import building, tagged, world
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.sws.classify import classify_area, classify_point
from worlds_flow.sws.state import StructuredWorldState


@pytest.fixture(scope="module")
def town() -> StructuredWorldState:
    """The library 'Town Library' with, within 30 m of it, a bust 'Mary Hale' (historic=memorial,
    memorial=bust, 12 m off), a sculpture 'Dancer' and a plaque 'Old Mill' on its walls; the
    tennis courts 'Elm Courts' with two ponds beside them, 104 m² and 127 m², 3 m apart."""
    objs = [
        building("w:library", box(0, 0, 60, 40), tags={"amenity": "library"},
                 name="Town Library"),
        tagged("n:bust", Point(30, 52), classify_point, historic="memorial", memorial="bust",
               name="Mary Hale"),
        tagged("n:dancer", Point(61, 20), classify_point, tourism="artwork",
               artwork_type="sculpture", name="Dancer"),
        tagged("n:plaque", Point(0, 20), classify_point, historic="memorial", memorial="plaque",
               name="Old Mill"),
        tagged("w:courts", box(300, 0, 340, 40), classify_area, leisure="pitch", sport="tennis",
               name="Elm Courts"),
        tagged("w:pond-104", box(300, 50, 313, 58), classify_area, natural="water",
               water="pond"),
        tagged("w:pond-127", box(316, 50, 329.7, 59.3), classify_area, natural="water",
               water="pond"),
    ]
    return world(objs, "helsinki-v9-classes", origin=(60.17, 24.94))


@pytest.mark.parametrize("text", [
    "Bust of Mary Hale, right by the Town Library",
    "the bust of Mary Hale right by the Town Library",
])
def test_a_likeness_of_whom_it_shows_is_the_object_named_so(town, text: str) -> None:
    """Before: "bust" was no class word, and "Bust of Mary Hale" opening the sentence was read as
    a name no object bears, so the bust's own name "Mary Hale" never ranked it; the sculpture
    and the plaque nearer the library tied with it (helsinki v9 003)."""
    interp, _ = interpret(text)
    assert (interp.target_class, interp.target_subtype) == ("poi", "bust")
    assert leads_of(text, town) == ["n:bust"] * 3


@pytest.mark.parametrize(("text", "subtype"), [
    ("a bust in the park", "bust"),
    ("there's a fountain artwork called Lumo, in the Elm passage", "artwork"),
])
def test_kinds_of_public_art_are_class_words(text: str, subtype: str) -> None:
    """Before: "bust" and "artwork" were outside the vocabulary (no class; "a fountain artwork
    called Lumo" read as a fountain, its name lost: helsinki v9 006)."""
    interp, _ = interpret(text)
    assert (interp.target_class, interp.target_subtype) == ("poi", subtype)
    if "called" in text:
        assert interp.target_name == "Lumo"


@pytest.mark.parametrize("text", [
    "a minute's walk from Hotel Alpha there's a statue",
    "two minutes' walk from Hotel Alpha there's a statue",
    "a statue, a 2-minute walk from Hotel Alpha",
    "a statue five minutes walk from Hotel Alpha",
])
def test_a_walking_time_from_a_place_is_near_it(text: str) -> None:
    """Before: "minute's walk" was read as a named way (a walk), the target or an anchor, and
    the statue was lost (helsinki v9 006)."""
    interp, _ = interpret(text)
    assert (interp.target_class, interp.target_subtype) == ("poi", "statue")
    assert [(a.phrase, a.relation) for a in interp.anchors] == [("Hotel Alpha", "near")]


@pytest.mark.parametrize("text", [
    "Near Hotel Alpha (the one with nine storeys) there's a statue",
    "a statue beside Hotel Alpha (which has nine storeys)",
])
def test_a_bracket_after_an_anchor_describes_the_anchor(text: str) -> None:
    """Before: the storeys of the hotel in the bracket were read as the statue's (helsinki v9
    006: a storey count ranked the target's look-alikes)."""
    interp, _ = interpret(text)
    assert "levels" not in interp.attributes, interp.attributes


def test_a_bracket_after_the_target_still_describes_it() -> None:
    interp, _ = interpret("Find Hotel Alpha (the one with nine storeys)")
    assert interp.attributes.get("levels") == "9"


@pytest.mark.parametrize(("text", "kind"), [
    ("a pond by Elm Courts, about 100 m2 (there is a bigger one right beside it)", "smallest"),
    ("a pond by Elm Courts; there's a larger one next to it", "smallest"),
    ("a pond by Elm Courts, and there is a smaller one beside it", "largest"),
])
def test_a_lookalike_said_bigger_makes_the_target_the_smaller(text: str, kind: str) -> None:
    """Before: "a bigger one" said of the look-alike was read as the target's superlative, the
    largest of the matching ponds (helsinki v9 009)."""
    interp, _ = interpret(text)
    assert interp.superlative is not None and interp.superlative.kind == kind


def test_the_smaller_of_two_ponds_is_found(town) -> None:
    text = "a pond by Elm Courts, about 100 m2 (there is a bigger one right beside it)"
    assert leads_of(text, town) == ["w:pond-104"] * 3
