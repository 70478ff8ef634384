"""A venue's noun gives the sought object the class the map tags it with, as "pub" and "cafe"
do: "the bar on R. Xavier Lemos" is an amenity=bar, "the tavern by the bridge" a pub, "the
bistro facing Praça Y" a restaurant. Before, "bar", "tavern", "bistro" and "café" were no
object nouns, so the target had no class. Capitalised inside a sentence the noun stays part of
a name, as a trade's does, and "Bar" says no class of a name ("Temple Bar" is a gateway,
"Holborn Bars" an office). Invented sentences."""

from __future__ import annotations

import pytest

from worlds_flow.agents.heuristic_interpret import interpret


@pytest.mark.parametrize(("text", "cls", "sub"), [
    ("The bar on R. Xavier Lemos", "amenity", "bar"),
    ("the little bar at the corner of Dunmore Street and Pell Lane", "amenity", "bar"),
    ("the tavern by the old bridge on Fennick Road", "amenity", "pub"),
    ("the bistro facing Praça Oliveira", "amenity", "restaurant"),
    ("Find the café next to the church on Rua Nova", "amenity", "cafe"),
])
def test_a_venue_noun_gives_the_target_its_class(text: str, cls: str, sub: str) -> None:
    i, _ = interpret(text)
    assert (i.target_class, i.target_subtype) == (cls, sub), i


@pytest.mark.parametrize(("text", "name"), [
    ("Go to Wexmoor Bar, the old gateway by Ansel Square.", "Wexmoor Bar"),
    ("the fountain north of Dallow Bars", "Dallow Bars"),
    ("the square next to the Kettering Bar & Grill", "Kettering Bar & Grill"),
])
def test_bar_ending_a_name_stays_the_name_with_no_class(text: str, name: str) -> None:
    i, _ = interpret(text)
    said = [(a.phrase, a.cls) for a in i.anchors] + [(i.target_name, None)]
    assert any(p is not None and name in p for p, _c in said), said
    assert all(c != "amenity" for p, c in said if p is not None and name in p), said
    assert i.target_subtype != "bar", i
