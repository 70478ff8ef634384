"""Failure classes of issue 11 found by the blind helsinki-unseen-v2 set (002, 013), one rule per
test, on invented sentences and an invented map: the place of "the other one" is the look-alike's,
a street's pedestrianised stretch drawn as an area is part of the street, and a stop named by
points is every platform of it."""

from __future__ import annotations

from types import MappingProxyType

import pytest

from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.sws.model import WorldObject


def _o(oid: str, cls: str, geom, subtype: str | None = None, **names: str) -> WorldObject:
    return WorldObject(id=oid, cls=cls, subtype=subtype, footprint=geom,
                       names=MappingProxyType(dict(names)), tags=MappingProxyType({}))


# --- the place of "the other one" is the look-alike's ----------------------------------------
@pytest.mark.parametrize(("text", "place"), [
    ("The smaller of the two pitches, by Elm Market; the other one, in Oak Park, is ten times "
     "its size.", "Elm Market"),
    ("The smaller of the two gardens near Elm Hall, and the other garden is in Oak Park.",
     "Elm Hall"),
])
def test_the_place_of_the_other_one_is_no_anchor(text: str, place: str) -> None:
    """Before: "the other one, in Oak Park" placed the target inside Oak Park, and the big
    pitch there was committed (helsinki-unseen-v2 013): the clause places the look-alike."""
    interp, _ = interpret(text)
    assert [a.phrase for a in interp.anchors] == [place], interp


def test_the_other_one_sought_keeps_its_place() -> None:
    """"The one I mean is the other one, by the fountain": the target itself, its place stays."""
    interp, _ = interpret("There are two cafes on Elm Square; the one I mean is the other one, "
                          "by Oak Fountain.")
    assert "Oak Fountain" in [a.phrase for a in interp.anchors], interp

