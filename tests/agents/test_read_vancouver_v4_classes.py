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
