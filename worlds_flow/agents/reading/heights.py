"""A stated height of the target (issue 11): "a hundred-foot totem pole", "about 30 m tall",
"a 12-metre mast". A height is an attribute, ``height`` as ``"LO..HI"`` metres (a band of
`measures.BAND` around the figure), that grounding checks against the map's height /
est_height tags (`grounding.heights`); never a distance ("within 30 m") nor a count. A height
in brackets after a name ("Alpha Tower (approx 100m tall)") is that place's, not the target's."""

from __future__ import annotations

import re

from worlds_flow.agents.reading import vocab as V
from worlds_flow.agents.reading.measures import BAND, scaled_number

# Metres per unit as people write them
_UNITS = {"m": 1.0, "metre": 1.0, "metres": 1.0, "meter": 1.0, "meters": 1.0, "mtr": 1.0,
          "ft": 0.3048, "foot": 0.3048, "feet": 0.3048}
_WORDS = sorted((w for w in V.NUMBER_WORDS if w != "single"), key=len, reverse=True)
_FIGURE = (rf"(?:a\s+|one\s+|two\s+|three\s+)?hundred|\d+(?:\.\d+)?|{'|'.join(_WORDS)}")
_UNIT = r"metres|meters|metre|meter|mtr|feet|foot|ft|m"
# "30 m tall", "about 30 metres high", "100 feet tall", "a 12 m high mast"
_TALL = re.compile(rf"\b(?P<num>{_FIGURE})\s*-?\s*(?P<unit>{_UNIT})\s*-?\s*(?:tall|high)\b",
                   re.IGNORECASE)
# Things people give a height to in a compound ("a 12-metre mast", "a hundred-foot totem pole");
# before another noun the compound is a length ("a 50-metre stretch")
_TALL_THINGS = {"mast", "tower", "pole", "totem", "column", "obelisk", "statue", "chimney",
                "spire", "tree", "flagpole", "monument", "antenna", "lighthouse", "crane",
                "sculpture", "pillar", "steeple", "belfry", "minaret", "block", "building"}
_COMPOUND = re.compile(rf"\b(?P<num>{_FIGURE})-(?P<unit>metre|meter|foot|m)\s+(?P<next>[a-z]+)",
                       re.IGNORECASE)
_BRACKETED = re.compile(r"\([^)]*\)")


def _figure(text: str) -> float | None:
    t = " ".join(text.lower().split())
    if t == "hundred":
        return 100.0
    if (scaled := scaled_number(t)) is not None:
        return scaled
    if t in V.NUMBER_WORDS:
        return float(V.NUMBER_WORDS[t])
    try:
        return float(t)
    except ValueError:
        return None


def read_height(text: str) -> str | None:
    """The target's stated height as ``"LO..HI"`` metres, or None when the words state none."""
    plain = _BRACKETED.sub(" ", text)
    m = _TALL.search(plain)
    if m is None:
        m = next((c for c in _COMPOUND.finditer(plain)
                  if c.group("next").lower() in _TALL_THINGS), None)
    if m is None:
        return None
    num = _figure(m.group("num"))
    if num is None or num <= 0:
        return None
    metres = num * _UNITS[m.group("unit").lower()]
    return f"{metres * (1 - BAND):.0f}..{metres * (1 + BAND):.0f}"
