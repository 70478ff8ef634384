"""A water's bank said as a compound: "the river bank", "the canal banks", "the riverbank".

It is the bank of that water, as "the bank of the river" is read (a part of the water, which is
the anchor), not a bank (the amenity) that a water word modifies. The compound is rewritten into
that phrase before tokenising, so one rule reads both.
"""

from __future__ import annotations

import re

# Water a bank belongs to (a river's, a canal's, a lake's); "sea", "water" make no such compound
_WATER_WORDS = ("river", "canal", "stream", "creek", "brook", "lake")
# (in lower case: "The River Bank" may be a pub's or a company's name)
_COMPOUND = re.compile(r"\b((?i:the|a|its|their))\s+(" + "|".join(_WATER_WORDS)
                       + r")(?:\s+|-)?(banks?)\b")


def banks_of_water(text: str) -> str:
    """"on the canal bank" -> "on the bank of the canal"."""
    return _COMPOUND.sub(lambda m: f"{m.group(1)} {m.group(3)} of the {m.group(2)}", text)
