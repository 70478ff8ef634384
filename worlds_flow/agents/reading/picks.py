"""A pick from a plural target: "the row of terraced houses ..., the end one on the right",
"Of the buildings along X, we want the nine-storey commercial one": one member is sought, and
the pick's words are that member's."""

from __future__ import annotations

from worlds_flow.agents.reading import vocab as V
from worlds_flow.agents.reading.sentence import Structure


def picks_one(st: Structure) -> bool:
    """"The row of terraced houses ..., the end one on the right": "the [word] one" after a
    plural target picks one of them; two of them ("they include the one with X and the one
    next to it") list the members instead."""
    t = st.target
    if t is None:
        return False
    # the pick may come in a later sentence ("... a cluster of blocks. The target is the one ...")
    low = [x.low for x in st.sentences[st.target_sent].toks[t.end:]] + [
        x.low for sp in st.sentences[st.target_sent + 1:] for x in sp.toks]
    picks = [i for i, w in enumerate(low) if w == "the" and "one" in low[i + 1:i + 4] and not any(
        x.isdigit() or x in V.NUMBER_WORDS and x != "one"
        for x in low[i + 1:i + 1 + low[i + 1:i + 4].index("one")])]
    return len(picks) == 1


def pick_words(st: Structure) -> list[str]:
    """The words between "the" and "one" of the pick `picks_one` found."""
    t = st.target
    assert t is not None
    low = [x.low for x in st.sentences[st.target_sent].toks[t.end:]] + [
        x.low for sp in st.sentences[st.target_sent + 1:] for x in sp.toks]
    for i, w in enumerate(low):
        if w == "the" and "one" in low[i + 1:i + 4]:
            return low[i + 1:i + 1 + low[i + 1:i + 4].index("one")]
    return []


def member_words(mods: list[str]) -> list[str]:
    """The modifiers of a picked member of "a long row of brick houses": the words after the
    group noun's "of" ("long" is the row's, "brick" each house's)."""
    k = next((i for i in range(1, len(mods)) if mods[i] == "of" and mods[i - 1] in
              V.GROUP_NOUNS), None)
    return mods if k is None else mods[k + 1:]
