"""A name set off before or after the sought phrase that is the target's own, not an anchor:
a heading name of no class word before a likeness or a tribute ("Sjöhästen: the sculpture in
the small pool by X": the map names such works individually), and "the" and a name closing the
sentence after a spaced dash ("a six-storey block at the corner of A and B -- the Varnhem
House."), as a bare name after a dash already was. Before, the heading was an anchor near the
sculpture and the dashed name an anchor only. (The target's name is still sent as an anchor
too, as every name of the target is.) Invented sentences."""

from __future__ import annotations

import pytest

from worlds_flow.agents.heuristic_interpret import interpret


@pytest.mark.parametrize(("text", "name", "sub"), [
    ("Sjöhästen: the sculpture in the small pool outside the Kalla cafe.", "Sjöhästen",
     "sculpture"),
    ("Grönbäck: the bronze bust beside the library steps", "Grönbäck", "bust"),
    ("Västervik Minnet: the memorial at the end of Dunmore Street", "Västervik Minnet",
     "memorial"),
])
def test_a_heading_name_before_a_likeness_is_its_name(text: str, name: str, sub: str) -> None:
    i, _ = interpret(text)
    assert i.target_subtype == sub and i.target_name == name, i


@pytest.mark.parametrize("text", [
    "Järnvägstorget: the statue in front of it",  # said back to: the place it stands at
    "Brämhult: the bench by the small pool",  # a bench is no work the map names
    "Harlow Street: the red car outside number 12",
])
def test_other_headings_stay_where_the_target_is(text: str) -> None:
    i, _ = interpret(text)
    assert i.target_name is None, i
    assert i.anchors, i


@pytest.mark.parametrize(("text", "name"), [
    ("A six-storey block at the corner of Dunmore Street and Pell Lane -- the Varnhem House.",
     "Varnhem House"),
    ("Ground plus two storeys on the corner of Fennick Road and Tallow Court - the Orrinsgård.",
     "Orrinsgård"),
])
def test_the_and_a_name_after_a_closing_dash_name_the_target(text: str, name: str) -> None:
    i, _ = interpret(text)
    assert i.target_class == "building" and i.target_name == name, i


def test_a_dash_before_the_and_a_phrase_stays_a_phrase() -> None:
    """"-- the one by X": a phrase of its own, no name."""
    i, _ = interpret("the lawn by the library -- the one by Elm Road.")
    assert i.target_name is None, i
