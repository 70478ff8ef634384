"""A building's roof said for the building: "the flat roof of the garage beside X", "the red
roof of the barn". Seen from above a building is its roof, so the sought object is the
building and what is said of the roof is its roof's ("the flat roofed garage"); read as
written, the roof's words were a part's modifiers and were lost. Apart from `tokens` because it
rewrites a phrase, not a spelling."""

from __future__ import annotations

import re

from worlds_flow.agents.reading import vocab as V
from worlds_flow.agents.reading.attributes import DEGREE, FINISHES
from worlds_flow.agents.reading.words import colour_of

# "the (up to three words) roof of the|a|an ...": the words are checked to be a roof's own
# (before a name, "the green roof of St Mary's", the name is the sought object's: left)
_ROOF_OF = re.compile(r"\b(?P<det>the|a|an)\s+(?P<mods>(?:[a-z]+\s+){1,3}?)(?:roof|rooftop)"
                      r"\s+of\s+(?:the|a|an)\s+", re.I)
_SHADES = {"dark", "light", "pale", "bright", "deep"}


def _roof_word(word: str) -> bool:
    """A word said of a roof: its colour (and shade), shape or finish."""
    return colour_of(word) is not None or word in V.ROOF_SHAPE_WORDS or word in FINISHES or \
        word in _SHADES or word in DEGREE


def roofs_as_wholes(text: str) -> str:
    """"the flat roof of the garage" -> "the flat roofed garage": the building with its roof's
    colour, shape or finish; a roof with nothing said of it, or with words of no roof ("the
    far roof of ..."), is left as written."""
    def whole(m: re.Match[str]) -> str:
        mods = m.group("mods").split()
        if not all(_roof_word(w.lower()) for w in mods) or all(w.lower() in DEGREE for w in mods):
            return m.group(0)
        return f"{m.group('det')} {' '.join(mods)} roofed "
    return _ROOF_OF.sub(whole, text)
