"""A bracket that says which of its name an anchor is ("out of the four in Christchurch
Churchyard (the one on Newgate Street)", "by St Anne's (the one by the river)"): the phrase in
it places the mention right before the bracket, not the target, so it is an anchor of an anchor
(`references.anchors_of_anchor`), not a relation of the target's."""

from __future__ import annotations

from worlds_flow.agents.reading.generics import Mention
from worlds_flow.agents.reading.relations import RelOcc
from worlds_flow.agents.reading.sentence import SentenceParse, mention_before

# The words that open such a bracket before its relation: "(the one on X)", "(that one by
# X)", "(the one that's on X)", "(which is on X)", "(on X)"
_ONE_WORDS = frozenset({"the", "one", "that", "this", "which", "is", "'s", "that's", "sits",
                        "stands", "lies"})


def bracket_placed(sp: SentenceParse, r: RelOcc) -> Mention | None:
    """The mention right before the bracket that relation ``r`` opens (after "the one" at
    most), or None when ``r`` stands in no bracket or nothing is named right before it."""
    toks = sp.toks
    j = r.start
    while j > 0 and toks[j - 1].low in _ONE_WORDS:
        j -= 1
    if j == 0 or toks[j - 1].low != "(" or ")" not in [t.low for t in toks[r.end:]]:
        return None
    return mention_before(sp, j - 1)
