"""A text written wholly in capitals ("WHITE PICKUP ON THE VERGE OPPOSITE X FARM SHOP"): every
word has a capital, so capitals tell no name apart and the whole text would read as one name.
It is read in lower case, where names are found without capitals (`lower_names`), as in a text
written wholly in lower case."""

from __future__ import annotations

import re

# Fewer words than this in capitals may be a label or a name alone ("BP", "NCP CAR PARK")
_MIN_WORDS = 4


def unshouted(text: str) -> str:
    """The text in lower case when all its letters are capitals and it has several words;
    else the text as written."""
    words = re.findall(r"[^\W\d_]{2,}", text)
    if len(words) < _MIN_WORDS or any(c.islower() for c in text):
        return text
    low = text.lower()
    return low if len(low) == len(text) else text
