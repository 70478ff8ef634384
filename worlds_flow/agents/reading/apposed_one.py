"""A pick said first as "the <modifier> one" and then named in apposition ("Not the white one,
the cream one, little hatchback parked by X"): the noun phrase after the comma is the one
picked, so the pick's modifiers are its own, read as if written "the cream little hatchback"."""

from __future__ import annotations

import re

from worlds_flow.agents.reading import vocab as V
from worlds_flow.agents.reading.words import colour_of, object_word

_APPOSED = re.compile(r"\b(the|The)\s+((?:[\w-]+\s+){1,2}?)one\s*,\s+(?:(?:a|an)\s+)?"
                      r"([\w-]+(?:\s+[\w-]+){0,2})")


# Words that end a noun phrase before its noun ("the big one, near the shed": no phrase)
_NO_MODIFIERS = {"the", "a", "an", "and", "or", "but", "of", "to", "in", "on", "at", "by",
                 "near", "from", "with", "next", "behind", "opposite", "outside", "beside",
                 "between", "across", "along", "past", "just", "is", "are", "was", "parked"}


def _describing(w: str) -> bool:
    return colour_of(w) is not None or w in V.SIZE_WORDS


def _joined(m: re.Match[str]) -> str:
    """The pick and the noun phrase after it as one, when that phrase is an object noun after
    its modifiers at most (else, "the big one, near the shed", as written)."""
    mods, after = m.group(2).split(), m.group(3).split()
    k = next((k for k, w in enumerate(after) if object_word(w.lower()) is not None), None)
    if k is None or any(w.lower() in _NO_MODIFIERS for w in after[:k]) or \
            not any(_describing(w.lower()) for w in mods):
        return m.group(0)
    return " ".join([m.group(1), *mods, *after])


def apposed_ones(text: str) -> str:
    """The text with "the <modifiers> one, <noun phrase>" read as one noun phrase (a ruled-out
    "Not the white one, " before it is left as it is)."""
    pos = 0
    while (m := _APPOSED.search(text, pos)) is not None:
        joined = _joined(m)
        text = text[:m.start()] + joined + text[m.end():]
        pos = m.start() + (len(joined) if joined != m.group(0) else 1)
    return text
