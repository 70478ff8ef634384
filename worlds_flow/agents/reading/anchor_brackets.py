"""A bracket that describes an anchor, not the target ("a minute's walk from Hotel Alpha (the
one with thirteen storeys) there's a fountain", "a statue beside X (which has nine storeys)"):
right after the anchor's mention, it opens with a pronoun of that anchor ("the one", "which"),
so what it says (storeys, size, colour) is the anchor's. Its words are taken out of the target's
clauses; read as written, the hotel's storeys became the fountain's and ranked the fountain's
look-alikes in tall buildings. A bracket after the target itself ("Find Hotel Alpha (the one
with nine storeys)") stays the target's."""

from __future__ import annotations

from worlds_flow.agents.reading.anchors import NAME_WORD
from worlds_flow.agents.reading.sentence import SentenceParse, Structure, mention_before

# What opens a bracket about the mention before it: "(the one with ...)", "(which has ...)"
_OPENERS = (("the", "one"), ("that", "one"), ("this", "one"), ("the", "ones"), ("which",),
            ("that",), ("it", "has"), ("it's", "the"), ("it", "is"))


def _about_an_anchor(st: Structure, sp: SentenceParse, k: int) -> int | None:
    """The end (past its ")") of the bracket opening at token ``k`` when it describes an anchor
    of the target, else None."""
    toks = sp.toks
    close = next((j for j in range(k + 1, len(toks)) if toks[j].low == "("
                  or toks[j].low == ")"), None)
    if close is None or toks[close].low != ")":
        return None
    lows = tuple(t.low for t in toks[k + 1:close])
    if not any(lows[:len(o)] == o for o in _OPENERS):
        return None
    m = mention_before(sp, k)
    if m is None or not any(f.mention is m for f in st.anchors):
        return None
    for own in (st.target, st.target_name):
        if own is not None and (own is m or (own.start, own.end, own.phrase) ==
                                (m.start, m.end, m.phrase)):
            return None  # "Find Hotel Alpha (the one with nine storeys)": the target's own
    return close + 1


def _clause_of(st: Structure, sp: SentenceParse) -> int | None:
    """The index of the target's clause that holds the words of sentence ``sp`` (its names
    masked), or None."""
    lows = [t.low for t in sp.toks]
    return next((i for i, w in enumerate(st.target_clauses) if len(w) == len(lows) and all(
        a in (b, NAME_WORD) for a, b in zip(w, lows, strict=True))), None)


def _within(part: list[str], words: list[str]) -> bool:
    """``part`` is a run of ``words``."""
    n = len(part)
    return n > 0 and any(words[i:i + n] == part for i in range(len(words) - n + 1))


def anchor_brackets_dropped(st: Structure) -> None:
    """Takes the brackets describing an anchor out of the target's clauses and its "with" /
    "has" phrases (in place)."""
    for sp in st.sentences:
        spans = [(k, end) for k, t in enumerate(sp.toks)
                 if t.low == "(" and (end := _about_an_anchor(st, sp, k)) is not None]
        at = _clause_of(st, sp) if spans else None
        if at is None:
            continue
        words = st.target_clauses[at]
        for k, end in reversed(spans):
            said = [t.low for t in sp.toks[k + 1:end - 1]]
            st.with_words = [w for w in st.with_words if not _within(w, said)]
            words = words[:k] + words[end:]
        st.target_clauses[at] = words
