"""A capitalised name that holds a German preposition and its place ("Haus am See", "Hotel an
der Brücke", "Gasthof zum Löwen", "Cafe im Hof"): one name, whose class is its head, the word
before the preposition (a Haus is a building, a Hotel a hotel), not the place after it (issue
11). Before, a class word after the preposition gave the name its class ("Haus am Wald" read as
a wood), and "an der" / "im" cut the name in two. Invented sentences."""

from __future__ import annotations

import pytest

from worlds_flow.agents.heuristic_interpret import parse_instruction


@pytest.mark.parametrize(("text", "name", "cls"), [
    ("The red car parked in front of Haus am Garten", "Haus am Garten", "building"),
    ("The tree beside Hotel an der Brücke", "Hotel an der Brücke", "building"),
    ("The bench outside Cafe am Platz", "Cafe am Platz", "amenity"),
    ("The van next to Gasthof im Tal", "Gasthof im Tal", "building"),
    ("The blue car behind Haus auf dem Hügel", "Haus auf dem Hügel", "building"),
])
def test_the_name_is_whole_and_its_head_gives_the_class(text: str, name: str, cls: str) -> None:
    p = parse_instruction(text)
    assert [a.phrase for a in p.anchors] == [name], [a.phrase for a in p.anchors]
    assert p.anchors[0].head_class == cls, p.anchors[0]


def test_an_english_an_after_a_name_is_no_link() -> None:
    """"..., an old oak": the article of another noun, not a preposition of the name."""
    p = parse_instruction("Next to Hartley Farm an old oak stands alone")
    assert "Hartley Farm" in [a.phrase for a in p.anchors], [a.phrase for a in p.anchors]
