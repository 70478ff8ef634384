"""A place where ways said together cross ("where the two footpaths cross", "where the paths
meet"): one junction of those ways, the target at its corner (as "where A meets B" puts it at
the corner of A and B). Read as nothing before: "the two footpaths" follow no relation word."""

from __future__ import annotations

from worlds_flow.agents.reading.generics import Mention
from worlds_flow.agents.reading.sentence import SentenceParse, mention_at

# Verbs a group of ways does together where they join, said with no object
_CROSSING_VERBS = frozenset({"cross", "meet", "join", "intersect", "converge"})


def ways_crossing(sp: SentenceParse) -> list[Mention]:
    """The plural generic ways a "where ... cross / meet" clause of ``sp`` is said of."""
    toks = sp.toks
    out: list[Mention] = []
    for k in range(len(toks) - 2):
        if toks[k].low != "where":
            continue
        m = mention_at(sp, k + 1)
        if m is None or m.kind != "generic" or m.cls != "road" or not m.plural or \
                m.end >= len(toks):
            continue
        if toks[m.end].low in _CROSSING_VERBS and (
                m.end + 1 >= len(toks) or toks[m.end + 1].punct or toks[m.end + 1].low in (
                    "and", "but", "each", "there")):
            out.append(m)
    return out
