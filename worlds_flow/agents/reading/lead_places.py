"""A place said on its own before the object ("Right in the middle of X. It's the one fountain
there.", "Halfway down the Y steps. It's a tiny chapel."): a verbless sentence of relations and
their objects names no object of its own, so it says where the object of the next sentence is;
its relations are the target's, as a location heading's are (`headings`)."""

from __future__ import annotations

from worlds_flow.agents.reading.sentence import SentenceParse

# Adverbs that may lead the relation of such a place ("Right in the middle of X", "Just by X",
# "Somewhere along X"): they sharpen it, and say nothing of an object
_LEADS = frozenset({"right", "just", "somewhere", "directly", "roughly", "about", "around",
                    "exactly", "slap", "bang", "smack"})
# Words of a clause: a sentence with one states something of its own ("By X is a bench")
_CLAUSE = frozenset({"is", "are", "was", "were", "'s", "it's", "there", "there's", "it", "you",
                     "we", "i", "has", "have", "find", "see", "look", "go", "fly", "turn",
                     "take", "head", "walk", "follow"})


def leads_a_place(low: str) -> bool:
    """"Just by X, there's a pitch", "Right in the middle of X, ...": the word sharpens the
    relation after it, so the locating opener begins past it."""
    return low in _LEADS


def places_what_follows(sp: SentenceParse) -> bool:
    """The sentence is a place alone: it opens with a relation (past a leading adverb), holds
    no clause word, and every mention in it comes after that relation (its object, or a later
    relation's)."""
    if not sp.relations or not sp.mentions:
        return False
    first = min(sp.relations, key=lambda r: r.start)
    low = [t.low for t in sp.toks]
    if any(w not in _LEADS for w in low[:first.start]) or any(w in _CLAUSE for w in low):
        return False
    return all(m.start >= first.end for m in sp.mentions)



# What sets a pick off after the place it is picked by ("X, Y: the smallest of the ponds ...")
_SET_OFF = frozenset({":", "-", "\u2013", "\u2014"})
_BACK = frozenset({"it", "its"})


def referred_back(sp: SentenceParse, name_end: int) -> bool:
    """"quarry walk, eastfield: the smallest of the little ponds beside it": after a colon or
    a dash, the first noun phrase related to "it" points back to the name that opens the
    sentence (before ``name_end``), so that name is where the object is, not the object
    (nothing is beside itself); `target.named_target` then leaves the target to that noun
    phrase. ("X: a park ..., much bigger than the rose garden inside it": "it" is the park, a
    later phrase's relation.)"""
    toks = sp.toks
    mark = next((k for k in range(name_end, len(toks)) if toks[k].low in _SET_OFF), None)
    first = next((m for m in sp.mentions if mark is not None and m.start > mark), None)
    return first is not None and first.kind == "generic" and any(
        r.start == first.end and r.end < len(toks) and toks[r.end].low in _BACK and
        r.relation not in ("with", "for", "from") for r in sp.relations)
