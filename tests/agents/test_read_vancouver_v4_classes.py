"""Reading and grounding classes of issue 11 (blind vancouver-unseen-v4): class words the map
tags otherwise than the plain noun says (a marina is leisure=marina, a landuse area; a community
garden of plots is landuse=allotments). Invented sentences."""

from __future__ import annotations

import pytest

from worlds_flow.agents.heuristic_interpret import interpret


@pytest.mark.parametrize(("text", "cls", "sub"), [
    ("The small marina east of Birch Pier.", "landuse", "marina"),
    ("Go to the marina next to Alder Park.", "landuse", "marina"),
    ("The community garden beside Oak Street, about 900 m².", "landuse", "allotments"),
    ("A community garden called Fernwood Plots, inside Hill Park.", "landuse", "allotments"),
    ("The larger of the two community gardens near Maple School.", "landuse", "allotments"),
])
def test_the_class_word_reads_as_the_map_tags_it(text: str, cls: str, sub: str) -> None:
    """Before: a marina read as water/marina (the map's leisure=marina is a landuse area, so no
    marina was ever a candidate) and a community garden as a park (it is landuse=allotments)."""
    interp, _ = interpret(text)
    assert (interp.target_class, interp.target_subtype) == (cls, sub), interp


@pytest.mark.parametrize(("text", "kind"), [
    ("Elm School has three pitches on its grounds. The one I mean is the biggest of the three.",
     "largest"),
    ("Alder Park has two ponds. Find the smaller of the two.", "smallest"),
])
def test_a_pick_of_the_count_said_before_seeks_one_of_the_named_places_objects(
        text: str, kind: str) -> None:
    """Before: "X has three pitches ... the biggest of the three" read the named place X as the
    target (only "of them / these / those" made its objects the group picked from)."""
    interp, _ = interpret(text)
    assert interp.target_class in ("pitch", "water"), interp
    assert interp.superlative is not None and interp.superlative.kind == kind, interp
    assert [(a.relation, a.named) for a in interp.anchors][:1] == [("inside", True)], interp
