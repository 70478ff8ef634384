"""The street of the target's address (issue 11): "the only building with a Max-Joseph-Str.
address", "an address on Elm Street", "addressed on X". The street is then no mere place the
target is near: the map's addr:street of the target names it (`grounding.addresses`), and a
building that merely stands by the street, with no such address, is not it."""

from __future__ import annotations

from worlds_flow.agents.reading.sentence import Found, Structure

_ADDRESS_WORDS = {"address", "addresses", "addressed"}
_ADDRESS_LINKS = {"on", "in", "at", "of"}


def address_street(st: Structure, found: list[Found]) -> str | None:
    """The phrase of the named street an anchor of ``found`` is, when the words make it an
    address: the street right before "address" ("a X address") or right after "address on / in
    / at" ("an address on X", "addressed on X"); else None."""
    for f in found:
        m = f.mention
        if not m.named or m.cls != "road":
            continue
        for sp in st.sentences:
            if not any(x is m for x in sp.mentions):
                continue
            toks = sp.toks
            after = toks[m.end].low if m.end < len(toks) else ""
            linked = m.start >= 2 and toks[m.start - 1].low in _ADDRESS_LINKS and \
                toks[m.start - 2].low in _ADDRESS_WORDS
            if after in _ADDRESS_WORDS or linked:
                return m.phrase
    return None
