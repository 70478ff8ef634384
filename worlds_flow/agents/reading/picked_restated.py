"""A pick among the target's group restated by a copula at a sentence's end ("there are trees
along the lane, the 3rd one on the right is the tall beech", "..., the second one from the left
is the white van"): what follows "is" is the target itself, its kind and look said again, not a
place beside it ("on the right is the beech" read the beech as a side anchor). The text is said
again as "the 3rd one on the right. It is the tall beech", the copula that restates the target.
Only where the thing said is of the class of a plural said before it (the group counted)."""

from __future__ import annotations

import re

from worlds_flow.agents.reading import vocab as V
from worlds_flow.agents.reading.words import object_word

_ORDINAL = r"(?:\d+(?:st|nd|rd|th)|" + "|".join(sorted(V.ORDINAL_WORDS, key=len, reverse=True)) \
    + r")"
# ", the 4th one on the left is the big oak" (to the sentence's end)
_PICK_IS = re.compile(r"(?P<pick>,\s*the\s+" + _ORDINAL + r"\s+one\b[^,.;!?]*?)\s+is\s+"
                      r"(?P<what>the\s+[a-z][a-z\s-]*?[a-z])\s*(?=[.!?]|$)", re.I)


def _class(word: str) -> str | None:
    """The class of an object noun, or of a tree's kind ("beech": a tree)."""
    low = word.lower()
    said = object_word(low)
    return said[0] if said is not None else ("tree" if low in V.TREE_WORDS else None)


def picked_restated(text: str) -> str:
    """The text with a pick restated by a copula said as the pick, then "It is <the thing>"."""
    for m in _PICK_IS.finditer(text):
        cls = _class(m.group("what").split()[-1])
        before = re.findall(r"[A-Za-z-]+s\b", text[:m.start()])
        if cls is None or not any(_class(w) == cls and w.lower() != m.group("what").split()[-1]
                                  for w in before):
            continue  # no group of its kind said before: the thing is a place
        return text[:m.start()] + m.group("pick") + ". It is " + m.group("what") + \
            text[m.end():]
    return text
