"""A street corner said by its two bare street names ("two lots at Alder & Birch", "the park at
Alder and Birch, ..."): North-American writers name a corner by the streets that meet there,
without their class words and without "the corner of". Read as that phrase, so the pair is one
corner anchor (A, with B its second) and grounding seeks the two streets that meet
(`anchors.named_ties` keeps the roads of a corner's names: "Birch" the street, not a building
called Birch Square). Only two single capitalised words right after "at", with no article, no
road head (a full street name, "at Elm St and Oak Ave", is read as written) and no further
capitalised word after the second (a name of its own, "at Marks & Spencer Oxford Street")."""

from __future__ import annotations

import re

from worlds_flow.agents.reading.name_heads import ROAD_HEADS

# Words that open a phrase of their own, no street's name
_NO_STREET = frozenset({"the", "a", "an", "this", "that", "these", "those", "it", "its", "i",
                        "we", "you", "my", "our", "their", "his", "her"})
_WORD = r"[A-Z][a-z'\u00E0-\u00FF]+"
_BARE_CORNER = re.compile(
    rf"(?<![\w-])(?P<at>[Aa]t)\s+(?P<a>{_WORD})\s+(?:&|and)\s+(?P<b>{_WORD})"
    r"(?=\s*(?:$|[,.;:!?)\u2013\u2014-]|\s[a-z]))")


def bare_corners_said(text: str) -> str:
    """The text with each corner said by two bare street names written "at the corner of A
    and B" (see the module)."""
    return _BARE_CORNER.sub(_as_corner, text)


def _as_corner(m: re.Match[str]) -> str:
    a, b = m.group("a"), m.group("b")
    if {a.lower(), b.lower()} & (_NO_STREET | ROAD_HEADS):
        return m.group(0)
    return f"{m.group('at')} the corner of {a} and {b}"
