"""A bracketed aside that says something of another object than the target ("the tree behind
the church hall (the church is the big one with the spire) on X"): its size, colour or roof are
that object's, so it is read as a sentence of its own after the description, whose subject is
that object, and the description reads on past the bracket as if it were not there."""

from __future__ import annotations

import re

# "(the church is the big one ...)", "(the two sheds have green roofs)": "the", one to three
# words of a subject that is no pronoun of the target ("the one", "the ones"), then a verb of
# being or having
_ABOUT_ANOTHER = re.compile(
    r"\s*\(\s*(the\s+(?!one\b|ones\b)(?:[\w'-]+\s+){0,2}?[\w'-]+\s+(?:is|are|was|were|has|have)"
    r"\s+[^()]*?)\s*\)", re.I)


def asides_after(text: str) -> str:
    """The text with each aside about another object moved after it, a sentence of its own."""
    asides = [m.group(1) for m in _ABOUT_ANOTHER.finditer(text)]
    if not asides:
        return text
    rest = _ABOUT_ANOTHER.sub(" ", text).strip()
    end = "" if rest[-1:] in (".", "!", "?") else "."
    return " ".join([rest + end, *(a[0].upper() + a[1:].rstrip(".") + "." for a in asides)])
