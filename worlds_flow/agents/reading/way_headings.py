"""A heading that says the way to go ("Up the clock tower:", "Into the old mill:") before the
colon, then the object sought with a place of its own ("the viewpoint in the Stadthaus"): the
heading is a stage of the way there, not the object, so the object after the colon is sought
(before, the heading's noun, "clock tower", was read as the target). Read as a form field's
label is (`headings.field_label_end`)."""

from __future__ import annotations

from typing import TYPE_CHECKING

from worlds_flow.agents.reading.words import object_word

if TYPE_CHECKING:
    from worlds_flow.agents.reading.tokens import Tok

# Words that open a way to go, not a place the object is at
_WAY_WORDS = frozenset({"up", "down", "into", "onto", "through", "towards", "toward"})
_ARTICLES = frozenset({"the", "a", "an"})
# The prepositions that give the object after the colon a place of its own
_PLACING = frozenset({"in", "inside", "on", "at", "by", "near", "beside", "over", "atop",
                      "above", "under", "behind", "opposite", "outside"})


def way_heading_end(toks: list[Tok], i: int) -> int | None:
    """Where the object after a way heading begins: a way word and an article at a sentence
    start, up to five words, a colon, then an article, an object word and a placing preposition
    in the clause after it ("Up the town hall tower: the viewpoint in X"); else None."""
    if i + 2 >= len(toks) or toks[i].low not in _WAY_WORDS or toks[i + 1].low not in _ARTICLES:
        return None
    for k in range(i + 3, min(i + 8, len(toks))):
        if toks[k].punct:
            if toks[k].low != ":" or k + 1 >= len(toks) or toks[k + 1].low not in _ARTICLES:
                return None
            after: list[Tok] = []
            for t in toks[k + 2:]:
                if t.punct:
                    break
                after.append(t)
            if any(object_word(t.low) is not None for t in after) and any(
                    t.low in _PLACING for t in after):
                return k + 1
            return None
    return None
