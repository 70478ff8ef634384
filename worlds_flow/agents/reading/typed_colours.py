"""How a colour is typed, made the words the attribute reader knows: a colour joined to a colour
or a material ("navy-blue", "red-brick") is two words, and a shade said "off" a colour in two
words ("off white") is the one word "off-white", not "off" a place."""

from __future__ import annotations

import re

from worlds_flow.agents.reading.modifiers import COLOUR_WORDS, MATERIAL_WORDS
from worlds_flow.agents.reading.name_heads import ROAD_HEADS

# "off white house", "an off black car": the shade, never "off" a way named White ("just off
# white lane" in a lower-case text keeps its way)
_OFF_SHADE = re.compile(r"\b([Oo]ff) (white|black)\b(?!\s+(?:" + "|".join(sorted(ROAD_HEADS))
                        + r")\b)")


def _split_colour_compound(m: re.Match[str]) -> str:
    a, b = m.group(1).lower(), m.group(2).lower()
    if a in COLOUR_WORDS and (b in COLOUR_WORDS or b in MATERIAL_WORDS) or \
            f"{a} {b}" in COLOUR_WORDS:
        return f"{m.group(1)} {m.group(2)}"
    return m.group(0)


def typed_colours(text: str) -> str:
    """The text with its colours in the words the attribute reader knows."""
    text = re.sub(r"\b([A-Za-z]+)-([A-Za-z]+)\b", _split_colour_compound, text)
    return _OFF_SHADE.sub(r"\1-\2", text)
