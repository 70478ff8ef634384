"""Car-paint colour words the palette lacks and the two-tone word (issue 11, held-out set 31):
"gunmetal" and "pewter" are greys, "champagne" the pale gold read as beige, a colour word before
"colored" / "coloured" is the colour, and "Two-tone" opening a sentence is a modifier, no name.
Invented sentences, one failure class per test."""

from __future__ import annotations

import pytest

from worlds_flow.agents.heuristic_interpret import interpret


@pytest.mark.parametrize(("text", "colour"), [
    ("Gunmetal hatchback by the gate of Ormsby Timber Yard", "dark gray"),
    ("a pewter saloon by the gate of Ormsby Timber Yard", "gray"),
    ("Champagne colored hatchback by the gate of Ormsby Timber Yard", "beige"),
    ("a champagne-coloured saloon by the gate of Ormsby Timber Yard", "beige"),
    ("Pearl hatchback by the gate of Ormsby Timber Yard", "white"),
    ("a mustard coloured saloon by the gate of Ormsby Timber Yard", "yellow"),
])
def test_a_paint_colour_word_is_its_palette_colour(text: str, colour: str) -> None:
    i, _p = interpret(text)
    assert i.target_class == "vehicle" and i.attributes.get("colour") == colour, i
    assert [a.phrase for a in i.anchors] == ["Ormsby Timber Yard"], i


@pytest.mark.parametrize("text", [
    "Two-tone van, pewter on the bottom and white on top, by the gate of Ormsby Timber Yard",
    "Two-toned estate car by the gate of Ormsby Timber Yard",
])
def test_two_tone_is_no_name(text: str) -> None:
    i, _p = interpret(text)
    assert i.target_class == "vehicle", i
    assert [a.phrase for a in i.anchors] == ["Ormsby Timber Yard"], i
