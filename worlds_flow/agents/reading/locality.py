"""The town or district set after a named target as in an address (issue 11): "place de la
liberation, beausoleil, on boulevard de la republique", "St Mary church, Islington, on Upper
Street". The word between the commas is neither the target's name nor a second target: it is the
locality the target lies in, an anchor ``inside`` a named place (as "in Fontvieille" is), which
grounding measures against the place's outline or its node's reach."""

from __future__ import annotations

from worlds_flow.agents.reading.generics import Mention
from worlds_flow.agents.reading.sentence import SentenceParse
from worlds_flow.agents.reading.words import known

_MOST_WORDS = 3  # "Beausoleil", "Notting Hill", "Saint Roman": a place's name is short


def locality_after(sp: SentenceParse, target: Mention) -> Mention | None:
    """The locality of "NAME, LOCALITY, <relation> ..." where NAME (``target``) is the target's
    name opening its sentence: one to three words between two commas, none of them the
    reading's vocabulary (an article, a class noun, a colour, "two-storey": what the target is,
    not where), no other object's mention, and a relation right after the second comma; None
    otherwise."""
    toks = sp.toks
    if target.start > 1 or target.end >= len(toks) or \
            toks[target.end].low != ",":
        return None
    k = target.end + 1
    j = next((i for i in range(k, min(k + _MOST_WORDS + 1, len(toks))) if toks[i].punct), None)
    if j is None or j == k or toks[j].low != ",":
        return None
    words = toks[k:j]
    if any(not t.text.replace("-", "").replace("'", "").isalpha() or known(t.low)
           for t in words):
        return None
    if any(m.start < j and m.end > k and m.cls is not None for m in sp.mentions):
        return None  # "Safeway Supermarket": an object of its own kind
    if not any(r.start == j + 1 for r in sp.relations):
        return None
    return Mention(k, j, "name", " ".join(t.text for t in words))
